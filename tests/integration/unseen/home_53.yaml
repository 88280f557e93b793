# Generated building (home 53, dvlc-world generate --seed 53), kept as a fixture:
# a failure of the agent on buildings it had not been run on before (each test says what went wrong).
name: home_53
size: [23, 14.5]
walls:
  - [[0, 0], [23, 0], [23, 14.5], [0, 14.5], [0, 0]]
  - [[7.9, 0], [7.9, 11.5]]
  - [[7.9, 12.7], [7.9, 14.5]]
  - [[0, 3.4], [4.15, 3.4]]
  - [[5.2, 3.4], [7.9, 3.4]]
  - [[0, 8.6], [4, 8.6]]
  - [[5.15, 8.6], [7.9, 8.6]]
  - [[7.9, 10.4], [13.25, 10.4]]
  - [[14.3, 10.4], [15.5, 10.4]]
  - [[16.65, 10.4], [23, 10.4]]
  - [[12.6, 0], [12.6, 2.05]]
  - [[12.6, 3.15], [12.6, 6.1]]
  - [[12.6, 7.2], [12.6, 10.4]]
  - [[7.9, 5.2], [10.8, 5.2]]
  - [[11.85, 5.2], [12.6, 5.2]]
  - [[17.2, 0], [17.2, 5.3]]
  - [[17.2, 6.45], [17.2, 8.6]]
  - [[17.2, 9.6], [17.2, 10.4]]
  - [[12.6, 4.6], [15.25, 4.6]]
  - [[16.3, 4.6], [17.2, 4.6]]
  - [[17.2, 7.1], [19.85, 7.1]]
  - [[21, 7.1], [23, 7.1]]
  - [[14.8, 10.4], [14.8, 12.6]]
  - [[14.8, 13.75], [14.8, 14.5]]
doors:
  - {id: door_1, segment: [[7.9, 11.5], [7.9, 12.7]], state: closed}
  - {id: door_2, segment: [[4.15, 3.4], [5.2, 3.4]], state: closed}
  - {id: door_3, segment: [[4, 8.6], [5.15, 8.6]], state: open}
  - {id: door_4, segment: [[13.25, 10.4], [14.3, 10.4]], state: open}
  - {id: door_5, segment: [[15.5, 10.4], [16.65, 10.4]], state: open}
  - {id: door_6, segment: [[12.6, 2.05], [12.6, 3.15]], state: open}
  - {id: door_7, segment: [[12.6, 6.1], [12.6, 7.2]], state: open}
  - {id: door_8, segment: [[10.8, 5.2], [11.85, 5.2]], state: open}
  - {id: door_9, segment: [[17.2, 5.3], [17.2, 6.45]], state: open}
  - {id: door_10, segment: [[17.2, 8.6], [17.2, 9.6]], state: open}
  - {id: door_11, segment: [[15.25, 4.6], [16.3, 4.6]], state: open}
  - {id: door_12, segment: [[19.85, 7.1], [21, 7.1]], state: open}
  - {id: door_13, segment: [[14.8, 12.6], [14.8, 13.75]], state: open}
rooms:
  - {name: dining_room, type: "Dining Room", polygon: [[0, 0], [7.9, 0], [7.9, 3.4], [0, 3.4]]}
  - {name: bedroom_1, type: Bedroom, polygon: [[0, 3.4], [7.9, 3.4], [7.9, 8.6], [0, 8.6]]}
  - {name: living_room, type: "Living Room", polygon: [[0, 8.6], [7.9, 8.6], [7.9, 14.5], [0, 14.5]]}
  - {name: laundry_room, type: "Laundry Room", polygon: [[7.9, 0], [12.6, 0], [12.6, 5.2], [7.9, 5.2]]}
  - {name: storage_room, type: "Storage Room", polygon: [[7.9, 5.2], [12.6, 5.2], [12.6, 10.4], [7.9, 10.4]]}
  - {name: office_1, type: Office, polygon: [[12.6, 0], [17.2, 0], [17.2, 4.6], [12.6, 4.6]]}
  - {name: bedroom_2, type: Bedroom, polygon: [[12.6, 4.6], [17.2, 4.6], [17.2, 10.4], [12.6, 10.4]]}
  - {name: kitchen, type: Kitchen, polygon: [[17.2, 0], [23, 0], [23, 7.1], [17.2, 7.1]]}
  - {name: bathroom, type: Bathroom, polygon: [[17.2, 7.1], [23, 7.1], [23, 10.4], [17.2, 10.4]]}
  - {name: office_2, type: Office, polygon: [[7.9, 10.4], [14.8, 10.4], [14.8, 14.5], [7.9, 14.5]]}
  - {name: bedroom_3, type: Bedroom, polygon: [[14.8, 10.4], [23, 10.4], [23, 14.5], [14.8, 14.5]]}
objects:
  - {name: fire_extinguisher, class: fire_extinguisher, position: [22.75, 3.55], size: [0.3, 0.3], height: 0.6}
  - {name: table, class: table, position: [1.8, 1.65], size: [1.8, 1], height: 0.75}
  - {name: chair, class: chair, position: [5.5, 0.9], size: [0.45, 0.45], height: 0.9}
  - {name: chair_2, class: chair, position: [5.95, 2.15], size: [0.45, 0.45], height: 0.9}
  - {name: plant, class: plant, position: [0.36, 0.65], size: [0.5, 0.5], height: 1.2}
  - {name: bed, class: bed, position: [0.95, 7.49], size: [1.6, 2], height: 0.6}
  - {name: wardrobe, class: wardrobe, position: [7.5, 7.25], size: [0.6, 1.6], height: 2}
  - {name: lamp, class: lamp, position: [0.31, 4.5], size: [0.4, 0.4], height: 0.6}
  - {name: sofa, class: sofa, position: [1.8, 9.15], size: [2, 0.9], height: 0.9}
  - {name: tv, class: tv, position: [1.65, 14.34], size: [1.2, 0.1], height: 1.5}
  - {name: table_2, class: table, position: [4.25, 9.9], size: [1, 0.6], height: 0.45}
  - {name: bookshelf, class: bookshelf, position: [0.31, 10.55], size: [0.4, 1.2], height: 1.9}
  - {name: plant_2, class: plant, position: [2.9, 14.15], size: [0.5, 0.5], height: 1.2}
  - {name: lamp_2, class: lamp, position: [0.31, 9], size: [0.4, 0.4], height: 1.6}
  - {name: washing_machine, class: washing_machine, position: [9.25, 4.8], size: [0.6, 0.6], height: 0.9}
  - {name: cabinet, class: cabinet, position: [8.6, 0.36], size: [0.8, 0.5], height: 1}
  - {name: cabinet_2, class: cabinet, position: [8.26, 8.3], size: [0.5, 0.8], height: 1.8}
  - {name: crate, class: crate, position: [8.7, 9.89], size: [0.8, 0.8], height: 0.8}
  - {name: crate_2, class: crate, position: [11.85, 9.89], size: [0.8, 0.8], height: 0.8}
  - {name: desk, class: desk, position: [14.95, 0.45], size: [1.4, 0.7], height: 0.75}
  - {name: chair_3, class: chair, position: [15.75, 2.9], size: [0.5, 0.5], height: 0.9}
  - {name: bookshelf_2, class: bookshelf, position: [16.9, 2.35], size: [0.4, 1.2], height: 1.9}
  - {name: cabinet_3, class: cabinet, position: [16.84, 0.55], size: [0.5, 0.6], height: 1}
  - {name: lamp_3, class: lamp, position: [13.8, 4.91], size: [0.4, 0.4], height: 0.6}
  - {name: refrigerator, class: refrigerator, position: [17.66, 3.65], size: [0.7, 0.7], height: 1.8}
  - {name: stove, class: stove, position: [17.61, 2.5], size: [0.6, 0.8], height: 0.9}
  - {name: sink, class: sink, position: [17.56, 1.55], size: [0.5, 0.6], height: 0.9}
  - {name: table_3, class: table, position: [19.6, 1.7], size: [1.4, 0.8], height: 0.75}
  - {name: chair_4, class: chair, position: [21.45, 2.5], size: [0.45, 0.45], height: 0.9}
  - {name: chair_5, class: chair, position: [19.2, 3.85], size: [0.45, 0.45], height: 0.9}
  - {name: toilet, class: toilet, position: [22.54, 10.05], size: [0.7, 0.45], height: 0.45}
  - {name: sink_2, class: sink, position: [22.67, 8.75], size: [0.45, 0.5], height: 0.9}
  - {name: bathtub, class: bathtub, position: [20.55, 9.92], size: [1.7, 0.75], height: 0.55}
  - {name: washing_machine_2, class: washing_machine, position: [18, 7.51], size: [0.6, 0.6], height: 0.9}
  - {name: desk_2, class: desk, position: [11.8, 14.05], size: [1.4, 0.7], height: 0.75}
  - {name: chair_6, class: chair, position: [12, 11.25], size: [0.5, 0.5], height: 0.9}
  - {name: bookshelf_3, class: bookshelf, position: [10.95, 10.71], size: [1.2, 0.4], height: 1.9}
  - {name: cabinet_4, class: cabinet, position: [9.7, 10.76], size: [0.6, 0.5], height: 1}
  - {name: bed_2, class: bed, position: [20.6, 13.4], size: [1.6, 2], height: 0.6}
  - {name: wardrobe_2, class: wardrobe, position: [22.6, 12.65], size: [0.6, 1.6], height: 2}
  - {name: lamp_4, class: lamp, position: [20.35, 10.71], size: [0.4, 0.4], height: 0.6}
robots:
  - {id: 0, start: [3.22, 11.16, -2.44]}
  - {id: 1, start: [2.57, 11.92, -2.44]}
  - {id: 2, start: [3.58, 12.12, -2.44]}
mission:
  instruction: "Go find the fire extinguisher and check the kitchen."
  success:
    objects: [fire_extinguisher]
    rooms: [kitchen]
    doors_opened: []
  budget_s: 1150
