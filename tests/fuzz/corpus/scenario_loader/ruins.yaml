# A collapsed building, 32 x 32 m: the outer wall stands, inside are broken
# walls at odd angles, the shell of one hall with four breaches, and rubble.
# Two survivors: one lying in the hall, one sitting in the north-west corner.
# The robots start in the south-west corner.
name: ruins
size: [32.0, 32.0]
walls:
  - [[0,0],[32,0],[32,32],[0,32],[0,0]]
  - [[6,2],[9.5,8]]
  - [[4,12],[10,10.5],[12.5,14]]
  - [[14,3],[20,5.5]]
  - [[23,2],[26.5,7],[30,8]]
  - [[16,9],[15,15]]
  - [[5,18],[9,21],[8,25.5]]
  - [[2,28],[7.5,29.5]]
  - [[12,24],[15.5,28.5]]
  - [[20,24],[26,23],[28.5,27.5]]
  - [[27,11],[30.5,16]]
  - [[11,16.5],[13.5,19.5]]
  - [[28,20],[30,22.5]]
  # the hall: corners (18,12) (25,14) (23.5,20) (16.5,18), breached on every side
  - [[17.63,13.5],[18,12],[21,12.86]]
  - [[22.5,13.29],[25,14],[24.4,16.4]]
  - [[23.9,18.4],[23.5,20],[19.5,18.86]]
  - [[18,18.43],[16.5,18],[17.25,15]]
doors: []
rooms:
  - {name: hall, type: Collapsed Hall, polygon: [[18,12],[25,14],[23.5,20],[16.5,18]]}
objects:
  - {name: survivor_1, class: person, position: [21.8, 16.6], size: [1.7, 0.5], height: 0.4, yaw: 0.3}
  - {name: survivor_2, class: person, position: [6.5, 24.0], size: [0.6, 0.6], height: 1.0}
  - {name: rubble_1, class: rubble, position: [12.0, 6.0], size: [1.2, 0.8], height: 0.8, yaw: 0.5}
  - {name: rubble_2, class: rubble, position: [8.0, 14.5], size: [1.0, 1.0], height: 0.6, yaw: 0.2}
  - {name: rubble_3, class: rubble, position: [19.0, 8.0], size: [1.5, 0.9], height: 0.9, yaw: 1.1}
  - {name: rubble_4, class: rubble, position: [27.0, 4.0], size: [1.0, 0.7], height: 0.5, yaw: 2.0}
  - {name: rubble_5, class: rubble, position: [14.0, 21.0], size: [1.3, 1.0], height: 1.0, yaw: 0.7}
  - {name: rubble_6, class: rubble, position: [22.0, 27.0], size: [1.0, 1.0], height: 0.7, yaw: 0.3}
  - {name: rubble_7, class: rubble, position: [28.5, 30.0], size: [1.4, 0.8], height: 0.8, yaw: 0.9}
  - {name: rubble_8, class: rubble, position: [4.0, 21.0], size: [0.9, 0.9], height: 0.6, yaw: 0.4}
  - {name: rubble_9, class: rubble, position: [10.0, 29.0], size: [1.2, 0.6], height: 0.5, yaw: 1.3}
  - {name: rubble_10, class: rubble, position: [30.0, 13.0], size: [0.8, 0.8], height: 0.6, yaw: 0.6}
  - {name: rubble_11, class: rubble, position: [16.0, 30.0], size: [1.0, 1.6], height: 0.9, yaw: 0.2}
  - {name: rubble_12, class: rubble, position: [2.5, 16.0], size: [0.8, 0.6], height: 0.4, yaw: 1.0}
  - {name: rubble_13, class: rubble, position: [24.0, 10.0], size: [1.1, 0.7], height: 0.7, yaw: 2.4}
  - {name: rubble_14, class: rubble, position: [20.3, 14.8], size: [1.0, 0.8], height: 0.6, yaw: 0.8}
  - {name: barrel_1, class: barrel, position: [9.0, 3.0], size: [0.6, 0.6], height: 1.0}
  - {name: crate_1, class: crate, position: [26.0, 17.5], size: [0.8, 0.8], height: 0.8, yaw: 0.4}
  - {name: backpack, class: backpack, position: [13.0, 11.0], size: [0.4, 0.3], height: 0.5, yaw: 0.7}
robots:
  - {id: 0, start: [2.0, 2.5, 0.785]}
  - {id: 1, start: [3.0, 2.5, 0.785]}
  - {id: 2, start: [2.5, 3.6, 0.785]}
mission:
  instruction: "Search the ruins for survivors."
  success:
    objects: [survivor_1, survivor_2]
  budget_s: 1500
