# Capability task 1 (paper, Table 3): appearance-based grasping. Two rooms
# joined by an open doorway; three cups of different colours stand on the
# kitchen table and only the red one is wanted. The drones cannot pick
# anything up, so whoever sees the red cup first has the manipulator fetch it.
name: appearance_grasp
size: [12.0, 8.0]
walls:
  - [[0,0],[12,0],[12,8],[0,8],[0,0]]
  - [[6,0],[6,3.4]]
  - [[6,4.6],[6,8]]
rooms:
  - {name: kitchen, type: Kitchen, polygon: [[0,0],[6,0],[6,8],[0,8]]}
  - {name: living_room, type: Living Room, polygon: [[6,0],[12,0],[12,8],[6,8]]}
objects:
  - {name: table, class: table, position: [3.2, 4.0], size: [0.8, 1.8], height: 0.75}
  - {name: green_cup, class: cup, position: [3.45, 3.4], size: [0.16, 0.16], height: 0.87, color: green}
  - {name: blue_cup, class: cup, position: [3.45, 4.0], size: [0.16, 0.16], height: 0.87, color: blue}
  - {name: red_cup, class: cup, position: [3.45, 4.6], size: [0.16, 0.16], height: 0.87, color: red}
  - {name: fridge, class: refrigerator, position: [0.5, 7.4], size: [0.7, 0.7], height: 1.8}
  - {name: stove, class: stove, position: [2.0, 0.45], size: [0.8, 0.6], height: 0.9}
  - {name: sofa, class: sofa, position: [9.0, 7.3], size: [2.0, 0.8], height: 0.9}
  - {name: tv, class: tv, position: [11.85, 4.0], size: [0.1, 1.0], height: 1.5}
robots:
  - {id: 0, start: [10.0, 2.0, 3.14]}
  - {id: 1, start: [10.0, 6.0, 3.14]}
  - {id: 2, start: [10.5, 4.0, 3.14]}
mission:
  instruction: "Pick up the red cup."
  success:
    picked: [red_cup]
  budget_s: 300
