# A single-storey house, 24 x 16 m. A corridor (y 7..9) runs the full width;
# garage, kitchen and living room lie south of it, two bedrooms, a bathroom
# and an office north of it. The robots start in the living room; the clock
# hangs on the north wall of bedroom_1 and the garage is behind a closed door.
name: home
size: [24.0, 16.0]
walls:
  - [[0,0],[24,0],[24,16],[0,16],[0,0]]
  # south side of the corridor: garage door 3..4.1, kitchen door 10..11, living room opening 16..17.6
  - [[0,7],[3,7]]
  - [[4.1,7],[10,7]]
  - [[11,7],[16,7]]
  - [[17.6,7],[24,7]]
  - [[8,0],[8,7]]
  - [[14,0],[14,7]]
  # north side of the corridor: bedroom_1 5..6.1, bathroom 9.5..10.5, bedroom_2 14..15.1, office 20..21.1
  - [[0,9],[5,9]]
  - [[6.1,9],[9.5,9]]
  - [[10.5,9],[14,9]]
  - [[15.1,9],[20,9]]
  - [[21.1,9],[24,9]]
  - [[8,9],[8,16]]
  - [[12,9],[12,16]]
  - [[18,9],[18,16]]
doors:
  - {id: garage_door, segment: [[3,7],[4.1,7]], state: closed}
  - {id: kitchen_door, segment: [[10,7],[11,7]], state: open}
  - {id: bedroom_1_door, segment: [[5,9],[6.1,9]], state: open}
  - {id: bathroom_door, segment: [[9.5,9],[10.5,9]], state: open}
  - {id: bedroom_2_door, segment: [[14,9],[15.1,9]], state: open}
  - {id: office_door, segment: [[20,9],[21.1,9]], state: closed}
rooms:
  - {name: garage, type: Garage, polygon: [[0,0],[8,0],[8,7],[0,7]]}
  - {name: kitchen, type: Kitchen, polygon: [[8,0],[14,0],[14,7],[8,7]]}
  - {name: living_room, type: Living Room, polygon: [[14,0],[24,0],[24,7],[14,7]]}
  - {name: corridor, type: Corridor, polygon: [[0,7],[24,7],[24,9],[0,9]]}
  - {name: bedroom_1, type: Bedroom, polygon: [[0,9],[8,9],[8,16],[0,16]]}
  - {name: bathroom, type: Bathroom, polygon: [[8,9],[12,9],[12,16],[8,16]]}
  - {name: bedroom_2, type: Bedroom, polygon: [[12,9],[18,9],[18,16],[12,16]]}
  - {name: office, type: Office, polygon: [[18,9],[24,9],[24,16],[18,16]]}
objects:
  # garage
  - {name: car, class: car, position: [4.0, 3.2], size: [4.5, 1.9], height: 1.4, color: red}
  - {name: toolbox, class: toolbox, position: [7.3, 0.5], size: [0.6, 0.35], height: 0.4}
  - {name: bicycle, class: bicycle, position: [0.6, 5.5], size: [0.6, 1.7], height: 1.0}
  # kitchen
  - {name: refrigerator, class: refrigerator, position: [8.5, 6.3], size: [0.7, 0.7], height: 1.8}
  - {name: stove, class: stove, position: [12.0, 0.45], size: [0.8, 0.6], height: 0.9}
  - {name: kitchen_sink, class: sink, position: [13.1, 0.45], size: [0.6, 0.5], height: 0.9}
  - {name: kitchen_table, class: table, position: [11.0, 3.5], size: [1.6, 0.9], height: 0.75}
  - {name: kitchen_chair_1, class: chair, position: [9.8, 3.5], size: [0.45, 0.45], height: 0.9}
  - {name: kitchen_chair_2, class: chair, position: [12.2, 3.5], size: [0.45, 0.45], height: 0.9}
  - {name: cup, class: cup, position: [11.3, 3.6], size: [0.1, 0.1], height: 0.85}
  # living room
  - {name: sofa, class: sofa, position: [20.5, 2.5], size: [2.2, 0.9], height: 0.9}
  - {name: coffee_table, class: table, position: [20.5, 4.0], size: [1.2, 0.6], height: 0.45}
  - {name: tv, class: tv, position: [20.5, 6.85], size: [1.2, 0.1], height: 1.5}
  - {name: living_plant, class: plant, position: [23.4, 0.6], size: [0.5, 0.5], height: 1.2}
  - {name: floor_lamp, class: lamp, position: [14.6, 0.6], size: [0.4, 0.4], height: 1.6}
  - {name: bookshelf, class: bookshelf, position: [23.6, 4.5], size: [0.5, 1.6], height: 1.9}
  # corridor
  - {name: fire_extinguisher, class: fire_extinguisher, position: [0.4, 8.0], size: [0.3, 0.3], height: 0.6}
  - {name: corridor_plant, class: plant, position: [23.6, 8.0], size: [0.5, 0.5], height: 1.2}
  # bedroom_1
  - {name: bed_1, class: bed, position: [2.0, 13.0], size: [2.0, 1.6], height: 0.6}
  - {name: wardrobe_1, class: wardrobe, position: [7.3, 14.5], size: [0.6, 1.8], height: 2.0}
  - {name: clock, class: clock, position: [4.5, 15.85], size: [0.4, 0.1], height: 1.8, shows: "10:10"}
  - {name: bedside_lamp, class: lamp, position: [0.5, 15.5], size: [0.4, 0.4], height: 0.6}
  # bathroom
  - {name: toilet, class: toilet, position: [11.5, 15.4], size: [0.45, 0.7], height: 0.45}
  - {name: bathroom_sink, class: sink, position: [8.5, 13.0], size: [0.5, 0.6], height: 0.9}
  - {name: bathtub, class: bathtub, position: [10.0, 15.4], size: [1.7, 0.75], height: 0.55}
  - {name: washing_machine, class: washing_machine, position: [11.55, 10.5], size: [0.6, 0.6], height: 0.9}
  # bedroom_2
  - {name: bed_2, class: bed, position: [15.0, 14.0], size: [1.6, 2.0], height: 0.6}
  - {name: wardrobe_2, class: wardrobe, position: [12.4, 12.0], size: [0.6, 1.6], height: 2.0}
  - {name: backpack, class: backpack, position: [16.5, 10.0], size: [0.4, 0.3], height: 0.5}
  # office
  - {name: desk, class: desk, position: [21.0, 15.3], size: [1.4, 0.7], height: 0.75}
  - {name: computer, class: computer, position: [21.0, 15.4], size: [0.4, 0.3], height: 1.2}
  - {name: office_chair, class: chair, position: [21.0, 14.4], size: [0.5, 0.5], height: 0.9}
  - {name: office_bookshelf, class: bookshelf, position: [23.65, 12.0], size: [0.5, 1.8], height: 1.9}
  - {name: filing_cabinet, class: cabinet, position: [18.5, 10.0], size: [0.6, 0.5], height: 1.0}
robots:
  - {id: 0, start: [17.0, 3.5, 1.5708]}
  - {id: 1, start: [18.0, 3.5, 1.5708]}
  - {id: 2, start: [17.5, 2.4, 1.5708]}
mission:
  instruction: "Find the clock and check the garage."
  success:
    objects: [clock]
    rooms: [garage]
    doors_opened: [garage_door]
  budget_s: 900
