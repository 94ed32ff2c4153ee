#!/usr/bin/env python3
"""The summary table of a variants run (reports/variants/README.md), from its results.json:
per variant over all its sequences, medians over the runs. pair: CPU time of the registration
(one thread: what a dedicated core takes; wall time moves with the machine's load), GT RMSE
minus the rigid floor (median / max), ok runs; track: CPU time per registered frame (median /
p95), GT RMSE minus the floor at the last tracked frame (median / max); scene: the frames after
the reference only, share of path points within the brush tolerance (pooled mean over the
sequences) and path RMSE (mean). Baselines (identity, rigid_oracle) are marked. Usage:
    scripts/variants_summary.py RESULTS.json"""
import collections
import json
import statistics
import sys


def median(xs):
    return statistics.median(xs) if xs else None


def pct(xs, q):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(q * (len(xs) - 1) + 0.5))] if xs else None


def fmt(x, digits):
    return "–" if x is None else f"{x:.{digits}f}"


runs = json.load(open(sys.argv[1]))["runs"]
order, by = [], collections.defaultdict(lambda: collections.defaultdict(list))
for r in runs:
    v = r["variant"]
    if v not in order:
        order.append(v)
    by[v][r["protocol"]].append(r)

print("| variant | pair: CPU time, median (s) | pair: GT RMSE − floor, median / max (mm) | pair ok |"
      " track: CPU per frame, median / p95 (ms) | track: last frame GT RMSE − floor, median / max (mm) |"
      " scene: within tolerance after the reference (%) | scene: path RMSE after the reference (mm) |")
print("|---|---:|---:|---:|---:|---:|---:|---:|")
for v in order:
    p, t, s = by[v]["pair"], by[v]["track"], by[v]["scene"]
    baseline = any(r.get("baseline") for rs in by[v].values() for r in rs)
    cpu = [r["cpu_s"] for r in p if r.get("cpu_s") is not None]
    gap = [r["rmse_mm"] - r["floor_rmse_mm"] for r in p
           if r.get("rmse_mm") is not None and r.get("floor_rmse_mm") is not None]
    ok = sum(r.get("status") == "ok" for r in p)
    frame_cpu = [1e3 * x for r in t for x in (r.get("frame_cpu_s") or []) if x is not None]
    last = []
    for r in t:
        rm, fl = r.get("frame_rmse_mm") or [], r.get("frame_floor_rmse_mm") or []
        if rm and fl and rm[-1] is not None and fl[-1] is not None:
            last.append(rm[-1] - fl[-1])
    within = [r["scored_path_within_tolerance"] for r in s
              if r.get("scored_path_within_tolerance") is not None]
    path = [r["scored_path_rmse_mm"] for r in s if r.get("scored_path_rmse_mm") is not None]
    name = f"`{v}`" + (" *(baseline)*" if baseline else "")
    print(f"| {name} | {fmt(median(cpu), 3)} | {fmt(median(gap), 2)} / {fmt(max(gap) if gap else None, 2)} |"
          f" {ok}/{len(p)} | {fmt(median(frame_cpu), 1)} / {fmt(pct(frame_cpu, 0.95), 1)} |"
          f" {fmt(median(last), 2)} / {fmt(max(last) if last else None, 2)} |"
          f" {fmt(100 * statistics.mean(within) if within else None, 1)} |"
          f" {fmt(statistics.mean(path) if path else None, 2)} |")
