#!/usr/bin/env bash
# `dvlc run`'s HTTP client settings reach the client: against a
# `dvlc vlm-serve --fault-delay-ms 2000`, a run with --vlm-total-timeout-ms
# 300 --vlm-max-retries 1 times every call out (the default 120 s would
# wait for each answer): every recorded call is an error after one retry,
# the report counts one retry per call and the built-in reasoner answers.
#   http_client_timeout.sh DVLC_BIN OUT_DIR
set -euo pipefail
dvlc=$1
out=$2
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=vlm_serve_lib.sh
. "$here/vlm_serve_lib.sh"
rm -rf "$out"
mkdir -p "$out"

start_vlm_serve "$dvlc" "$out/serve.log" --fault-delay-ms 2000 --quiet
t0=$(date +%s)
timeout 200 "$dvlc" run --scenario home --reasoner http --vlm-url "$vlm_url" --vlm-total-timeout-ms 300 \
  --vlm-max-retries 1 --vlm-max-concurrency 4 --budget 12 --no-pictures --quiet \
  --record "$out/run/transcript.jsonl" --out "$out/run" >"$out/run.out" 2>&1 ||
  { echo "FAIL: dvlc run failed (rc $?):" >&2; cat "$out/run.out" >&2; exit 1; }
t1=$(date +%s)
stop_vlm_serve
check_nothing_left
echo "timeout: run took $((t1 - t0)) s wall; $(grep "stopped after" "$out/serve.log")"

python3 - "$out/run/report.json" "$out/run/transcript.jsonl" <<'EOF'
import collections, json, sys
r = json.load(open(sys.argv[1]))
entries = [json.loads(l) for l in open(sys.argv[2])]
answered = [e for e in entries if e["status"] in ("ok", "error")]
fail = []
if not answered:
    fail.append("no call was answered")
for e in answered:
    if e["status"] != "error" or "timed out" not in e["error"].lower() and "timeout" not in e["error"].lower():
        fail.append(f"call {e['seq']} was not timed out: status {e['status']}, error {e['error']!r}")
        break
    if e["retries"] != 1:
        fail.append(f"call {e['seq']}: {e['retries']} retries, not the 1 of --vlm-max-retries")
        break
    if not 0.5 <= e["latency_s"] < 1.9:  # two attempts of 0.3 s and a backoff, never the server's 2 s
        fail.append(f"call {e['seq']}: latency {e['latency_s']} s")
        break
per_robot = collections.Counter(str(e["robot"]) for e in answered)
if r["vlm_retries"] != {k: per_robot.get(k, 0) for k in r["steps"]}:
    fail.append(f"report vlm_retries {r['vlm_retries']}, transcript: one per answered call {dict(per_robot)}")
if sum(r["vlm_fallbacks"].values()) != len(answered):
    fail.append(f"report vlm_fallbacks {r['vlm_fallbacks']}, {len(answered)} timed-out calls")
print(f"timeout: {len(answered)} calls timed out after 1 retry each ({len(entries)} recorded); "
      f"vlm_retries {r['vlm_retries']}, vlm_fallbacks {r['vlm_fallbacks']}; first error: "
      f"{answered[0]['error'] if answered else '-'}")
for f in fail:
    print("timeout: FAIL: " + f, file=sys.stderr)
sys.exit(1 if fail else 0)
EOF
