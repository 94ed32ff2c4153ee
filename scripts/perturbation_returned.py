#!/usr/bin/env python3
"""Reads a perturbation run's results.json and prints, per sequence and backend, where the
backend ends when started at the answer (its "home": the GT RMSE of the 0 deg / 0 mm draws)
and the share of perturbed starts that return within MARGIN mm of home, overall, by angle and
by offset. Table 5's success asks for the rigid floor + margin, which a registration that
settles on its own surface optimum (the back bends) cannot reach from anywhere; this asks
whether the start changes where it settles (its basin). Usage:
    scripts/perturbation_returned.py RESULTS.json [MARGIN_MM=2]"""
import collections
import json
import statistics
import sys

runs = json.load(open(sys.argv[1]))["runs"]
margin = float(sys.argv[2]) if len(sys.argv) > 2 else 2.0
cells = collections.defaultdict(list)
for r in runs:
    if r.get("protocol") == "perturbation":
        cells[(r["scenario"], r["variant"])].append(r)
angles = sorted({r["perturbation_deg"] for r in runs if "perturbation_deg" in r})
offsets = sorted({r["perturbation_mm"] for r in runs if "perturbation_mm" in r})


def share(rs, home):
    ok = [r for r in rs if r["rmse_mm"] is not None and r["rmse_mm"] <= home + margin]
    return f"{100 * len(ok) / len(rs):.0f}" if rs else "–"


head = " | ".join([f"{a:.0f}°" for a in angles] + [f"{o:.0f} mm" for o in offsets])
print(f"Returned within {margin:g} mm of the backend's own answer-start result (%)\n")
for seq in sorted({s for s, _ in cells}):
    print(f"\n{seq}\n\n| backend | floor (mm) | home (mm) | all | {head} |")
    print("|---|---:|---:|---:|" + "---:|" * (len(angles) + len(offsets)))
    for (s, v), rs in cells.items():
        if s != seq:
            continue
        start = [r["rmse_mm"] for r in rs
                 if r["perturbation_deg"] == 0 and r["perturbation_mm"] == 0 and r["rmse_mm"] is not None]
        if not start:
            print(f"| {v} | | – | – |" + " – |" * (len(angles) + len(offsets)))
            continue
        home = statistics.median(start)
        row = [share([r for r in rs if r["perturbation_deg"] == a], home) for a in angles]
        row += [share([r for r in rs if r["perturbation_mm"] == o], home) for o in offsets]
        print(f"| {v} | {rs[0]['floor_rmse_mm']:.2f} | {home:.2f} | {share(rs, home)} | " +
              " | ".join(row) + " |")
