#!/bin/sh
# Runs the exactness set (home|hospital|ruins seeds 1-3, gen:home:1-5 seed 1)
# with binary $1 into $2/<case>/, then compares each report.json with the
# same case under $3 (when given) with tools/compare_reports.py.
# Usage: tools/check_exact.sh BIN OUTDIR [BASEDIR]
set -u
bin=$1; out=$2; base=${3:-}
here=$(dirname "$0")
mkdir -p "$out"
fail=0
cases=""
for s in home hospital ruins; do for seed in 1 2 3; do cases="$cases $s@$seed"; done; done
# gen:home:N as files written once by `dvlc-world generate --kind home --seed N`
# into $GEN_DIR (dvlc run takes files and names only).
gen=${GEN_DIR:-/tmp/speed_ref/scen}
for n in 1 2 3 4 5; do cases="$cases $gen/home_$n.yaml@1"; done
for c in $cases; do
  sc=${c%@*}; seed=${c#*@}
  d="$out/$(basename "$sc" .yaml | tr ':' '_')_s$seed"
  "$bin" run --scenario "$sc" --seed "$seed" --policy dvlc --no-pictures --out "$d" > "$d.log" 2>&1 || echo "run failed: $c"
  line=$(grep 'real time' "$d.log" | tail -1)
  if [ -n "$base" ]; then
    b="$base/$(basename "$d")/report.json"
    if python3 "$here/compare_reports.py" "$b" "$d/report.json" > "$d.diff"; then
      echo "IDENTICAL $c  $line"
    else
      echo "DIFFERENT $c  $line"; head -5 "$d.diff"; fail=1
    fi
  else
    echo "$c  $line"
  fi
done
exit $fail
