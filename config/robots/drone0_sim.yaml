# Drone 0 against the simulated world (dvlc-world on this host).
# Check it with: dvlcd --check-config config/robots/drone0_sim.yaml
# Relative paths are relative to this file; ${NAME:-default} reads the environment.
id: 0                       # the robot's id in the team file
name: drone0
hal: sim                    # sim | hardware
team:
  file: ../team.yaml
  dds_domain: 0             # the team link
  cyclonedds_config: ../cyclonedds.xml
sim:
  dds_domain: 1             # the world's sensor data and clock
  world_timeout_s: 30
state_dir: ${STATE_DIRECTORY:-/tmp/dvlc}/drone0
prompts_dir: ../../prompts
reasoner:
  backend: builtin          # builtin | http | replay
  latency_s: 0.5
sensors:
  lidar:
    driver: sim             # hal: sim: sweeps come from dvlc-world over the simulator link
    max_range: 20.0
  cameras:                  # rendered by the world; names and geometry as on the real drone
    - {name: front, yaw_offset_deg: 0, hfov_deg: 90, width: 320, height: 240}
    - {name: left, yaw_offset_deg: 90, hfov_deg: 90, width: 320, height: 240}
    - {name: back, yaw_offset_deg: 180, hfov_deg: 90, width: 320, height: 240}
    - {name: right, yaw_offset_deg: -90, hfov_deg: 90, width: 320, height: 240}
  odometry:
    source: sim
limits:
  geofence: [-0.5, -0.5, 24.5, 16.5]   # min_x, min_y, max_x, max_y (m): the home scenario's site
  max_speed: 2.0
  max_yaw_rate: 1.5
agent:
  policy: dvlc
  perception_period_s: 1.0
  candidates:
    g_min: 0.7
    g_max: 2.5
