# Mobile manipulator 2 on its own computer: SocketCAN can0 for the wheel and
# arm drives (bring it up first: ip link set can0 up type can bitrate 1000000).
id: 2
name: manipulator2
hal: hardware
team:
  file: ../team.yaml
  dds_domain: 0
  cyclonedds_config: ../cyclonedds-hosts.xml
state_dir: ${STATE_DIRECTORY:-/var/lib/dvlc}/manipulator2
prompts_dir: ../../prompts
reasoner:
  backend: http
  base_url: http://192.168.10.2:8000/v1
  model: Qwen/Qwen2.5-VL-7B-Instruct
  api_key_file: ${CREDENTIALS_DIRECTORY}/vlm-key
  bbox_format: pixels_resized
can:
  bus: socketcan:can0
  master: {node_id: 127, heartbeat_period_ms: 100, sdo_timeout_ms: 100}
  base:
    wheel_radius: 0.1
    track_width: 0.5
    max_speed: 0.8
    max_yaw_rate: 1.5
    gear_ratio: 20
    counts_per_rev: 4096
    command_timeout_ms: 250
    heartbeat_timeout_ms: 300
    left: {node: 1}
    right: {node: 2, inverted: true}
  arm:
    nodes: [11, 12, 13, 14, 15, 16]
    gear_ratio: 100
    position_tolerance: 0.01
sensors:
  lidar: {driver: vlp16, bind: 0.0.0.0, port: 2368, min_range: 0.4, mount_height: 0.4}
  cameras:
    - {name: front, device: /dev/video0, yaw_offset_deg: 0, hfov_deg: 90, width: 640, height: 480, mount_height: 0.9}
    - {name: left, device: /dev/video1, yaw_offset_deg: 90, hfov_deg: 90, width: 640, height: 480, mount_height: 0.9}
    - {name: back, device: /dev/video2, yaw_offset_deg: 180, hfov_deg: 90, width: 640, height: 480, mount_height: 0.9}
    - {name: right, device: /dev/video3, yaw_offset_deg: -90, hfov_deg: 90, width: 640, height: 480, mount_height: 0.9}
  odometry: {source: udp, bind: 127.0.0.1, port: 9870, staleness_ms: 200}
limits:
  geofence: [0.0, 0.0, 30.0, 20.0]
  max_speed: 0.6
  max_yaw_rate: 1.0
