#!/usr/bin/env bash
# The "Checked by" of the issue "Reasoning backends", exactly: the default
# commands, no --http-latency, --budget, --no-pictures or --quiet.
#   dvlc vlm-serve --port P &
#   dvlc run --scenario home --reasoner http --vlm-url http://127.0.0.1:P/v1 \
#       --record DIR/transcript.jsonl --out DIR                 -> success
#   dvlc run --scenario home --reasoner replay --replay DIR/transcript.jsonl \
#       --out DIR2                                              -> the same
#       success, completion_time_s and steps
# Also: the per-robot vlm_prompt_tokens, vlm_completion_tokens and
# vlm_retries of both reports are the transcript's sums for that robot, and
# no process is left behind.
#   checked_by_home_http.sh DVLC_BIN OUT_DIR
# The live run's timing follows the measured HTTP latency, so its sim times
# vary a little with the machine's load; the replay reproduces it exactly.
# Run from the source tree (prompts/ and config/ are found from there).
set -euo pipefail
dvlc=$1
out=$2
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source=vlm_serve_lib.sh
. "$here/vlm_serve_lib.sh"
rm -rf "$out"
mkdir -p "$out"
dir=$out/live
dir2=$out/replay

start_vlm_serve "$dvlc" "$out/serve.log"
echo "checked-by: dvlc vlm-serve --port $vlm_port (pid $vlm_pid)"

t0=$(date +%s.%N)
timeout 280 "$dvlc" run --scenario home --reasoner http --vlm-url "$vlm_url" --record "$dir/transcript.jsonl" \
  --out "$dir" >"$out/live.out" 2>"$out/live.err" || { echo "FAIL: the HTTP run failed (rc $?):" >&2; cat "$out/live.out" "$out/live.err" >&2; exit 1; }
t1=$(date +%s.%N)
timeout 200 "$dvlc" run --scenario home --reasoner replay --replay "$dir/transcript.jsonl" \
  --out "$dir2" >"$out/replay.out" 2>"$out/replay.err" || { echo "FAIL: the replay failed (rc $?):" >&2; cat "$out/replay.out" "$out/replay.err" >&2; exit 1; }
t2=$(date +%s.%N)
stop_vlm_serve
check_nothing_left
grep "stopped after" "$out/serve.log"
cat "$out/live.out" | head -1
echo "checked-by: wall time live $(python3 -c "print(round($t1 - $t0, 1))") s, replay $(python3 -c "print(round($t2 - $t1, 1))") s"

python3 - "$dir/report.json" "$dir2/report.json" "$dir/transcript.jsonl" <<'EOF'
import collections, json, sys
live, replay = (json.load(open(p)) for p in sys.argv[1:3])
fail = []
if live["success"] is not True:
    fail.append(f"the HTTP run did not succeed (failure_stage {live['failure_stage']}, missing {live.get('missing')})")
for f in ("success", "completion_time_s", "steps", "total_steps", "vlm_calls", "vlm_fallbacks"):
    if live.get(f) != replay.get(f):
        fail.append(f"replay differs in {f}: live {live.get(f)}, replay {replay.get(f)}")
    else:
        print(f"checked-by: {f} equal in live and replay: {json.dumps(live.get(f))}")
sums = collections.defaultdict(lambda: collections.Counter())
lines = 0
for line in open(sys.argv[3]):
    e = json.loads(line)
    lines += 1
    for k in ("prompt_tokens", "completion_tokens", "retries"):
        sums[str(e["robot"])][k] += e[k]
for name, r in (("live", live), ("replay", replay)):
    for k in ("prompt_tokens", "completion_tokens", "retries"):
        got = r.get("vlm_" + k)
        want = {rid: sums[rid][k] for rid in r["steps"]}
        if got != want:
            fail.append(f"{name} report vlm_{k} {got} is not the transcript's per-robot sum {want}")
if not any(sums[r]["prompt_tokens"] for r in sums):
    fail.append("the transcript holds no tokens")
print(f"checked-by: {lines} transcript lines; tokens per robot (prompt, completion): "
      + ", ".join(f"{r}: {sums[r]['prompt_tokens']}, {sums[r]['completion_tokens']}" for r in sorted(sums)))
for f in fail:
    print("checked-by: FAIL: " + f, file=sys.stderr)
sys.exit(1 if fail else 0)
EOF
