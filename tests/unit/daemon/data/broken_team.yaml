# A team file with two mistakes: a robot id used twice, and a speed below zero.
leader: 0
robots:
  - id: 0
    robot_type: drone
    description: "Quadcopter"
    function: [search, fly]
    max_speed: 2.0
  - id: 0
    robot_type: mobile_manipulator
    description: "Wheeled base with an arm"
    function: [search, open_door]
    max_speed: -0.8
