# Capability task 3 (paper, Table 3): clock reading. A wall clock in the
# bedroom shows 3:40; the team must report the time it shows (within 5
# minutes), which takes reading its hands from the picture.
name: clock_reading
size: [12.0, 8.0]
walls:
  - [[0,0],[12,0],[12,8],[0,8],[0,0]]
  - [[6,0],[6,3.4]]
  - [[6,4.6],[6,8]]
rooms:
  - {name: bedroom, type: Bedroom, polygon: [[0,0],[6,0],[6,8],[0,8]]}
  - {name: living_room, type: Living Room, polygon: [[6,0],[12,0],[12,8],[6,8]]}
objects:
  - {name: clock, class: clock, position: [2.5, 7.85], size: [0.4, 0.1], height: 1.8, shows: "3:40"}
  - {name: bed, class: bed, position: [1.2, 2.0], size: [2.0, 1.6], height: 0.6}
  - {name: wardrobe, class: wardrobe, position: [0.4, 6.0], size: [0.6, 1.2], height: 2.0}
  - {name: sofa, class: sofa, position: [9.0, 7.3], size: [2.0, 0.8], height: 0.9}
  - {name: tv, class: tv, position: [11.85, 4.0], size: [0.1, 1.0], height: 1.5}
robots:
  - {id: 0, start: [10.0, 2.0, 3.14]}
  - {id: 1, start: [10.0, 6.0, 3.14]}
  - {id: 2, start: [10.5, 4.0, 3.14]}
mission:
  instruction: "What time does the clock show?"
  success:
    report_time: [clock]
  budget_s: 300
