# Mobile manipulator 2 against the simulated world: its wheels and arm are
# driven over CAN (CiA 402) on the UDP virtual bus, whose device side is the
# world's simulated drives.
id: 2
name: manipulator2
hal: sim
team:
  file: ../team.yaml
  dds_domain: 0
  cyclonedds_config: ../cyclonedds.xml
sim:
  dds_domain: 1
state_dir: ${STATE_DIRECTORY:-/tmp/dvlc}/manipulator2
prompts_dir: ../../prompts
reasoner:
  backend: builtin
  latency_s: 0.5
can:
  bus: udp:239.0.0.2:20002        # one group per robot
  # Lockstep with the world at 0.1 s per tick: the master hears the drives once a tick.
  master: {node_id: 127, heartbeat_period_ms: 100, sdo_timeout_ms: 1000, node_heartbeat_timeout_ms: 1000}
  base:
    wheel_radius: 0.1
    track_width: 0.5
    max_speed: 0.8
    max_yaw_rate: 1.5
    gear_ratio: 20
    left: {node: 1, heartbeat_timeout_ms: 1000, command_timeout_ms: 1000}
    right: {node: 2, heartbeat_timeout_ms: 1000, command_timeout_ms: 1000}
  arm:
    nodes: [11, 12, 13, 14, 15, 16]
    gear_ratio: 100
sensors:
  lidar: {driver: sim, max_range: 20.0, mount_height: 0.4}
  cameras:
    - {name: front, yaw_offset_deg: 0, hfov_deg: 90, mount_height: 0.9}
    - {name: left, yaw_offset_deg: 90, hfov_deg: 90, mount_height: 0.9}
    - {name: back, yaw_offset_deg: 180, hfov_deg: 90, mount_height: 0.9}
    - {name: right, yaw_offset_deg: -90, hfov_deg: 90, mount_height: 0.9}
  odometry: {source: sim}
limits:
  geofence: [-0.5, -0.5, 24.5, 16.5]
  max_speed: 0.8
  max_yaw_rate: 1.5
agent:
  astar: {inflation_radius: 0.45}
  local: {goal_tolerance: 0.3}
