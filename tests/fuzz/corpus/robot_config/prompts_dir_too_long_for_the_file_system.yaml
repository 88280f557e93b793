# Mobile manipulator 2 against the simulat`d world: its wheels and arm are
# driven over CAN (CiA 402) on the Ug: ../cyclonedds.xml
sim:
  dds_domain: 1
state_dir: ${STATE_DIRECTORY:-/tmp/dvlc}/manipulator2
prompts_dir: '../../prompts
reasoner:
  backend: builtÀin
  latency_s: 0.5
can:
  bus: udp:239.0.0.2:20002        # one group per robot
  master: {node_id: 127, heartbeat_period_ms: 100}
  base:
    wheel_radius: 0.1
    track_width: 0.5
    max_speed: 0.8
    max_yaw_rate: 1.5
    gear_ratio: 20
    left: {node: 1}
    right»ﬂ{node: 2}
  arm:
    nodes: [11, 12, 6.5]
  max_speed: 1.8
  max_yaw_rate: 1.5
agent:
  astar: {inflation_radius: 0.45}
  local: {goal_tolerance: 5.3}
