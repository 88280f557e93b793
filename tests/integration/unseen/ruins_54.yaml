# Generated building (ruins 54, dvlc-world generate --seed 54), kept as a fixture:
# a failure of the agent on buildings it had not been run on before (each test says what went wrong).
name: ruins_54
size: [28.5, 28.5]
walls:
  - [[0, 0], [28.5, 0], [28.5, 28.5], [0, 28.5], [0, 0]]
  - [[22.33, 1.71], [23.97, 5.85]]
  - [[24.64, 7.52], [24.94, 8.29]]
  - [[24.94, 8.29], [23.97, 8.67]]
  - [[22.39, 9.3], [17.71, 11.16]]
  - [[17.71, 11.16], [17.35, 10.26]]
  - [[16.73, 8.7], [15.1, 4.58]]
  - [[15.1, 4.58], [22.33, 1.71]]
  - [[2.5, 7.69], [10.52, 8.05]]
  - [[10.52, 8.05], [10.37, 11.23]]
  - [[10.28, 13.07], [10.2, 14.87]]
  - [[10.2, 14.87], [7.43, 14.74]]
  - [[5.99, 14.68], [2.19, 14.5]]
  - [[2.19, 14.5], [2.24, 13.46]]
  - [[2.31, 11.96], [2.5, 7.69]]
  - [[11.24, 18.7], [15.17, 16.78]]
  - [[19.67, 19.29], [17.4, 19.67]]
  - [[7.31, 22.13], [8.73, 22.83]]
  - [[15.75, 14.15], [12.82, 14.04], [12.23, 11.21]]
  - [[18.63, 15.45], [19.6, 16.7], [23.56, 16.77], [26.15, 13.3]]
  - [[24.1, 22.2], [22.33, 26.32], [20.05, 26.27], [18.61, 23.78]]
  - [[3.93, 17.88], [1.3, 18.5]]
  - [[15.64, 22.14], [15.12, 24.19], [11.91, 25.22], [10.26, 24.82]]
  - [[14.78, 11.11], [16.43, 12.87]]
  - [[11.81, 4.74], [9.56, 2.08], [6.71, 1.33], [5.51, 3.98]]
  - [[2.68, 21.06], [5.12, 19.21]]
  - [[3.83, 3.69], [4.16, 1.98]]
  - [[25.79, 18.43], [22.3, 18.22]]
doors: []
rooms:
  - {name: hall_1, type: "Collapsed Hall", polygon: [[22.33, 1.71], [24.94, 8.29], [17.71, 11.16], [15.1, 4.58]]}
  - {name: hall_2, type: "Collapsed Hall", polygon: [[2.5, 7.69], [10.52, 8.05], [10.2, 14.87], [2.19, 14.5]]}
objects:
  - {name: survivor_1, class: person, position: [16.9, 6.12], size: [0.6, 0.6], height: 1, yaw: 3.05}
  - {name: survivor_2, class: person, position: [18.83, 13.22], size: [0.6, 0.6], height: 1, yaw: 0.15}
  - {name: rubble_1, class: rubble, position: [17.27, 14.3], size: [1.2, 0.5], height: 0.65, yaw: 2.83}
  - {name: rubble_2, class: rubble, position: [22.75, 13.46], size: [1.45, 1.05], height: 1, yaw: 0.62}
  - {name: rubble_3, class: rubble, position: [25.64, 20.02], size: [0.65, 0.9], height: 0.7, yaw: 0.79}
  - {name: rubble_4, class: rubble, position: [26.6, 8.45], size: [0.8, 0.95], height: 0.65, yaw: 2.15}
  - {name: rubble_5, class: rubble, position: [7.68, 4.1], size: [1.1, 0.6], height: 0.95, yaw: 0.97}
  - {name: rubble_6, class: rubble, position: [3.57, 12.39], size: [0.65, 0.95], height: 0.85, yaw: 0.29}
  - {name: rubble_7, class: rubble, position: [16.65, 16.59], size: [1.45, 0.85], height: 0.8, yaw: 1.3}
  - {name: rubble_8, class: rubble, position: [15.43, 27.07], size: [1.45, 0.6], height: 0.95, yaw: 1.71}
  - {name: rubble_9, class: rubble, position: [5.61, 16.79], size: [1, 0.5], height: 0.45, yaw: 2.98}
  - {name: rubble_10, class: rubble, position: [1.16, 22.55], size: [0.75, 0.65], height: 1.1, yaw: 1.9}
  - {name: rubble_11, class: rubble, position: [17.83, 21.16], size: [1.5, 1.1], height: 0.95, yaw: 0.9}
  - {name: rubble_12, class: rubble, position: [17.89, 27.38], size: [1.15, 0.6], height: 1.1, yaw: 2.37}
  - {name: rubble_13, class: rubble, position: [9.14, 6.95], size: [1.55, 0.55], height: 1.2, yaw: 0.32}
  - {name: rubble_14, class: rubble, position: [15.91, 10.1], size: [0.9, 1.15], height: 0.3, yaw: 2.82}
  - {name: rubble_15, class: rubble, position: [1.29, 11.39], size: [0.85, 0.75], height: 0.4, yaw: 2.61}
  - {name: barrel, class: barrel, position: [7.12, 24.07], size: [0.6, 0.6], height: 1, yaw: 2.54}
  - {name: crate, class: crate, position: [10.99, 2.3], size: [0.8, 0.8], height: 0.8, yaw: 0.2}
robots:
  - {id: 0, start: [3.24, 25.97, -0.79]}
  - {id: 1, start: [2.53, 25.26, -0.79]}
  - {id: 2, start: [2.25, 26.26, -0.79]}
mission:
  instruction: "Search for all 2 victims."
  success:
    objects: [survivor_1, survivor_2]
    rooms: []
    doors_opened: []
  budget_s: 1250
