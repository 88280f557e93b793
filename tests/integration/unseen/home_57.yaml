# Generated building (home 57, dvlc-world generate --seed 57), kept as a fixture:
# a failure of the agent on buildings it had not been run on before (each test says what went wrong).
name: home_57
size: [25.5, 17]
walls:
  - [[0, 0], [25.5, 0], [25.5, 17], [0, 17], [0, 0]]
  - [[17.5, 0], [17.5, 9.45]]
  - [[17.5, 10.5], [17.5, 13.75]]
  - [[17.5, 14.95], [17.5, 17]]
  - [[10.3, 0], [10.3, 0.55]]
  - [[10.3, 1.7], [10.3, 17]]
  - [[0, 9.4], [1.6, 9.4]]
  - [[2.65, 9.4], [8.15, 9.4]]
  - [[9.35, 9.4], [10.3, 9.4]]
  - [[4, 0], [4, 2.85]]
  - [[4, 3.9], [4, 9.4]]
  - [[0, 5.3], [0.85, 5.3]]
  - [[2, 5.3], [4, 5.3]]
  - [[4, 5.8], [7.9, 5.8]]
  - [[8.95, 5.8], [10.3, 5.8]]
  - [[3.5, 9.4], [3.5, 15.25]]
  - [[3.5, 16.35], [3.5, 17]]
  - [[10.3, 7.7], [14.35, 7.7]]
  - [[15.5, 7.7], [17.5, 7.7]]
  - [[10.3, 12.2], [10.85, 12.2]]
  - [[12, 12.2], [17.5, 12.2]]
  - [[13.6, 7.7], [13.6, 8.4]]
  - [[13.6, 9.4], [13.6, 12.2]]
  - [[17.5, 8.8], [23.6, 8.8]]
  - [[24.8, 8.8], [25.5, 8.8]]
  - [[20.7, 0], [20.7, 1.75]]
  - [[20.7, 2.75], [20.7, 8.8]]
  - [[20.7, 5.4], [23.15, 5.4]]
  - [[24.3, 5.4], [25.5, 5.4]]
  - [[22.1, 8.8], [22.1, 13.95]]
  - [[22.1, 15.1], [22.1, 17]]
doors:
  - {id: door_1, segment: [[17.5, 9.45], [17.5, 10.5]], state: open}
  - {id: door_2, segment: [[17.5, 13.75], [17.5, 14.95]], state: open}
  - {id: door_3, segment: [[10.3, 0.55], [10.3, 1.7]], state: open}
  - {id: door_4, segment: [[1.6, 9.4], [2.65, 9.4]], state: open}
  - {id: door_5, segment: [[8.15, 9.4], [9.35, 9.4]], state: open}
  - {id: door_6, segment: [[4, 2.85], [4, 3.9]], state: open}
  - {id: door_7, segment: [[0.85, 5.3], [2, 5.3]], state: open}
  - {id: door_8, segment: [[7.9, 5.8], [8.95, 5.8]], state: open}
  - {id: door_9, segment: [[3.5, 15.25], [3.5, 16.35]], state: open}
  - {id: door_10, segment: [[14.35, 7.7], [15.5, 7.7]], state: open}
  - {id: door_11, segment: [[10.85, 12.2], [12, 12.2]], state: open}
  - {id: door_12, segment: [[13.6, 8.4], [13.6, 9.4]], state: open}
  - {id: door_13, segment: [[23.6, 8.8], [24.8, 8.8]], state: closed}
  - {id: door_14, segment: [[20.7, 1.75], [20.7, 2.75]], state: open}
  - {id: door_15, segment: [[23.15, 5.4], [24.3, 5.4]], state: open}
  - {id: door_16, segment: [[22.1, 13.95], [22.1, 15.1]], state: open}
rooms:
  - {name: office_1, type: Office, polygon: [[0, 0], [4, 0], [4, 5.3], [0, 5.3]]}
  - {name: bedroom_1, type: Bedroom, polygon: [[0, 5.3], [4, 5.3], [4, 9.4], [0, 9.4]]}
  - {name: bedroom_2, type: Bedroom, polygon: [[4, 0], [10.3, 0], [10.3, 5.8], [4, 5.8]]}
  - {name: storage_room, type: "Storage Room", polygon: [[4, 5.8], [10.3, 5.8], [10.3, 9.4], [4, 9.4]]}
  - {name: bedroom_3, type: Bedroom, polygon: [[0, 9.4], [3.5, 9.4], [3.5, 17], [0, 17]]}
  - {name: kitchen, type: Kitchen, polygon: [[3.5, 9.4], [10.3, 9.4], [10.3, 17], [3.5, 17]]}
  - {name: living_room, type: "Living Room", polygon: [[10.3, 0], [17.5, 0], [17.5, 7.7], [10.3, 7.7]]}
  - {name: bathroom, type: Bathroom, polygon: [[10.3, 7.7], [13.6, 7.7], [13.6, 12.2], [10.3, 12.2]]}
  - {name: bedroom_4, type: Bedroom, polygon: [[13.6, 7.7], [17.5, 7.7], [17.5, 12.2], [13.6, 12.2]]}
  - {name: office_2, type: Office, polygon: [[10.3, 12.2], [17.5, 12.2], [17.5, 17], [10.3, 17]]}
  - {name: dining_room, type: "Dining Room", polygon: [[17.5, 0], [20.7, 0], [20.7, 8.8], [17.5, 8.8]]}
  - {name: laundry_room, type: "Laundry Room", polygon: [[20.7, 0], [25.5, 0], [25.5, 5.4], [20.7, 5.4]]}
  - {name: bedroom_5, type: Bedroom, polygon: [[20.7, 5.4], [25.5, 5.4], [25.5, 8.8], [20.7, 8.8]]}
  - {name: bedroom_6, type: Bedroom, polygon: [[17.5, 8.8], [22.1, 8.8], [22.1, 17], [17.5, 17]]}
  - {name: hallway, type: Hallway, polygon: [[22.1, 8.8], [25.5, 8.8], [25.5, 17], [22.1, 17]]}
objects:
  - {name: backpack, class: backpack, position: [24.1, 7], size: [0.3, 0.4], height: 0.5}
  - {name: desk, class: desk, position: [2.8, 0.45], size: [1.4, 0.7], height: 0.75}
  - {name: chair, class: chair, position: [2.6, 2.45], size: [0.5, 0.5], height: 0.9}
  - {name: bookshelf, class: bookshelf, position: [0.85, 0.31], size: [1.2, 0.4], height: 1.9}
  - {name: cabinet, class: cabinet, position: [0.36, 3.55], size: [0.5, 0.6], height: 1}
  - {name: bed, class: bed, position: [2.9, 7.7], size: [2, 1.6], height: 0.6}
  - {name: wardrobe, class: wardrobe, position: [0.4, 7.35], size: [0.6, 1.6], height: 2}
  - {name: lamp, class: lamp, position: [3.2, 5.61], size: [0.4, 0.4], height: 0.6}
  - {name: bed_2, class: bed, position: [9.2, 4.1], size: [2, 1.6], height: 0.6}
  - {name: wardrobe_2, class: wardrobe, position: [5.5, 0.4], size: [1.6, 0.6], height: 2}
  - {name: lamp_2, class: lamp, position: [4.31, 1.35], size: [0.4, 0.4], height: 0.6}
  - {name: cabinet_2, class: cabinet, position: [4.36, 7.6], size: [0.5, 0.8], height: 1.8}
  - {name: crate, class: crate, position: [4.65, 6.31], size: [0.8, 0.8], height: 0.8}
  - {name: crate_2, class: crate, position: [9.8, 8], size: [0.8, 0.8], height: 0.8}
  - {name: bed_3, class: bed, position: [1.11, 14.8], size: [2, 1.6], height: 0.6}
  - {name: wardrobe_3, class: wardrobe, position: [0.4, 10.55], size: [0.6, 1.6], height: 2}
  - {name: lamp_3, class: lamp, position: [1.5, 16.7], size: [0.4, 0.4], height: 0.6}
  - {name: refrigerator, class: refrigerator, position: [3.96, 12.6], size: [0.7, 0.7], height: 1.8}
  - {name: stove, class: stove, position: [5.15, 9.81], size: [0.8, 0.6], height: 0.9}
  - {name: sink, class: sink, position: [9.95, 14.65], size: [0.5, 0.6], height: 0.9}
  - {name: table, class: table, position: [6.5, 13.5], size: [1.4, 0.8], height: 0.75}
  - {name: chair_2, class: chair, position: [8.7, 12.85], size: [0.45, 0.45], height: 0.9}
  - {name: chair_3, class: chair, position: [9.3, 11.5], size: [0.45, 0.45], height: 0.9}
  - {name: sofa, class: sofa, position: [16.95, 4.05], size: [0.9, 2], height: 0.9}
  - {name: tv, class: tv, position: [14.5, 0.16], size: [1.2, 0.1], height: 1.5}
  - {name: table_2, class: table, position: [14.8, 5.95], size: [0.6, 1], height: 0.45}
  - {name: bookshelf_2, class: bookshelf, position: [13, 0.31], size: [1.2, 0.4], height: 1.9}
  - {name: plant, class: plant, position: [12, 0.36], size: [0.5, 0.5], height: 1.2}
  - {name: lamp_4, class: lamp, position: [11.7, 7.39], size: [0.4, 0.4], height: 1.6}
  - {name: toilet, class: toilet, position: [11.6, 8.16], size: [0.45, 0.7], height: 0.45}
  - {name: sink_2, class: sink, position: [13.27, 11.8], size: [0.45, 0.5], height: 0.9}
  - {name: bathtub, class: bathtub, position: [10.78, 9.45], size: [0.75, 1.7], height: 0.55}
  - {name: washing_machine, class: washing_machine, position: [13.19, 11], size: [0.6, 0.6], height: 0.9}
  - {name: bed_4, class: bed, position: [15.7, 11.09], size: [1.6, 2], height: 0.6}
  - {name: wardrobe_4, class: wardrobe, position: [14.01, 11.25], size: [0.6, 1.6], height: 2}
  - {name: lamp_5, class: lamp, position: [17.2, 11.85], size: [0.4, 0.4], height: 0.6}
  - {name: desk_2, class: desk, position: [16.1, 12.66], size: [1.4, 0.7], height: 0.75}
  - {name: chair_4, class: chair, position: [14.75, 13.85], size: [0.5, 0.5], height: 0.9}
  - {name: bookshelf_3, class: bookshelf, position: [13.9, 12.5], size: [1.2, 0.4], height: 1.9}
  - {name: cabinet_3, class: cabinet, position: [16.15, 16.65], size: [0.6, 0.5], height: 1}
  - {name: table_3, class: table, position: [19.05, 6.3], size: [1.8, 1], height: 0.75}
  - {name: chair_5, class: chair, position: [19.55, 4.75], size: [0.45, 0.45], height: 0.9}
  - {name: chair_6, class: chair, position: [19.2, 8], size: [0.45, 0.45], height: 0.9}
  - {name: plant_2, class: plant, position: [19.35, 0.36], size: [0.5, 0.5], height: 1.2}
  - {name: washing_machine_2, class: washing_machine, position: [23.85, 0.4], size: [0.6, 0.6], height: 0.9}
  - {name: cabinet_4, class: cabinet, position: [25.15, 2.55], size: [0.5, 0.8], height: 1}
  - {name: bed_5, class: bed, position: [21.81, 7.15], size: [2, 1.6], height: 0.6}
  - {name: lamp_6, class: lamp, position: [21.4, 8.5], size: [0.4, 0.4], height: 0.6}
  - {name: bed_6, class: bed, position: [19.55, 9.91], size: [1.6, 2], height: 0.6}
  - {name: wardrobe_5, class: wardrobe, position: [21.7, 10.2], size: [0.6, 1.6], height: 2}
  - {name: lamp_7, class: lamp, position: [20.95, 16.7], size: [0.4, 0.4], height: 0.6}
  - {name: plant_3, class: plant, position: [25.15, 14.4], size: [0.5, 0.5], height: 1.2}
robots:
  - {id: 0, start: [13.27, 3.81, 1.82]}
  - {id: 1, start: [14.24, 4.06, 1.82]}
  - {id: 2, start: [13.97, 3.07, 1.82]}
mission:
  instruction: "Look for the rucksack and check the dining room."
  success:
    objects: [backpack]
    rooms: [dining_room]
    doors_opened: []
  budget_s: 1150
