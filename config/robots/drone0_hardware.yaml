# Drone 0 on its own computer. Install as /etc/dvlc/drone0.yaml (fix the
# relative paths, or use absolute ones) and run `dvlcd@drone0` or dvlcd.service.
id: 0
name: drone0
hal: hardware
team:
  file: ../team.yaml                    # /etc/dvlc/team.yaml once installed
  dds_domain: 0
  cyclonedds_config: ../cyclonedds-hosts.xml
state_dir: ${STATE_DIRECTORY:-/var/lib/dvlc}/drone0   # systemd: StateDirectory=dvlc
prompts_dir: ../../prompts              # /usr/local/share/dvlc/prompts once installed
reasoner:
  backend: http                         # an OpenAI-compatible VLM server
  base_url: http://192.168.10.2:8000/v1
  model: Qwen/Qwen2.5-VL-7B-Instruct   # what `vllm serve Qwen/Qwen2.5-VL-7B-Instruct` answers to
  api_key_file: ${CREDENTIALS_DIRECTORY}/vlm-key   # LoadCredential=vlm-key:/etc/dvlc/vlm.key
  connect_timeout_ms: 3000
  total_timeout_ms: 60000
  max_retries: 3
  max_concurrency: 2                    # requests in flight for this robot
  image_format: png                     # or jpeg: smaller requests over the radio link
  bbox_format: pixels_resized
flight:                                 # the autopilot (PX4 or ArduPilot) over MAVLink 2 on UDP
  driver: mavlink
  bind: 0.0.0.0
  port: 14540                           # where the autopilot's MAVLink reaches this computer
  autopilot: 127.0.0.1:14580            # where setpoints go; leave out to answer its heartbeat's sender
  # PX4 SITL (make px4_sitl gz_x500): its onboard link sends to 14540 and listens on 14580, as above.
  # A real autopilot on a serial port (TELEM2): run mavlink-router (or MAVProxy) on this computer, e.g.
  #   mavlink-routerd -e 127.0.0.1:14540 /dev/ttyAMA0:921600
  #   mavproxy.py --master=/dev/ttyAMA0,921600 --out=udp:127.0.0.1:14540
  # and leave `autopilot:` out: dvlcd answers the port the router sends from. PX4 over Ethernet:
  # the vehicle's address and its MAVLink port (mavlink start -u ... -o 14540 -t <this host>).
  system_id: 1                          # the vehicle's system id (MAV_SYS_ID / SYSID_THISMAV)
  component_id: 191                     # ours: MAV_COMP_ID_ONBOARD_COMPUTER
  target_system: 1
  target_component: 1                   # the autopilot
  frame: local_ned                      # our world x/y must be the autopilot's east/north; otherwise body_ned
  setpoint_rate_hz: 20
  heartbeat_timeout_ms: 1500
  command_timeout_ms: 500               # no command from the agent for this long: zero velocity
  # dvlcd neither arms nor takes off: the pilot does, then switches to OFFBOARD (PX4) or GUIDED
  # (ArduPilot) to hand over; dvlcd streams setpoints from start-up so the switch is accepted.
sensors:
  lidar:
    driver: vlp16
    bind: 0.0.0.0                       # the VLP-16 sends to this host, port 2368
    port: 2368
    min_range: 0.4
    max_range: 100.0
    mount_height: 0.05
  cameras:                              # V4L2 devices; frames resized to width x height
    - {name: front, device: /dev/video0, yaw_offset_deg: 0, hfov_deg: 90, width: 640, height: 480}
    - {name: left, device: /dev/video1, yaw_offset_deg: 90, hfov_deg: 90, width: 640, height: 480}
    - {name: back, device: /dev/video2, yaw_offset_deg: 180, hfov_deg: 90, width: 640, height: 480}
    - {name: right, device: /dev/video3, yaw_offset_deg: -90, hfov_deg: 90, width: 640, height: 480}
  odometry:
    source: udp                         # the LiDAR-inertial odometry process, DVOD datagrams
    bind: 127.0.0.1
    port: 9870
    staleness_ms: 200
limits:
  geofence: [0.0, 0.0, 30.0, 20.0]      # the site, surveyed
  max_speed: 1.5
  max_yaw_rate: 1.0
agent:
  teammate_silence_s: 2.7
  grid: {resolution: 0.1}
