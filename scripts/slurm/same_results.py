#!/usr/bin/env python3
"""Whether two results.json files of one suite hold the same results (issue 20's check that a
sharded, merged run equals a single-process one).

    same_results.py A B     exit 0 the same, 1 different (the differing paths printed)

Left out before comparing, and why:
  time fields, anywhere (bench/harness/meta.cpp, is_time_field: date, runtime_s, cpu_s,
    stages_s, latency_*, frame_latency_s, frame_cpu_s, registration_median_s, frame_registration_s,
    calibration): they measure the run, not its result;
  where it ran, in meta (host, cpu_model, hardware_threads): shards may run on other nodes;
  how it was split, in meta (shard, shards, parts, merged_from, missing_shards,
    incomplete_shards, command_line, matrix.cells_in_shard): a merge records its parts, a
    whole run does not.
Everything else must be equal: every record (the figures, statuses, settings, the sequence,
the cell and repeat numbering, their order) and the rest of meta (suite, matrix.cells,
variants, baselines, repeats, warmup, threads, build and git revision, complete).
"""
import json
import sys

TIME_FIELDS = {"date", "runtime_s", "cpu_s", "stages_s", "latency_median_s", "latency_p95_s",
               "latency_p99_s", "latency_max_s", "latency_wall_median_s", "frame_latency_s",
               "registration_median_s", "frame_registration_s", "frame_cpu_s", "calibration"}
HOST_FIELDS = {"host", "cpu_model", "hardware_threads"}
SPLIT_FIELDS = {"shard", "shards", "parts", "merged_from", "missing_shards",
                "incomplete_shards", "command_line"}


def without(value, drop):
    if isinstance(value, dict):
        return {k: without(v, drop) for k, v in value.items() if k not in drop}
    if isinstance(value, list):
        return [without(v, drop) for v in value]
    return value


def comparable(results):
    meta = without(results["meta"], TIME_FIELDS | HOST_FIELDS | SPLIT_FIELDS)
    meta.get("matrix", {}).pop("cells_in_shard", None)
    return {"format": results["format"], "meta": meta,
            "runs": without(results["runs"], TIME_FIELDS)}


def differences(a, b, path=""):
    if isinstance(a, dict) and isinstance(b, dict):
        for key in sorted(set(a) | set(b)):
            if key not in a or key not in b:
                yield f"{path}.{key}: only in {'B' if key not in a else 'A'}"
            else:
                yield from differences(a[key], b[key], f"{path}.{key}")
    elif isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            yield f"{path}: {len(a)} entries != {len(b)}"
        for i, (x, y) in enumerate(zip(a, b)):
            yield from differences(x, y, f"{path}[{i}]")
    elif a != b or type(a) is not type(b):
        yield f"{path}: {json.dumps(a)[:80]} != {json.dumps(b)[:80]}"


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__.split("\n\n")[1])
    loaded = []
    for path in sys.argv[1:]:
        with open(path, encoding="utf-8") as f:
            loaded.append(comparable(json.load(f)))
    found = list(differences(*loaded))
    for line in found[:40]:
        print(line)
    if found:
        print(f"{len(found)} difference(s) between {sys.argv[1]} (A) and {sys.argv[2]} (B)")
        sys.exit(1)
    runs = len(loaded[0]["runs"])
    print(f"same results: {runs} runs, apart from time, host and split fields")


if __name__ == "__main__":
    main()
