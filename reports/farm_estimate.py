#!/usr/bin/env python3
"""Wall time of a sweep on a cluster, on paper, from the measured cost of a small one.

From RESULTS (a results.json of a small sweep of the same scene) it takes, per method, the
CPU seconds per element-step and the steps per unit of resolution (steps grow like the
resolution at a fixed CFL number), extrapolates every run of the study (methods x
`--copies` (e.g. kernels) x `--resolutions`), and schedules them as `mpirun verify` does:
largest first, each on the first free run slot (`--nodes` x `--slots`). It prints the total
CPU time, the largest run and the wall time per node count.

  farm_estimate.py RESULTS --resolutions 32,64,128,256 --copies 6 --nodes 1,8,64 --slots 2
"""
import argparse
import heapq
import json
import statistics


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results")
    ap.add_argument("--resolutions", required=True, help="n1,n2,...: the study's resolutions")
    ap.add_argument("--copies", type=int, default=1, help="runs per method and resolution")
    ap.add_argument("--nodes", default="1,8,64")
    ap.add_argument("--slots", type=int, default=1, help="runs at once per node")
    args = ap.parse_args()
    with open(args.results) as f:
        doc = json.load(f)
    dim = doc["dimension"]
    per_method = {}
    for r in doc["runs"]:
        if r["status"] == "ok" and r["element_steps"] > 0:
            per_method.setdefault(r["method"], []).append(r)
    runs = []
    for method, rs in sorted(per_method.items()):
        cost = statistics.median(r["cost_per_element_step_s"] for r in rs)
        steps_per_n = statistics.median(r["steps"] / r["resolution"] for r in rs)
        print(f"{method}: {cost * 1e6:.2f} us per element-step, {steps_per_n:.2f} steps per "
              f"unit of resolution (from {len(rs)} runs)")
        for n in map(int, args.resolutions.split(",")):
            runs += [(cost * n**dim * steps_per_n * n, f"{method} n={n}")] * args.copies
    runs.sort(reverse=True)
    total = sum(c for c, _ in runs)
    print(f"{len(runs)} runs, {total / 3600:.1f} CPU hours; largest {runs[0][1]}: "
          f"{runs[0][0] / 3600:.1f} h")
    for nodes in map(int, args.nodes.split(",")):
        slots = [0.0] * (nodes * args.slots)
        for c, _ in runs:
            heapq.heapreplace(slots, slots[0] + c)
        print(f"{nodes} nodes x {args.slots} slots: wall {max(slots) / 3600:.1f} h "
              f"(busy {total / (len(slots) * max(slots)):.0%})")


if __name__ == "__main__":
    main()
