#!/bin/sh
# `dvlc run --scenario gen:KIND:N`: the generated building is written next to
# the report and run; the same building and seed twice give the same report;
# a bad kind or number is an error naming it. Usage: run_generated.sh DVLC OUTDIR
set -eu
dvlc=$1; out=$2
rm -rf "$out"; mkdir -p "$out"
"$dvlc" run --scenario gen:hospital:3 --seed 2 --no-pictures --out "$out/a" > "$out/a.log" 2>&1
"$dvlc" run --scenario gen:hospital:3 --seed 2 --no-pictures --out "$out/b" > "$out/b.log" 2>&1
test -s "$out/a/scenario.yaml" || { echo "no scenario.yaml written"; exit 1; }
grep -q '^name: hospital_3' "$out/a/scenario.yaml" || { echo "scenario.yaml is not hospital_3"; exit 1; }
python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
a, b = (json.load(open(f"{out}/{d}/report.json")) for d in "ab")
assert a["scenario"] == "hospital_3", a["scenario"]
assert a["scenario_file"].endswith("a/scenario.yaml"), a["scenario_file"]
for k in ("success", "completion_time_s", "steps", "total_steps", "found", "failure_stage"):
    assert a[k] == b[k], (k, a[k], b[k])
PY
if "$dvlc" run --scenario gen:castle:1 --out "$out/c" > "$out/c.log" 2>&1; then echo "gen:castle accepted"; exit 1; fi
grep -q "unknown building kind 'castle'" "$out/c.log" || { cat "$out/c.log"; exit 1; }
if "$dvlc" run --scenario gen:home:x --out "$out/d" > "$out/d.log" 2>&1; then echo "gen:home:x accepted"; exit 1; fi
grep -q "one building number expected" "$out/d.log" || { cat "$out/d.log"; exit 1; }
echo "run_generated: ok"
