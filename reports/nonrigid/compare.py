#!/usr/bin/env python3
"""The reading of reports/nonrigid (issue 19): per posture and subject, the tracked back's
ground-truth RMSE (track protocol) against the rigid floor, and the path figures (scene and
session protocols), each variant beside rigid_oracle. Usage: compare.py results.json..."""
import json
import sys

rows = {}
for path in sys.argv[1:]:
    data = json.load(open(path))
    for r in data.get("records", data.get("runs", [])):
        rows.setdefault((r["protocol"], r.get("posture") or r.get("sequence_name", "?"),
                         r.get("subject", "")), {})[r["variant"]] = r


def f(v, d=2):
    return "–" if v is None else f"{v:.{d}f}"


order = ["rigid_oracle", "identity", "fast_track", "icp", "regional", "nonrigid_graph",
         "nonrigid_10ms"]
print("## Track: GT RMSE of the tracked back at the last frame (mm), its normal part, "
      "CPU ms per registration\n")
print("| posture | subject | floor | " + " | ".join(order[1:]) + " |")
print("|---|---|---:|" + "---:|" * (len(order) - 1))
for (proto, posture, subject), v in sorted(rows.items()):
    if proto != "track":
        continue
    cells = []
    for name in order[1:]:
        r = v.get(name)
        if r is None:
            cells.append("")
            continue
        cpu = 1e3 * r["cpu_s"] / max(1, len(r["frame_cpu_s"]))
        rigid = f"; rigid T {f(r['rigid_rmse_mm'])}" if "rigid_rmse_mm" in r else ""
        cells.append(f"{f(r['rmse_mm'])} (n {f(r['rmse_normal_mm'])}{rigid}; {cpu:.0f} ms)")
    print(f"| {posture} | {subject} | {f(v['rigid_oracle']['floor_rmse_mm'])} | " +
          " | ".join(cells) + " |")
for proto, title, keys in [
        ("scene", "Scene: path RMSE / normal RMSE (mm) / within tolerance (%), frames after 0",
         ("scored_path_rmse_mm", "scored_path_normal_rmse_mm", "scored_path_within_tolerance")),
        ("session", "Session: path RMSE / normal RMSE (mm) / within tolerance (%); GT RMSE at "
         "the last frame (mm); median CPU ms per frame",
         ("path_rmse_mm", "path_normal_rmse_mm", "within_tolerance"))]:
    names = [n for n in order if any(n in v for (p, _, _), v in rows.items() if p == proto)]
    if not names:
        continue
    print(f"\n## {title}\n")
    print("| posture | subject | " + " | ".join(names) + " |")
    print("|---|---|" + "---:|" * len(names))
    for (p, posture, subject), v in sorted(rows.items()):
        if p != proto:
            continue
        cells = []
        for name in names:
            r = v.get(name)
            if r is None:
                cells.append("")
                continue
            c = f"{f(r[keys[0]])} / {f(r[keys[1]])} / {f(100 * r[keys[2]], 1)}"
            if proto == "session":
                c += f"; GT {f(r['gt_rmse_last_mm'])}; {f(1e3 * (r['latency_median_s'] or 0), 0)} ms"
            cells.append(c)
        print(f"| {posture} | {subject} | " + " | ".join(cells) + " |")
