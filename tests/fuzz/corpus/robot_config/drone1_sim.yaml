# Drone 1 against the simulated world; its LiDAR comes straight from the
# world (driver: sim) instead of the VLP-16 packet path.
id: 1
name: drone1
hal: sim
team:
  file: ../team.yaml
  dds_domain: 0
  cyclonedds_config: ../cyclonedds.xml
sim:
  dds_domain: 1
state_dir: ${STATE_DIRECTORY:-/tmp/dvlc}/drone1
prompts_dir: ../../prompts
reasoner:
  backend: builtin
  latency_s: 0.5
sensors:
  lidar: {driver: sim, max_range: 20.0}
  cameras:
    - {name: front, yaw_offset_deg: 0, hfov_deg: 90}
    - {name: left, yaw_offset_deg: 90, hfov_deg: 90}
    - {name: back, yaw_offset_deg: 180, hfov_deg: 90}
    - {name: right, yaw_offset_deg: -90, hfov_deg: 90}
  odometry: {source: sim}
limits:
  geofence: [-0.5, -0.5, 24.5, 16.5]
  max_speed: 2.0
