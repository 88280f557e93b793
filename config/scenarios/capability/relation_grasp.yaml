# Capability task 2 (paper, Table 3): relation-based grasping. One book lies
# on the study's table, another stands on the bookshelf by the north wall;
# only the one on the table is wanted, and only a manipulator can pick it.
name: relation_grasp
size: [12.0, 8.0]
walls:
  - [[0,0],[12,0],[12,8],[0,8],[0,0]]
  - [[6,0],[6,3.4]]
  - [[6,4.6],[6,8]]
rooms:
  - {name: study, type: Office, polygon: [[0,0],[6,0],[6,8],[0,8]]}
  - {name: living_room, type: Living Room, polygon: [[6,0],[12,0],[12,8],[6,8]]}
objects:
  - {name: table, class: table, position: [3.2, 3.0], size: [0.8, 1.4], height: 0.75}
  - {name: table_book, class: book, position: [3.42, 3.2], size: [0.2, 0.26], height: 0.85}
  - {name: bookshelf, class: bookshelf, position: [2.5, 7.6], size: [1.4, 0.5], height: 1.9}
  - {name: shelf_book, class: book, position: [2.5, 7.27], size: [0.26, 0.14], height: 1.25}
  - {name: chair, class: chair, position: [2.2, 3.0], size: [0.5, 0.5], height: 0.9}
  - {name: sofa, class: sofa, position: [9.0, 7.3], size: [2.0, 0.8], height: 0.9}
  - {name: lamp, class: lamp, position: [11.5, 0.5], size: [0.3, 0.3], height: 1.6}
robots:
  - {id: 0, start: [10.0, 2.0, 3.14]}
  - {id: 1, start: [10.0, 6.0, 3.14]}
  - {id: 2, start: [10.5, 4.0, 3.14]}
mission:
  instruction: "Pick up the book on the table."
  success:
    picked: [table_book]
  budget_s: 300
