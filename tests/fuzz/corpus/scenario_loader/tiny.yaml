name: tiny
size: [6.0, 4.0]
walls:
  - [[0,0],[6,0],[6,4],[0,4],[0,0]]
  - [[3,0],[3,1.5]]
  - [[3,2.5],[3,4]]
doors:
  - {id: d, segment: [[3,1.5],[3,2.5]], state: closed}
rooms:
  - {name: west, type: Bedroom, polygon: [[0,0],[3,0],[3,4],[0,4]]}
objects:
  - {name: clock, class: clock, position: [1.0, 3.8], size: [0.4, 0.1], height: 1.8}
robots:
  - {id: 0, start: [5.0, 2.0, 0.0]}
mission:
  instruction: "Find the clock."
  success: {objects: [clock], rooms: [west], doors_opened: [d]}
  budget_s: 300
