# Generated building (hospital 56, dvlc-world generate --seed 56), kept as a fixture:
# a failure of the agent on buildings it had not been run on before (each test says what went wrong).
name: hospital_56
size: [45, 22]
walls:
  - [[0, 0], [45, 0], [45, 22], [0, 22], [0, 0]]
  - [[13.5, 0], [13.5, 9.9]]
  - [[18.7, 0], [18.7, 9.9]]
  - [[23.9, 0], [23.9, 9.9]]
  - [[29.8, 0], [29.8, 9.9]]
  - [[34.3, 0], [34.3, 9.9]]
  - [[6.3, 12.4], [6.3, 22]]
  - [[12.4, 12.4], [12.4, 22]]
  - [[17.4, 12.4], [17.4, 22]]
  - [[22.2, 12.4], [22.2, 22]]
  - [[28.3, 12.4], [28.3, 22]]
  - [[35.6, 12.4], [35.6, 22]]
  - [[0, 9.9], [2, 9.9]]
  - [[3.25, 9.9], [9.3, 9.9]]
  - [[10.6, 9.9], [15.25, 9.9]]
  - [[16.4, 9.9], [21.9, 9.9]]
  - [[23.1, 9.9], [25.05, 9.9]]
  - [[26.3, 9.9], [30.85, 9.9]]
  - [[32, 9.9], [38.4, 9.9]]
  - [[40.9, 9.9], [45, 9.9]]
  - [[0, 12.4], [1.45, 12.4]]
  - [[2.55, 12.4], [10, 12.4]]
  - [[11.25, 12.4], [14.05, 12.4]]
  - [[15.25, 12.4], [19.5, 12.4]]
  - [[20.65, 12.4], [24.95, 12.4]]
  - [[26.15, 12.4], [29.25, 12.4]]
  - [[30.35, 12.4], [38.9, 12.4]]
  - [[40.1, 12.4], [45, 12.4]]
  - [[6.3, 0], [6.3, 1.25]]
  - [[6.3, 2.35], [6.3, 9.9]]
doors:
  - {id: door_1, segment: [[2, 9.9], [3.25, 9.9]], state: open}
  - {id: door_2, segment: [[9.3, 9.9], [10.6, 9.9]], state: open}
  - {id: ward_1_door, segment: [[15.25, 9.9], [16.4, 9.9]], state: open}
  - {id: waiting_room_2_door, segment: [[21.9, 9.9], [23.1, 9.9]], state: open}
  - {id: ward_2_door, segment: [[25.05, 9.9], [26.3, 9.9]], state: open}
  - {id: ward_3_door, segment: [[30.85, 9.9], [32, 9.9]], state: open}
  - {id: ward_4_door, segment: [[1.45, 12.4], [2.55, 12.4]], state: open}
  - {id: restroom_door, segment: [[10, 12.4], [11.25, 12.4]], state: open}
  - {id: ward_5_door, segment: [[14.05, 12.4], [15.25, 12.4]], state: open}
  - {id: ward_6_door, segment: [[19.5, 12.4], [20.65, 12.4]], state: closed}
  - {id: ward_7_door, segment: [[24.95, 12.4], [26.15, 12.4]], state: open}
  - {id: office_door, segment: [[29.25, 12.4], [30.35, 12.4]], state: open}
  - {id: storage_room_2_door, segment: [[38.9, 12.4], [40.1, 12.4]], state: closed}
  - {id: door_14, segment: [[6.3, 1.25], [6.3, 2.35]], state: open}
rooms:
  - {name: waiting_room_1, type: "Waiting Room", polygon: [[0, 0], [6.3, 0], [6.3, 9.9], [0, 9.9]]}
  - {name: storage_room_1, type: "Storage Room", polygon: [[6.3, 0], [13.5, 0], [13.5, 9.9], [6.3, 9.9]]}
  - {name: ward_1, type: Ward, polygon: [[13.5, 0], [18.7, 0], [18.7, 9.9], [13.5, 9.9]]}
  - {name: waiting_room_2, type: "Waiting Room", polygon: [[18.7, 0], [23.9, 0], [23.9, 9.9], [18.7, 9.9]]}
  - {name: ward_2, type: Ward, polygon: [[23.9, 0], [29.8, 0], [29.8, 9.9], [23.9, 9.9]]}
  - {name: ward_3, type: Ward, polygon: [[29.8, 0], [34.3, 0], [34.3, 9.9], [29.8, 9.9]]}
  - {name: reception, type: Reception, polygon: [[34.3, 0], [45, 0], [45, 9.9], [34.3, 9.9]]}
  - {name: ward_4, type: Ward, polygon: [[0, 12.4], [6.3, 12.4], [6.3, 22], [0, 22]]}
  - {name: restroom, type: Toilet, polygon: [[6.3, 12.4], [12.4, 12.4], [12.4, 22], [6.3, 22]]}
  - {name: ward_5, type: Ward, polygon: [[12.4, 12.4], [17.4, 12.4], [17.4, 22], [12.4, 22]]}
  - {name: ward_6, type: Ward, polygon: [[17.4, 12.4], [22.2, 12.4], [22.2, 22], [17.4, 22]]}
  - {name: ward_7, type: Ward, polygon: [[22.2, 12.4], [28.3, 12.4], [28.3, 22], [22.2, 22]]}
  - {name: office, type: Office, polygon: [[28.3, 12.4], [35.6, 12.4], [35.6, 22], [28.3, 22]]}
  - {name: storage_room_2, type: "Storage Room", polygon: [[35.6, 12.4], [45, 12.4], [45, 22], [35.6, 22]]}
  - {name: corridor, type: Corridor, polygon: [[0, 9.9], [45, 9.9], [45, 12.4], [0, 12.4]]}
objects:
  - {name: toilet, class: toilet, position: [8, 12.86], size: [0.45, 0.7], height: 0.45}
  - {name: chair, class: chair, position: [0.36, 2.3], size: [0.5, 0.5], height: 0.9}
  - {name: chair_2, class: chair, position: [3.75, 0.36], size: [0.5, 0.5], height: 0.9}
  - {name: chair_3, class: chair, position: [1.15, 0.36], size: [0.5, 0.5], height: 0.9}
  - {name: plant, class: plant, position: [2.3, 0.36], size: [0.5, 0.5], height: 1.2}
  - {name: table, class: table, position: [2.55, 5.9], size: [0.6, 1.2], height: 0.5}
  - {name: cabinet, class: cabinet, position: [12.65, 9.49], size: [1.2, 0.6], height: 1.8}
  - {name: crate, class: crate, position: [8.1, 0.51], size: [0.8, 0.8], height: 0.8}
  - {name: crate_2, class: crate, position: [6.81, 8.7], size: [0.8, 0.8], height: 0.8}
  - {name: barrel, class: barrel, position: [11.55, 6.25], size: [0.6, 0.6], height: 1}
  - {name: hospital_bed, class: hospital_bed, position: [14.66, 4.05], size: [2.1, 1], height: 0.8}
  - {name: hospital_bed_2, class: hospital_bed, position: [17.54, 5.95], size: [2.1, 1], height: 0.8}
  - {name: hospital_bed_3, class: hospital_bed, position: [14.66, 7.35], size: [2.1, 1], height: 0.8}
  - {name: iv_stand, class: iv_stand, position: [17.75, 1.1], size: [0.4, 0.4], height: 1.8}
  - {name: medical_cart, class: medical_cart, position: [18.05, 0.36], size: [0.8, 0.5], height: 1}
  - {name: monitor, class: monitor, position: [13.76, 9.1], size: [0.3, 0.4], height: 1.4}
  - {name: chair_4, class: chair, position: [23.54, 7.2], size: [0.5, 0.5], height: 0.9}
  - {name: chair_5, class: chair, position: [22.65, 0.36], size: [0.5, 0.5], height: 0.9}
  - {name: chair_6, class: chair, position: [23.54, 2.8], size: [0.5, 0.5], height: 0.9}
  - {name: plant_2, class: plant, position: [19.06, 4.85], size: [0.5, 0.5], height: 1.2}
  - {name: table_2, class: table, position: [21.45, 3.15], size: [0.6, 1.2], height: 0.5}
  - {name: hospital_bed_4, class: hospital_bed, position: [28.65, 4.85], size: [2.1, 1], height: 0.8}
  - {name: hospital_bed_5, class: hospital_bed, position: [25.06, 5.65], size: [2.1, 1], height: 0.8}
  - {name: hospital_bed_6, class: hospital_bed, position: [25.06, 0.8], size: [2.1, 1], height: 0.8}
  - {name: iv_stand_2, class: iv_stand, position: [26, 1.95], size: [0.4, 0.4], height: 1.8}
  - {name: medical_cart_2, class: medical_cart, position: [29.45, 1.55], size: [0.5, 0.8], height: 1}
  - {name: monitor_2, class: monitor, position: [28.55, 9.64], size: [0.4, 0.3], height: 1.4}
  - {name: hospital_bed_7, class: hospital_bed, position: [33.4, 1.16], size: [1, 2.1], height: 0.8}
  - {name: hospital_bed_8, class: hospital_bed, position: [30.96, 7.35], size: [2.1, 1], height: 0.8}
  - {name: hospital_bed_9, class: hospital_bed, position: [30.96, 1.5], size: [2.1, 1], height: 0.8}
  - {name: iv_stand_3, class: iv_stand, position: [31.05, 8.75], size: [0.4, 0.4], height: 1.8}
  - {name: medical_cart_3, class: medical_cart, position: [30.16, 3.35], size: [0.5, 0.8], height: 1}
  - {name: monitor_3, class: monitor, position: [34.05, 5], size: [0.3, 0.4], height: 1.4}
  - {name: desk, class: desk, position: [34.8, 2.4], size: [0.8, 2], height: 0.9}
  - {name: plant_3, class: plant, position: [44.65, 2.4], size: [0.5, 0.5], height: 1.2}
  - {name: chair_7, class: chair, position: [44.65, 0.4], size: [0.5, 0.5], height: 0.9}
  - {name: hospital_bed_10, class: hospital_bed, position: [1.16, 18.95], size: [2.1, 1], height: 0.8}
  - {name: hospital_bed_11, class: hospital_bed, position: [4.85, 13.56], size: [1, 2.1], height: 0.8}
  - {name: hospital_bed_12, class: hospital_bed, position: [1.16, 15.95], size: [2.1, 1], height: 0.8}
  - {name: iv_stand_4, class: iv_stand, position: [3, 16.25], size: [0.4, 0.4], height: 1.8}
  - {name: medical_cart_4, class: medical_cart, position: [5.94, 15.3], size: [0.5, 0.8], height: 1}
  - {name: monitor_4, class: monitor, position: [0.6, 21.75], size: [0.4, 0.3], height: 1.4}
  - {name: sink, class: sink, position: [6.63, 17.35], size: [0.45, 0.5], height: 0.9}
  - {name: hospital_bed_13, class: hospital_bed, position: [15.1, 20.85], size: [1, 2.1], height: 0.8}
  - {name: hospital_bed_14, class: hospital_bed, position: [13.56, 17.25], size: [2.1, 1], height: 0.8}
  - {name: hospital_bed_15, class: hospital_bed, position: [16.24, 18], size: [2.1, 1], height: 0.8}
  - {name: iv_stand_5, class: iv_stand, position: [15.9, 16.55], size: [0.4, 0.4], height: 1.8}
  - {name: medical_cart_5, class: medical_cart, position: [17.04, 14.5], size: [0.5, 0.8], height: 1}
  - {name: monitor_5, class: monitor, position: [13.45, 21.75], size: [0.4, 0.3], height: 1.4}
  - {name: hospital_bed_16, class: hospital_bed, position: [18.56, 14.95], size: [2.1, 1], height: 0.8}
  - {name: hospital_bed_17, class: hospital_bed, position: [18.55, 20.85], size: [1, 2.1], height: 0.8}
  - {name: hospital_bed_18, class: hospital_bed, position: [20.25, 20.85], size: [1, 2.1], height: 0.8}
  - {name: iv_stand_6, class: iv_stand, position: [20.55, 18.3], size: [0.4, 0.4], height: 1.8}
  - {name: medical_cart_6, class: medical_cart, position: [21.85, 18.65], size: [0.5, 0.8], height: 1}
  - {name: monitor_6, class: monitor, position: [17.65, 13.15], size: [0.3, 0.4], height: 1.4}
  - {name: hospital_bed_19, class: hospital_bed, position: [26.25, 20.85], size: [1, 2.1], height: 0.8}
  - {name: hospital_bed_20, class: hospital_bed, position: [23.36, 14.2], size: [2.1, 1], height: 0.8}
  - {name: hospital_bed_21, class: hospital_bed, position: [23.36, 19.25], size: [2.1, 1], height: 0.8}
  - {name: iv_stand_7, class: iv_stand, position: [24.85, 16.6], size: [0.4, 0.4], height: 1.8}
  - {name: medical_cart_7, class: medical_cart, position: [24.55, 21.65], size: [0.8, 0.5], height: 1}
  - {name: monitor_7, class: monitor, position: [28.05, 15.4], size: [0.3, 0.4], height: 1.4}
  - {name: desk_2, class: desk, position: [34.45, 12.91], size: [1.6, 0.8], height: 0.75}
  - {name: chair_8, class: chair, position: [32.1, 16.95], size: [0.5, 0.5], height: 0.9}
  - {name: bookshelf, class: bookshelf, position: [31, 21.7], size: [1.2, 0.4], height: 1.9}
  - {name: cabinet_2, class: cabinet, position: [28.95, 21.65], size: [0.8, 0.5], height: 1}
  - {name: cabinet_3, class: cabinet, position: [44.6, 20.85], size: [0.6, 1.2], height: 1.8}
  - {name: crate_3, class: crate, position: [36.1, 15.2], size: [0.8, 0.8], height: 0.8}
  - {name: crate_4, class: crate, position: [44.5, 16.05], size: [0.8, 0.8], height: 0.8}
  - {name: barrel_2, class: barrel, position: [39.3, 15.7], size: [0.6, 0.6], height: 1}
  - {name: wheelchair, class: wheelchair, position: [44.55, 11.8], size: [0.7, 0.6], height: 0.9}
  - {name: medical_cart_8, class: medical_cart, position: [0.36, 11.15], size: [0.5, 0.8], height: 1}
  - {name: plant_4, class: plant, position: [6.7, 10.26], size: [0.5, 0.5], height: 1.2}
robots:
  - {id: 0, start: [39.15, 8.3, 1.571]}
  - {id: 1, start: [40.15, 8.3, 1.571]}
  - {id: 2, start: [39.65, 7.4, 1.571]}
mission:
  instruction: "Find a toilet."
  success:
    objects: [toilet]
    rooms: [restroom]
    doors_opened: []
  budget_s: 1200
