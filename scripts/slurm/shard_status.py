#!/usr/bin/env python3
"""The state of each shard of a sweep submit.sh queued, for resume.sh (issue 20).

    shard_status.py SUITE N DIR

One line per shard, "K ok" or "K redo WHY", then "merge ok" or "merge redo WHY". A shard is
redone when its DIR/shards/K/results.json is
  missing      (never written: not run yet, killed before it could write, or an error),
  stale        (of another suite or another split than SUITE and N),
  incomplete   (meta.complete false: stopped by a signal; or fewer cells in its runs than
                meta.matrix.cells_in_shard),
or failed      (task.txt records a non-zero exit code, or none: killed with SIGKILL).
The merge is redone when DIR/results.json is missing, not complete or older than a shard.
"""
import json
import os
import sys


def read_task(folder):
    """task.txt (key=value lines written by shard.sh), {} when there is none."""
    try:
        with open(os.path.join(folder, "task.txt"), encoding="utf-8") as f:
            return dict(line.rstrip("\n").split("=", 1) for line in f if "=" in line)
    except FileNotFoundError:
        return {}


def shard_state(suite, k, n, folder):
    path = os.path.join(folder, "results.json")
    try:
        with open(path, encoding="utf-8") as f:
            results = json.load(f)
        meta = results["meta"]
        runs = results["runs"]
    except FileNotFoundError:
        return "missing"
    except (ValueError, KeyError, TypeError) as e:
        return f"missing ({path} unreadable: {e})"
    if meta.get("suite", {}).get("content") != suite or meta.get("shard") != f"{k}/{n}":
        return f"stale (shard {meta.get('shard')} of another suite or split)"
    if not meta.get("complete", False):
        return f"incomplete (stopped before its end: {len(runs)} runs kept)"
    cells = len({run["cell"] for run in runs})
    expected = meta.get("matrix", {}).get("cells_in_shard", 0)
    if cells < expected:
        return f"incomplete ({cells} of {expected} cells)"
    task = read_task(folder)
    if task and task.get("exit_code", "") != "0":
        return f"failed (exit code '{task.get('exit_code', '')}' in task.txt)"
    return "ok"


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__.split("\n\n")[1])
    suite_file, n, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    with open(suite_file, encoding="utf-8") as f:
        suite = json.load(f)
    newest = 0.0
    for k in range(1, n + 1):
        folder = os.path.join(out, "shards", str(k))
        state = shard_state(suite, k, n, folder)
        print(k, state if state == "ok" else "redo " + state)
        if state == "ok":
            newest = max(newest, os.path.getmtime(os.path.join(folder, "results.json")))
    merged = os.path.join(out, "results.json")
    try:
        with open(merged, encoding="utf-8") as f:
            complete = json.load(f)["meta"].get("complete", False)
        if not complete:
            print("merge redo not complete")
        elif os.path.getmtime(merged) < newest:
            print("merge redo older than a shard")
        else:
            print("merge ok")
    except (OSError, ValueError, KeyError, TypeError):
        print("merge redo missing")


if __name__ == "__main__":
    main()
