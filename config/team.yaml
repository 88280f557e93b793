# The team: one entry per robot. This is the swarm_situations of the prompts:
# robot_type, description and function are shown to the reasoner as written.
leader: 0
robots:
  - id: 0
    robot_type: drone
    description: "Quadcopter drone with four cameras and a 16-ring LiDAR. Flies fast and over low furniture; has no arm, so it cannot open doors or pick anything up."
    function: [search, fly]
    max_speed: 2.0
    max_accel: 2.0
    radius: 0.3
    altitude: 1.5
  - id: 1
    robot_type: drone
    description: "Quadcopter drone with four cameras and a 16-ring LiDAR. Flies fast and over low furniture; has no arm, so it cannot open doors or pick anything up."
    function: [search, fly]
    max_speed: 2.0
    max_accel: 2.0
    radius: 0.3
    altitude: 1.5
  - id: 2
    robot_type: mobile_manipulator
    description: "Wheeled mobile manipulator with four cameras, a 16-ring LiDAR and a six-joint arm with a gripper. Slower than the drones; can open doors and pick up, carry and place objects."
    function: [search, navigate, open_door, pick_up, place]
    max_speed: 0.8
    max_accel: 1.0
    radius: 0.35
    altitude: 0.0
