#!/usr/bin/python3
"""Converts Google Benchmark JSON output (--benchmark_out=FILE --benchmark_out_format=json) to the
CSV kept in bench/results-*.csv: one row per aggregate (or per run when there are no aggregates).

usage: scripts/bench_csv.py RESULTS.json "MACHINE LABEL" > bench/results-MACHINE.csv
(Google Benchmark's own CSV reporter aborts when benchmarks report different counters.)
"""
import csv
import json
import sys


def main() -> int:
    if len(sys.argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    path, machine = sys.argv[1], sys.argv[2]
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        print(f"error: {path}: {e}", file=sys.stderr)
        return 2
    rows = data.get("benchmarks", [])
    aggregates = [r for r in rows if r.get("run_type") == "aggregate"]
    if aggregates:
        rows = [r for r in aggregates if r.get("aggregate_name") == "median"]
    out = csv.writer(sys.stdout, lineterminator="\n")
    out.writerow(["machine", "benchmark", "real_time", "cpu_time", "time_unit", "robot_steps_per_s",
                  "items_per_s", "messages_per_s"])
    for r in rows:
        out.writerow([machine, r["name"], r["real_time"], r["cpu_time"], r["time_unit"],
                      r.get("robot_steps_per_s", ""), r.get("items_per_second", ""), r.get("messages_per_s", "")])
    return 0


if __name__ == "__main__":
    sys.exit(main())
