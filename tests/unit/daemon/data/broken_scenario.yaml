# A scenario with two mistakes: the clock stands outside the building, and
# the success criteria use a key the format does not have (`found`).
name: broken_scenario
size: [12.0, 8.0]
walls:
  - [[0,0],[12,0],[12,8],[0,8],[0,0]]
rooms:
  - {name: bedroom, type: Bedroom, polygon: [[0,0],[12,0],[12,8],[0,8]]}
objects:
  - {name: clock, class: clock, position: [25.0, 7.85], size: [0.4, 0.1], height: 1.8}
robots:
  - {id: 0, start: [10.0, 2.0, 3.14]}
mission:
  instruction: "Find the clock."
  success:
    found: [clock]
  budget_s: 300
