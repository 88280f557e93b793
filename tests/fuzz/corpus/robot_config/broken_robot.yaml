# A broken robot YAML for `dvlcd --check-config`: every line below is wrong.
id: 2
hal: hardware
team: {file: ../../../../config/team.yaml}
prompts_dir: ../../../../prompts
reasoner: {backend: http, base_url: 'http://127.0.0.1:8000/v1', model: m, timeout: 5}
can:
  bus: socketcan:can0
  base: {left: {node: 1}, right: {node: 2}}
  arm: {nodes: [11, 12, 12, 14, 15, 16]}
sensors:
  lidar: {driver: vlp16, port: 70000}
  cameras: [{name: front, device: /dev/video0, hfov_deg: 0}]
  odometry: {source: udp, staleness_ms: 0}
limits: {max_speed: 5}
