# Sourced by the backend scripts: `dvlc vlm-serve` on a free loopback port,
# started and stopped by the test, never left behind.
#   start_vlm_serve DVLC_BIN LOG [vlm-serve flags...]   sets vlm_pid, vlm_port, vlm_url
#   stop_vlm_serve                                       SIGTERM, then SIGKILL after 5 s
# The trap stops the server however the script ends (error, SIGTERM from
# ctest's timeout, Ctrl-C); run the missions under `timeout` so that the
# script itself ends before ctest's TIMEOUT would SIGKILL it.

vlm_pid=""
vlm_port=""
vlm_url=""

free_port() {
  python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()'
}

stop_vlm_serve() {
  [ -n "$vlm_pid" ] || return 0
  kill -TERM "$vlm_pid" 2>/dev/null || true
  for _ in $(seq 1 50); do
    kill -0 "$vlm_pid" 2>/dev/null || break
    sleep 0.1
  done
  kill -KILL "$vlm_pid" 2>/dev/null || true
  wait "$vlm_pid" 2>/dev/null || true
  vlm_pid=""
}

start_vlm_serve() {
  local dvlc=$1 log=$2
  shift 2
  trap stop_vlm_serve EXIT
  trap 'exit 143' TERM
  trap 'exit 130' INT
  # A port taken between free_port and the bind: try another.
  for _ in 1 2 3; do
    vlm_port=$(free_port)
    "$dvlc" vlm-serve --port "$vlm_port" "$@" >"$log" 2>&1 &
    vlm_pid=$!
    vlm_url="http://127.0.0.1:$vlm_port/v1"
    for _ in $(seq 1 100); do
      if grep -q "listening on $vlm_url" "$log"; then return 0; fi
      kill -0 "$vlm_pid" 2>/dev/null || break
      sleep 0.1
    done
    stop_vlm_serve
  done
  echo "dvlc vlm-serve did not start:" >&2
  cat "$log" >&2
  return 1
}

# After stop_vlm_serve: fails when a process of this test is still running.
check_nothing_left() {
  local left
  left=$(pgrep -f -- "vlm-serve --port $vlm_port" || true)
  if [ -n "$left" ]; then
    echo "FAIL: processes left behind: $left" >&2
    return 1
  fi
}
