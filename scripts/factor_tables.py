#!/usr/bin/env python3
"""Issue 17's per-factor tables: how each backend's accuracy changes with the body, the depth
camera's noise model, the robot in the view and the motion's amplitude.

    scripts/factor_tables.py                   # the four factor tables and the rankings
    scripts/factor_tables.py population FILE   # reports/population: distribution over subjects

Reads committed results.json files (bathbench.results/1; paths below, relative to the working
directory, so run it from the repository's root) and prints Markdown. The accuracy of a run is
its ground-truth RMSE above the rigid floor, `rmse_mm - floor_rmse_mm` (mm; track: at the last
tracked frame): the part of the error a rigid registration could have removed. A sequence's
value is the median over its repeats; a cell is the median over the sequences it holds, with
`ok` (runs whose status is ok) and `near` (ok and within 2 mm of the floor, the perturbation
protocol's default success margin) counted over its runs. Where a backend's `settings` differ
between the runs compared, the table says so (then the change is not the factor's alone).
Python 3 standard library only.
"""
import json
import statistics
import sys
from collections import defaultdict

BASELINES = ("identity", "rigid_oracle")
NEAR_MM = 2.0  # the perturbation protocol's default success_margin_mm
TIE_MM = 0.2  # closer than this, two backends' order is not read as a ranking (one seed each)


def fail(message):
    print(f"factor_tables: {message}", file=sys.stderr)
    sys.exit(2)


def load(path):
    try:
        with open(path) as f:
            doc = json.load(f)
    except (OSError, ValueError) as e:
        fail(f"{path}: cannot read ({e})")
    if doc.get("format") != "bathbench.results/1":
        fail(f"{path}: not a bathbench.results/1 file")
    return doc


def base_posture(run):
    """Posture without the amplitude suffix: tilt_x0.5 -> tilt."""
    return run.get("posture", "").split("_x")[0]


class Level:
    """One level of a factor: the runs of one results.json, grouped per (protocol, backend)."""

    def __init__(self, label, path, protocols=None, posture_suffix=None):
        self.label, self.path = label, path
        doc = load(path)
        self.meta = doc["meta"]
        self.values = defaultdict(lambda: defaultdict(list))  # (prot, var) -> seq -> gaps
        self.runs = defaultdict(lambda: [0, 0, 0])  # (prot, var) -> [ok, near, runs]
        self.settings = defaultdict(set)  # (prot, var) -> settings as JSON text
        self.extra = defaultdict(lambda: defaultdict(list))  # (prot, var) -> field -> values
        for r in doc["runs"]:
            if protocols and r["protocol"] not in protocols:
                continue
            if posture_suffix and not r.get("posture", "").endswith(posture_suffix):
                continue
            key = (r["protocol"], r["variant"])
            seq = (base_posture(r), r.get("subject", ""))
            self.settings[key].add(json.dumps(r.get("settings", {}), sort_keys=True))
            gap = None
            if isinstance(r.get("rmse_mm"), (int, float)) and isinstance(
                    r.get("floor_rmse_mm"), (int, float)):
                gap = r["rmse_mm"] - r["floor_rmse_mm"]
                self.values[key][seq].append(gap)
            ok = r.get("status") == "ok"
            self.runs[key][0] += ok
            self.runs[key][1] += ok and gap is not None and gap <= NEAR_MM
            self.runs[key][2] += 1
            for field in ("occluded_back_share_source", "occluded_back_share_target"):
                if isinstance(r.get(field), (int, float)):
                    self.extra[key][field].append(r[field])

    def keys(self):
        return set(self.runs)

    def sequences(self, key):
        return {s: statistics.median(v) for s, v in self.values[key].items()}

    def median(self, key, only=None):
        seqs = self.sequences(key)
        vals = [v for s, v in seqs.items() if only is None or s in only]
        return statistics.median(vals) if vals else None

    def count(self, key):
        ok, near, n = self.runs[key]
        return f"{ok}/{n} ok, {near} near"

    def source(self):
        m = self.meta
        rev = m.get("git_revision_built") or m.get("git_revision") or "?"
        return (f"`{self.path}` (binary from {rev[:7]}, run {m.get('date', '?')[:10]}, "
                f"{'complete' if m.get('complete', True) else 'INCOMPLETE'})")


def fmt(x):
    return "–" if x is None else f"{x:.2f}".replace("-0.00", "0.00")


def settings_difference(present):
    """'same', or the setting keys whose values differ between (or within) the levels."""
    dicts = [json.loads(t) for p in present for t in p]
    keys = set().union(*dicts) if dicts else set()
    differ = sorted(k for k in keys if len({json.dumps(d.get(k)) for d in dicts}) > 1)
    return "same" if not differ else "differ: " + ", ".join(f"`{k}`" for k in differ)


def factor_table(title, levels, paired, note=""):
    """One Markdown table: rows protocol x backend, a column per level, the change from the
    first level. paired: compare only the (posture, subject) sequences every level holds."""
    print(f"## {title}\n")
    for lv in levels:
        print(f"- {lv.label}: {lv.source()}")
    if note:
        print(f"\n{note}")
    print()
    # Only what every level ran: a backend missing at one level has no change to show.
    keys = sorted(set.intersection(*(lv.keys() for lv in levels)),
                  key=lambda k: (k[0], k[1] in BASELINES, k[1]))
    head = " | ".join(f"{lv.label}" for lv in levels)
    print(f"| protocol | backend | {head} | change (last − first) | settings |")
    print("|---|---|" + "---:|" * len(levels) + "---:|---|")
    rankings = defaultdict(dict)  # level label -> protocol -> [(median, backend)]
    changed = set()  # (protocol, backend) whose settings differ between the levels
    for key in keys:
        common = None
        if paired:
            common = set.intersection(*(set(lv.sequences(key)) for lv in levels))
        cells, medians = [], []
        for lv in levels:
            m = lv.median(key, common)
            medians.append(m)
            cells.append(f"{fmt(m)} ({lv.count(key)})")
            if m is not None and key[1] not in BASELINES:
                rankings[lv.label].setdefault(key[0], []).append((m, key[1]))
        change = (fmt(medians[-1] - medians[0])
                  if medians[0] is not None and medians[-1] is not None else "–")
        settings = settings_difference([lv.settings[key] for lv in levels])
        if settings != "same":
            changed.add(key)
        print(f"| {key[0]} | {key[1]} | {' | '.join(cells)} | {change} | {settings} |")
    print()
    print("Ranking (registration backends by the median above the floor, best first):\n")
    protocols = sorted({p for r in rankings.values() for p in r})
    for protocol in protocols:
        orders = []
        for lv in levels:
            ranked = sorted(rankings[lv.label].get(protocol, []))
            order = " < ".join(f"{b} {m:.2f}" for m, b in ranked)
            orders.append([b for _, b in ranked])
            print(f"- {protocol}, {lv.label}: {order or '–'}")
        shared = set.intersection(*(set(o) for o in orders if o)) if any(orders) else set()
        shared -= {b for p, b in changed if p == protocol}
        restricted = [[b for b in o if b in shared] for o in orders if o]
        verdict = "the same" if all(o == restricted[0] for o in restricted) else "NOT the same"
        print(f"  - order of the backends every level ran with the same settings "
              f"({', '.join(sorted(shared))}): {verdict} at every level")
        medians = {lv.label: dict((b, m) for m, b in rankings[lv.label].get(protocol, []))
                   for lv in levels}
        flips = []
        for a in sorted(shared):
            for b in sorted(shared):
                ahead = [lv for lv, d in medians.items() if d[b] - d[a] > TIE_MM]
                behind = [lv for lv, d in medians.items() if d[a] - d[b] > TIE_MM]
                if a < b and ahead and behind:
                    flips.append(f"{a} vs {b}: " + ", ".join(
                        f"{lv} {medians[lv][a]:.2f} / {medians[lv][b]:.2f}" for lv in medians))
        print(f"  - pairs whose order flips by more than {TIE_MM} mm each way: "
              + ("; ".join(flips) if flips else "none"))
    print()


def occlusion_shares(level):
    shares = []
    for key, fields in level.extra.items():
        for field, vals in fields.items():
            shares += vals
    return shares


def main_factors():
    body_note = (
        "Procedural s1/s2 and the population run the same suite protocols (pair: frame 0 onto "
        "the last; track: the first 4 frames, stride 1); the MakeHuman body's runs are the "
        "nonrigid suites' track (frames 0, 3, ..., 15 chained), compared with the procedural "
        "body's run of the same protocol. Unpaired: the levels hold different subjects.")
    factor_table("Body: procedural s1/s2 vs the population (pair, track over 4 frames)", [
        Level("procedural s1/s2", "reports/variants/results.json", {"pair", "track"}),
        Level("population (8 subjects)", "reports/population/results.json", {"pair", "track"}),
    ], paired=False, note=body_note)
    factor_table("Body: procedural vs MakeHuman hm08 (track, frames 0, 3, ..., 15)", [
        Level("procedural s1/s2", "reports/nonrigid/results.json", {"track"}),
        Level("MakeHuman s1/s2", "reports/nonrigid/makehuman/results.json", {"track"}),
    ], paired=True)
    factor_table("Noise: ideal vs d455", [
        Level("ideal", "reports/noise/ideal/results.json", {"pair", "track"}),
        Level("d455", "reports/noise/d455/results.json", {"pair", "track"}),
    ], paired=True, note="Tilt, twist and the static body (posture `still`), s1 and s2.")
    without = Level("no robot", "reports/occlusion/without/results.json", {"pair", "track"})
    with_robot = Level("robot in view", "reports/occlusion/with/results.json", {"pair", "track"})
    shares = occlusion_shares(with_robot)
    note = "Tilt, twist and arm swing, s1 and s2, full resolution."
    if shares:
        note += (f" Share of the back's pixels the robot hid, over the runs' source and target "
                 f"frames: median {100 * statistics.median(shares):.1f} %, "
                 f"{100 * min(shares):.1f}–{100 * max(shares):.1f} %.")
    factor_table("Occlusion: none vs the robot's brush and arm", [without, with_robot],
                 paired=True, note=note)
    factor_table("Amplitude: 0.5x, 1x, 2x (pair)", [
        Level("0.5x", "reports/amplitude/results.json", {"pair"}, "_x0.5"),
        Level("1x", "reports/paper/results.json", {"pair"}),
        Level("2x", "reports/amplitude/results.json", {"pair"}, "_x2"),
    ], paired=True, note=("The paper's four postures, s1 and s2; 0.5x and 2x are one "
                          "results.json (split by the posture suffix below), 1x is reports/paper "
                          "(3 repeats; a sequence's value is their median)."))


def main_population(path):
    doc = load(path)
    per = defaultdict(lambda: defaultdict(list))  # (prot, var) -> subject -> gaps over postures
    post = defaultdict(lambda: defaultdict(list))  # (prot, var, posture) -> subject -> gaps
    runs = defaultdict(lambda: [0, 0, 0])
    age = {}
    for r in doc["runs"]:
        key = (r["protocol"], r["variant"])
        subject = r.get("subject", "")
        age[subject] = float(r.get("sequence", {}).get("set", {}).get("subject.age_years", "nan"))
        gap = None
        if isinstance(r.get("rmse_mm"), (int, float)) and isinstance(
                r.get("floor_rmse_mm"), (int, float)):
            gap = r["rmse_mm"] - r["floor_rmse_mm"]
            per[key][subject].append(gap)
            post[key + (r.get("posture", ""),)][subject].append(gap)
        ok = r.get("status") == "ok"
        runs[key][0] += ok
        runs[key][1] += ok and gap is not None and gap <= NEAR_MM
        runs[key][2] += 1
    old = sorted(s for s, a in age.items() if a >= 65)
    young = sorted(s for s, a in age.items() if a < 65)
    print(f"# GT RMSE − rigid floor (mm) over the subjects of `{path}`\n")
    print(f"Under 65: {', '.join(young)}; 65 and over: {', '.join(old)}. A subject's value is "
          f"the mean over the postures it ran; `ok`: runs with status ok; `near`: ok and within "
          f"{NEAR_MM:.0f} mm of the floor.\n")
    print("| protocol | backend | subjects | median | min (subject) | max (subject) | "
          "median < 65 | median ≥ 65 | ok | near |")
    print("|---|---|---:|---:|---|---|---:|---:|---:|---:|")
    for key in sorted(per, key=lambda k: (k[0], k[1] in BASELINES, k[1])):
        means = {s: statistics.mean(v) for s, v in per[key].items()}
        lo, hi = min(means, key=means.get), max(means, key=means.get)
        y = [means[s] for s in young if s in means]
        o = [means[s] for s in old if s in means]
        ok, near, n = runs[key]
        print(f"| {key[0]} | {key[1]} | {len(means)} | {statistics.median(means.values()):.2f} | "
              f"{means[lo]:.2f} ({lo}) | {means[hi]:.2f} ({hi}) | "
              f"{fmt(statistics.median(y) if y else None)} | "
              f"{fmt(statistics.median(o) if o else None)} | {ok}/{n} | {near}/{n} |")
    print("\n## Per posture\n")
    print("| protocol | posture | backend | median | min (subject) | max (subject) | "
          "median < 65 | median ≥ 65 |")
    print("|---|---|---|---:|---|---|---:|---:|")
    for key in sorted(post, key=lambda k: (k[0], k[2], k[1] in BASELINES, k[1])):
        vals = {s: statistics.median(v) for s, v in post[key].items()}
        lo, hi = min(vals, key=vals.get), max(vals, key=vals.get)
        y = [vals[s] for s in young if s in vals]
        o = [vals[s] for s in old if s in vals]
        print(f"| {key[0]} | {key[2]} | {key[1]} | {statistics.median(vals.values()):.2f} | "
              f"{vals[lo]:.2f} ({lo}) | {vals[hi]:.2f} ({hi}) | "
              f"{fmt(statistics.median(y) if y else None)} | "
              f"{fmt(statistics.median(o) if o else None)} |")


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "population":
        main_population(sys.argv[2])
    elif len(sys.argv) == 1:
        main_factors()
    else:
        fail("usage: factor_tables.py | factor_tables.py population RESULTS.json")
