# Generated building (hospital 59, dvlc-world generate --seed 59), kept as a fixture:
# a failure of the agent on buildings it had not been run on before (each test says what went wrong).
name: hospital_59
size: [42.5, 25]
walls:
  - [[0, 0], [42.5, 0], [42.5, 25], [0, 25], [0, 0]]
  - [[6.8, 0], [6.8, 10.1]]
  - [[12.7, 0], [12.7, 10.1]]
  - [[17.6, 0], [17.6, 10.1]]
  - [[22.2, 0], [22.2, 10.1]]
  - [[27.2, 0], [27.2, 10.1]]
  - [[33.1, 0], [33.1, 10.1]]
  - [[6.7, 13.2], [6.7, 25]]
  - [[12.4, 13.2], [12.4, 25]]
  - [[23.4, 13.2], [23.4, 25]]
  - [[30.4, 13.2], [30.4, 25]]
  - [[37.7, 13.2], [37.7, 25]]
  - [[0, 10.1], [0.9, 10.1]]
  - [[2.1, 10.1], [9.8, 10.1]]
  - [[11, 10.1], [15.7, 10.1]]
  - [[16.9, 10.1], [19.4, 10.1]]
  - [[20.7, 10.1], [24.15, 10.1]]
  - [[25.3, 10.1], [28.6, 10.1]]
  - [[29.7, 10.1], [36.55, 10.1]]
  - [[39.05, 10.1], [42.5, 10.1]]
  - [[0, 13.2], [3, 13.2]]
  - [[4.3, 13.2], [10.45, 13.2]]
  - [[11.6, 13.2], [15.9, 13.2]]
  - [[17.2, 13.2], [19.4, 13.2]]
  - [[20.7, 13.2], [27.5, 13.2]]
  - [[28.6, 13.2], [32.15, 13.2]]
  - [[33.45, 13.2], [39.3, 13.2]]
  - [[40.55, 13.2], [42.5, 13.2]]
  - [[17.9, 13.2], [17.9, 17.5]]
  - [[17.9, 18.6], [17.9, 25]]
doors:
  - {id: meeting_room_door, segment: [[0.9, 10.1], [2.1, 10.1]], state: open}
  - {id: ward_1_door, segment: [[9.8, 10.1], [11, 10.1]], state: open}
  - {id: storage_room_1_door, segment: [[15.7, 10.1], [16.9, 10.1]], state: open}
  - {id: office_1_door, segment: [[19.4, 10.1], [20.7, 10.1]], state: closed}
  - {id: storage_room_2_door, segment: [[24.15, 10.1], [25.3, 10.1]], state: open}
  - {id: ward_2_door, segment: [[28.6, 10.1], [29.7, 10.1]], state: open}
  - {id: ward_3_door, segment: [[3, 13.2], [4.3, 13.2]], state: open}
  - {id: ward_4_door, segment: [[10.45, 13.2], [11.6, 13.2]], state: open}
  - {id: door_9, segment: [[15.9, 13.2], [17.2, 13.2]], state: open}
  - {id: door_10, segment: [[19.4, 13.2], [20.7, 13.2]], state: open}
  - {id: storage_room_3_door, segment: [[27.5, 13.2], [28.6, 13.2]], state: open}
  - {id: ward_5_door, segment: [[32.15, 13.2], [33.45, 13.2]], state: closed}
  - {id: storage_room_4_door, segment: [[39.3, 13.2], [40.55, 13.2]], state: open}
  - {id: door_14, segment: [[17.9, 17.5], [17.9, 18.6]], state: open}
rooms:
  - {name: meeting_room, type: "Meeting Room", polygon: [[0, 0], [6.8, 0], [6.8, 10.1], [0, 10.1]]}
  - {name: ward_1, type: Ward, polygon: [[6.8, 0], [12.7, 0], [12.7, 10.1], [6.8, 10.1]]}
  - {name: storage_room_1, type: "Storage Room", polygon: [[12.7, 0], [17.6, 0], [17.6, 10.1], [12.7, 10.1]]}
  - {name: office_1, type: Office, polygon: [[17.6, 0], [22.2, 0], [22.2, 10.1], [17.6, 10.1]]}
  - {name: storage_room_2, type: "Storage Room", polygon: [[22.2, 0], [27.2, 0], [27.2, 10.1], [22.2, 10.1]]}
  - {name: ward_2, type: Ward, polygon: [[27.2, 0], [33.1, 0], [33.1, 10.1], [27.2, 10.1]]}
  - {name: reception, type: Reception, polygon: [[33.1, 0], [42.5, 0], [42.5, 10.1], [33.1, 10.1]]}
  - {name: ward_3, type: Ward, polygon: [[0, 13.2], [6.7, 13.2], [6.7, 25], [0, 25]]}
  - {name: ward_4, type: Ward, polygon: [[6.7, 13.2], [12.4, 13.2], [12.4, 25], [6.7, 25]]}
  - {name: restroom, type: Toilet, polygon: [[12.4, 13.2], [17.9, 13.2], [17.9, 25], [12.4, 25]]}
  - {name: office_2, type: Office, polygon: [[17.9, 13.2], [23.4, 13.2], [23.4, 25], [17.9, 25]]}
  - {name: storage_room_3, type: "Storage Room", polygon: [[23.4, 13.2], [30.4, 13.2], [30.4, 25], [23.4, 25]]}
  - {name: ward_5, type: Ward, polygon: [[30.4, 13.2], [37.7, 13.2], [37.7, 25], [30.4, 25]]}
  - {name: storage_room_4, type: "Storage Room", polygon: [[37.7, 13.2], [42.5, 13.2], [42.5, 25], [37.7, 25]]}
  - {name: corridor, type: Corridor, polygon: [[0, 10.1], [42.5, 10.1], [42.5, 13.2], [0, 13.2]]}
objects:
  - {name: stretcher, class: stretcher, position: [8.9, 2.2], size: [2, 0.6], height: 0.9}
  - {name: table, class: table, position: [3.25, 7.75], size: [1.2, 2.4], height: 0.75}
  - {name: whiteboard, class: whiteboard, position: [3.5, 0.16], size: [1.6, 0.1], height: 2}
  - {name: chair, class: chair, position: [6.44, 6.7], size: [0.5, 0.5], height: 0.9}
  - {name: chair_2, class: chair, position: [0.36, 5.55], size: [0.5, 0.5], height: 0.9}
  - {name: hospital_bed, class: hospital_bed, position: [7.96, 3.7], size: [2.1, 1], height: 0.8}
  - {name: hospital_bed_2, class: hospital_bed, position: [11.54, 7.75], size: [2.1, 1], height: 0.8}
  - {name: hospital_bed_3, class: hospital_bed, position: [7.9, 8.94], size: [1, 2.1], height: 0.8}
  - {name: iv_stand, class: iv_stand, position: [10.05, 6.55], size: [0.4, 0.4], height: 1.8}
  - {name: medical_cart, class: medical_cart, position: [7.16, 6.3], size: [0.5, 0.8], height: 1}
  - {name: monitor, class: monitor, position: [11.75, 0.26], size: [0.4, 0.3], height: 1.4}
  - {name: cabinet, class: cabinet, position: [13.11, 8.8], size: [0.6, 1.2], height: 1.8}
  - {name: crate, class: crate, position: [13.21, 2.7], size: [0.8, 0.8], height: 0.8}
  - {name: crate_2, class: crate, position: [17.1, 8.45], size: [0.8, 0.8], height: 0.8}
  - {name: barrel, class: barrel, position: [14.95, 4.15], size: [0.6, 0.6], height: 1}
  - {name: desk, class: desk, position: [18.11, 4.65], size: [0.8, 1.6], height: 0.75}
  - {name: chair_3, class: chair, position: [20.25, 2.3], size: [0.5, 0.5], height: 0.9}
  - {name: bookshelf, class: bookshelf, position: [17.91, 6.9], size: [0.4, 1.2], height: 1.9}
  - {name: cabinet_2, class: cabinet, position: [21.85, 1.3], size: [0.5, 0.8], height: 1}
  - {name: cabinet_3, class: cabinet, position: [26.79, 2.35], size: [0.6, 1.2], height: 1.8}
  - {name: crate_3, class: crate, position: [24.95, 0.51], size: [0.8, 0.8], height: 0.8}
  - {name: crate_4, class: crate, position: [26.15, 0.51], size: [0.8, 0.8], height: 0.8}
  - {name: barrel_2, class: barrel, position: [25.9, 7.3], size: [0.6, 0.6], height: 1}
  - {name: hospital_bed_4, class: hospital_bed, position: [31.95, 4.35], size: [2.1, 1], height: 0.8}
  - {name: hospital_bed_5, class: hospital_bed, position: [28.36, 4.5], size: [2.1, 1], height: 0.8}
  - {name: hospital_bed_6, class: hospital_bed, position: [31.15, 1.16], size: [1, 2.1], height: 0.8}
  - {name: iv_stand_2, class: iv_stand, position: [29.95, 1.2], size: [0.4, 0.4], height: 1.8}
  - {name: medical_cart_2, class: medical_cart, position: [32.15, 9.74], size: [0.8, 0.5], height: 1}
  - {name: monitor_2, class: monitor, position: [27.45, 2.25], size: [0.3, 0.4], height: 1.4}
  - {name: desk_2, class: desk, position: [34.6, 9.59], size: [2, 0.8], height: 0.9}
  - {name: plant, class: plant, position: [34.5, 0.36], size: [0.5, 0.5], height: 1.2}
  - {name: chair_4, class: chair, position: [33.45, 5.65], size: [0.5, 0.5], height: 0.9}
  - {name: hospital_bed_7, class: hospital_bed, position: [1.5, 23.85], size: [1, 2.1], height: 0.8}
  - {name: hospital_bed_8, class: hospital_bed, position: [5.55, 23.85], size: [1, 2.1], height: 0.8}
  - {name: hospital_bed_9, class: hospital_bed, position: [5.55, 15.5], size: [2.1, 1], height: 0.8}
  - {name: iv_stand_3, class: iv_stand, position: [4.95, 17.3], size: [0.4, 0.4], height: 1.8}
  - {name: medical_cart_3, class: medical_cart, position: [0.36, 23.7], size: [0.5, 0.8], height: 1}
  - {name: monitor_3, class: monitor, position: [1.05, 13.46], size: [0.4, 0.3], height: 1.4}
  - {name: hospital_bed_10, class: hospital_bed, position: [7.86, 17.05], size: [2.1, 1], height: 0.8}
  - {name: hospital_bed_11, class: hospital_bed, position: [11.25, 21], size: [2.1, 1], height: 0.8}
  - {name: hospital_bed_12, class: hospital_bed, position: [7.86, 18.75], size: [2.1, 1], height: 0.8}
  - {name: iv_stand_4, class: iv_stand, position: [7.75, 14.7], size: [0.4, 0.4], height: 1.8}
  - {name: medical_cart_4, class: medical_cart, position: [10.55, 24.65], size: [0.8, 0.5], height: 1}
  - {name: monitor_4, class: monitor, position: [12.15, 22.4], size: [0.3, 0.4], height: 1.4}
  - {name: toilet, class: toilet, position: [12.86, 24], size: [0.7, 0.45], height: 0.45}
  - {name: sink, class: sink, position: [17.57, 23.05], size: [0.45, 0.5], height: 0.9}
  - {name: desk_3, class: desk, position: [20.45, 24.5], size: [1.6, 0.8], height: 0.75}
  - {name: chair_5, class: chair, position: [20.75, 19.15], size: [0.5, 0.5], height: 0.9}
  - {name: bookshelf_2, class: bookshelf, position: [18.2, 24.05], size: [0.4, 1.2], height: 1.9}
  - {name: cabinet_4, class: cabinet, position: [22.4, 13.56], size: [0.8, 0.5], height: 1}
  - {name: cabinet_5, class: cabinet, position: [24.95, 24.6], size: [1.2, 0.6], height: 1.8}
  - {name: crate_5, class: crate, position: [23.9, 23.4], size: [0.8, 0.8], height: 0.8}
  - {name: crate_6, class: crate, position: [23.9, 15.5], size: [0.8, 0.8], height: 0.8}
  - {name: barrel_3, class: barrel, position: [24.5, 20.55], size: [0.6, 0.6], height: 1}
  - {name: hospital_bed_13, class: hospital_bed, position: [36.55, 18.15], size: [2.1, 1], height: 0.8}
  - {name: hospital_bed_14, class: hospital_bed, position: [36.5, 23.85], size: [1, 2.1], height: 0.8}
  - {name: hospital_bed_15, class: hospital_bed, position: [36.55, 16.4], size: [2.1, 1], height: 0.8}
  - {name: iv_stand_5, class: iv_stand, position: [32.85, 19], size: [0.4, 0.4], height: 1.8}
  - {name: medical_cart_5, class: medical_cart, position: [32.2, 24.65], size: [0.8, 0.5], height: 1}
  - {name: monitor_5, class: monitor, position: [37.2, 13.46], size: [0.4, 0.3], height: 1.4}
  - {name: cabinet_6, class: cabinet, position: [39.9, 24.6], size: [1.2, 0.6], height: 1.8}
  - {name: crate_7, class: crate, position: [38.2, 17.9], size: [0.8, 0.8], height: 0.8}
  - {name: crate_8, class: crate, position: [42, 19.6], size: [0.8, 0.8], height: 0.8}
  - {name: barrel_4, class: barrel, position: [41.25, 16.6], size: [0.6, 0.6], height: 1}
  - {name: wheelchair, class: wheelchair, position: [0.45, 11.55], size: [0.7, 0.6], height: 0.9}
  - {name: medical_cart_6, class: medical_cart, position: [34.8, 10.46], size: [0.8, 0.5], height: 1}
  - {name: fire_extinguisher, class: fire_extinguisher, position: [12.8, 12.94], size: [0.3, 0.3], height: 0.6}
robots:
  - {id: 0, start: [37.3, 8.5, 1.571]}
  - {id: 1, start: [38.3, 8.5, 1.571]}
  - {id: 2, start: [37.8, 7.6, 1.571]}
mission:
  instruction: "Go find the gurney."
  success:
    objects: [stretcher]
    rooms: []
    doors_opened: []
  budget_s: 1150
