#!/usr/bin/env python3
"""Compares two report.json files of `dvlc run`, ignoring the wall-clock fields.

Usage: tools/compare_reports.py A/report.json B/report.json
Exit 0 when equal, 1 (with the differing paths printed) otherwise.

Wall-clock fields: wall_time_s, speedup, decision_cycle_ms.p50/p99 (measured
compute time) and anything named *wall*. Everything else, simulated times and
counters included, must be identical.
"""
import json
import sys

WALL_KEYS = {"wall_time_s", "speedup", "p50", "p99", "mean", "max"}
WALL_PARENTS = {"decision_cycle_ms"}


def is_wall(path):
    last = path[-1] if path else ""
    if "wall" in str(last):
        return True
    if any(p in WALL_PARENTS for p in path) and last in WALL_KEYS:
        return True
    return last in ("wall_time_s", "speedup")


def diff(a, b, path, out):
    if path and is_wall(path):
        return
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a or k not in b:
                if not is_wall(path + [k]):
                    out.append(("/".join(map(str, path + [k])), a.get(k, "<missing>"), b.get(k, "<missing>")))
                continue
            diff(a[k], b[k], path + [k], out)
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            out.append(("/".join(map(str, path)) + "[len]", len(a), len(b)))
        for i, (x, y) in enumerate(zip(a, b)):
            diff(x, y, path + [i], out)
    elif a != b or type(a) is not type(b):
        out.append(("/".join(map(str, path)), a, b))


def main():
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    with open(sys.argv[1]) as f:
        a = json.load(f)
    with open(sys.argv[2]) as f:
        b = json.load(f)
    out = []
    diff(a, b, [], out)
    for p, x, y in out[:40]:
        print(f"{p}: {str(x)[:120]} != {str(y)[:120]}")
    if len(out) > 40:
        print(f"... {len(out) - 40} more")
    return 1 if out else 0


if __name__ == "__main__":
    sys.exit(main())
