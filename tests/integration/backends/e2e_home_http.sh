#!/usr/bin/env bash
# End to end (issue 4): the home mission with the HTTP backend against
# `dvlc vlm-serve` on loopback, recorded, then replayed from the transcript;
# the replay must give the same success, completion time and step counts
# (and VLM figures), and the report's per-robot tokens and retries must be
# the transcript's sums.
#   e2e_home_http.sh DVLC_BIN OUT_DIR [--budget S] [--http-latency S] [vlm-serve fault flags...]
# The live run uses the modelled HTTP latency (--http-latency, default 2 s of
# sim time per reply), so its outcome does not depend on the machine's load.
# With fault flags the report must also count invalid replies and fallbacks.
# Run from the source tree (prompts/ and config/ are found from the working
# directory).
set -euo pipefail
dvlc=$1
out=$2
shift 2
budget=()
latency=2
while [ $# -gt 0 ]; do
  case $1 in
    --budget) budget=(--budget "$2"); shift 2 ;;
    --http-latency) latency=$2; shift 2 ;;
    *) break ;;
  esac
done
faults=("$@")
rm -rf "$out"
mkdir -p "$out"

field() {  # field FILE EXPR  -> compact JSON of a report field
  python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); print(json.dumps(eval(sys.argv[2], {}, {"r": r}), sort_keys=True))' "$1" "$2"
}

"$dvlc" vlm-serve --port 0 --quiet "${faults[@]}" >"$out/serve.log" 2>&1 &
server=$!
trap 'kill $server 2>/dev/null || true; wait $server 2>/dev/null || true' EXIT
url=""
for _ in $(seq 1 300); do
  url=$(grep -o 'http://[0-9.]*:[0-9]*/v1' "$out/serve.log" || true)
  [ -n "$url" ] && break
  sleep 0.1
done
if [ -z "$url" ]; then
  echo "e2e: dvlc vlm-serve did not start:" >&2
  cat "$out/serve.log" >&2
  exit 1
fi
echo "e2e: vlm-serve at $url ${faults[*]:-}; modelled HTTP latency $latency s ${budget[*]:-}"

t0=$(date +%s)
"$dvlc" run --scenario home --reasoner http --vlm-url "$url" --http-latency "$latency" "${budget[@]}" \
  --record "$out/live/transcript.jsonl" --out "$out/live" --no-pictures --quiet
t1=$(date +%s)
"$dvlc" run --scenario home --reasoner replay --replay "$out/live/transcript.jsonl" "${budget[@]}" \
  --out "$out/replay" --no-pictures --quiet
t2=$(date +%s)

live=$out/live/report.json
replay=$out/replay/report.json
status=0
echo "e2e: wall time live $((t1 - t0)) s, replay $((t2 - t1)) s; transcript $(wc -l <"$out/live/transcript.jsonl") lines;" \
  "vlm_calls $(field "$live" 'r["vlm_calls"]'); fallbacks $(field "$live" 'r.get("vlm_fallbacks")');" \
  "invalid $(field "$live" 'r.get("vlm_invalid_replies")')"
if [ "$(field "$live" 'r["success"]')" != "true" ]; then
  echo "e2e: FAIL: the HTTP run did not succeed (failure_stage $(field "$live" 'r["failure_stage"]'), missing $(field "$live" 'r.get("missing")'))" >&2
  status=1
fi
for f in success completion_time_s steps total_steps vlm_calls vlm_fallbacks vlm_invalid_replies \
         vlm_prompt_tokens vlm_completion_tokens vlm_retries; do
  a=$(field "$live" "r.get('$f')")
  b=$(field "$replay" "r.get('$f')")
  if [ "$a" != "$b" ]; then
    echo "e2e: FAIL: replay differs in $f: live $a, replay $b" >&2
    status=1
  else
    echo "e2e: $f equal in live and replay: $a"
  fi
done
# The report's per-robot tokens and retries are the transcript's sums.
python3 - "$live" "$out/live/transcript.jsonl" <<'EOF' || status=1
import collections, json, sys
r = json.load(open(sys.argv[1]))
s = collections.defaultdict(collections.Counter)
for line in open(sys.argv[2]):
    e = json.loads(line)
    for k in ("prompt_tokens", "completion_tokens", "retries"):
        s[k][str(e["robot"])] += e[k]
bad = 0
for k in ("prompt_tokens", "completion_tokens", "retries"):
    want = {rid: s[k][rid] for rid in r["steps"]}
    if r["vlm_" + k] != want:
        print(f"e2e: FAIL: report vlm_{k} {r['vlm_' + k]} is not the transcript's per-robot sum {want}", file=sys.stderr)
        bad = 1
    else:
        print(f"e2e: vlm_{k} per robot equal to the transcript's: {json.dumps(want)}")
sys.exit(bad)
EOF
if [[ " ${faults[*]:-} " == *" --fault-http500 "* ]] && [ "$(field "$live" 'sum(r["vlm_retries"].values())')" = "0" ]; then
  echo "e2e: FAIL: HTTP 500s were injected but the report counts no retries" >&2
  status=1
fi
if [ ${#faults[@]} -gt 0 ]; then
  n=$(field "$live" 'sum(r.get("vlm_fallbacks", {}).values())')
  inv=$(field "$live" 'sum(r.get("vlm_invalid_replies", {}).values())')
  served=$(grep -c . "$out/live/transcript.jsonl")
  echo "e2e: with faults: $inv invalid replies, $n fallbacks to the built-in reasoner, $served recorded calls"
  if [ "$inv" = "0" ]; then
    echo "e2e: FAIL: faults were injected but the report counts no invalid replies" >&2
    status=1
  fi
  if [ "$n" = "0" ]; then
    echo "e2e: FAIL: faults were injected but the report counts no fallbacks" >&2
    status=1
  fi
  if [ "$n" -gt "$inv" ]; then
    echo "e2e: FAIL: more fallbacks ($n) than invalid replies ($inv)" >&2
    status=1
  fi
fi
exit $status
