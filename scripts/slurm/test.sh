#!/usr/bin/env bash
# The Slurm path, end to end, on this machine (issue 20; CI runs it from .ci/run). Brings up a
# one-node cluster (scripts/slurm/local_cluster.sh: munged, slurmctld and slurmd from
# Debian's slurm-wlm and munge, installed when missing, with a generated slurm.conf in a
# temporary folder, no systemd; needs root), then:
#   1. submit.sh runs tests/slurm/tiny_suite.json as 3 shards (2 at a time on the 2 CPUs);
#   2. shard 2 is cancelled mid-run (scancel: SIGTERM, SIGKILL KillWait s later, as at a time
#      limit): it must keep the runs it finished (complete: false, exit 143) and the merge
#      after the array must fail naming it;
#   3. resume.sh resubmits shard 2 alone and a merge;
#   4. the merged results.json must equal a single-process run of the suite apart from time,
#      host and split fields (scripts/slurm/same_results.py says which and why);
#   5. a second resume.sh has nothing to do.
# Everything it started is stopped on exit, failed or not. About 1-2 minutes on 2 cores.
#   BUILD_DIR=build  KEEP=1 (keep the temporary folder, its logs)
set -euo pipefail
cd "$(dirname "$0")/../.."
repo=$(pwd)
bathbench=$repo/${BUILD_DIR:-build}/bin/bathbench
suite=$repo/tests/slurm/tiny_suite.json
[[ -x $bathbench ]] || { echo "slurm test: $bathbench: not built (scripts/setup.sh)" >&2; exit 2; }

[[ $(id -u) -eq 0 ]] || { echo "slurm test: slurmd must run as root" >&2; exit 2; }

tmp=$(mktemp -d /tmp/bathbench-slurm.XXXXXX)
cluster=$tmp/cluster
cleanup() {
  local rc=$?
  set +e
  [[ -n ${single:-} ]] && kill "$single" 2>/dev/null && wait "$single" 2>/dev/null
  # Its jobs, then the daemons (scripts/slurm/local_cluster.sh down).
  [[ -f $cluster/slurm.conf ]] && scripts/slurm/local_cluster.sh down "$cluster"
  if ((rc != 0)); then
    echo "slurm test: FAILED (exit $rc); logs in $tmp" >&2
    tail -n 5 "$cluster"/*.log "$tmp"/out/logs/* 2>/dev/null >&2 || true
  elif [[ -z ${KEEP:-} ]]; then
    rm -rf "$tmp"
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

fail() { echo "slurm test: $*" >&2; exit 1; }
source scripts/slurm/wait_for.sh

# One node, 2 one-CPU slots.
export_conf=$(scripts/slurm/local_cluster.sh up "$cluster" 2)
eval "$export_conf"
echo "slurm test: cluster up ($SLURM_CONF)" >&2

# The reference, one process, while the cluster works.
"$bathbench" run --suite "$suite" --out "$tmp/single" --quiet 2>"$tmp/single.log" &
single=$!

out=$tmp/out
scripts/slurm/submit.sh --suite "$suite" --out "$out" --shards 3 --time 10 | tee "$tmp/submit.txt"
array=$(awk '/job array/ {print $NF}' "$tmp/submit.txt")
merge=$(awk '/^merge: job/ {print $3}' "$tmp/submit.txt")
[[ -n $array && -n $merge ]] || fail "submit.sh printed no job ids"

# Shard 2 runs cells 1, 4, 7, 10, 13 (round-robin): 15 progress lines. Once 4 are logged (the
# first cell whole and the next one's warm-up: icp, 2 timed pair runs to go) it is cancelled.
ticks() {
  local n
  n=$(grep -c '^\[' "$out/logs/shard-2.$array.out" 2>/dev/null) || true
  echo "${n:-0}"
}
started_4() { (($(ticks) >= 4)); }
wait_for 120 "shard 2's first cell" started_4
scancel "${array}_2"
echo "slurm test: cancelled shard 2 after $(ticks) of its 15 runs" >&2
gone() { [[ -z $(squeue -h -j "$1" 2>/dev/null) ]]; }
wait_for 180 "the array and the merge" gone "$array,$merge"

task2=$out/shards/2/task.txt
grep -qx 'exit_code=143' "$task2" || fail "shard 2: not stopped by SIGTERM: $(cat "$task2")"
python3 - "$out/shards/2/results.json" <<'EOF' || fail "shard 2 did not keep its finished runs"
import json, sys
meta, runs = (lambda r: (r["meta"], r["runs"]))(json.load(open(sys.argv[1])))
assert meta["complete"] is False and meta["shard"] == "2/3", meta
assert len(runs) >= 2 and runs[0]["cell"] == 1, [(r["cell"], r["repeat"]) for r in runs]
print(f"slurm test: shard 2 kept {len(runs)} runs, complete: false", file=sys.stderr)
EOF
grep -q 'shards stopped before their end.*2/3' "$out"/logs/merge."$merge".out ||
  fail "the merge did not name shard 2: $(cat "$out"/logs/merge."$merge".out)"
[[ ! -e $out/results.json ]] || fail "the merge wrote results without shard 2"

scripts/slurm/resume.sh "$out" | tee "$tmp/resume.txt"
grep -q '^shard 2/3: incomplete' "$tmp/resume.txt" || fail "resume.sh did not redo shard 2 (alone)"
(($(grep -c '^shard [0-9]*/3:' "$tmp/resume.txt") == 1)) || fail "resume.sh redid more than shard 2"
array2=$(awk '/job array/ {print $NF}' "$tmp/resume.txt")
merge2=$(awk '/^merge: job/ {print $3}' "$tmp/resume.txt")
wait_for 180 "the resumed shard and merge" gone "$array2,$merge2"
[[ -f $out/results.json ]] || fail "no merged results: $(cat "$out"/logs/merge."$merge2".out)"

wait "$single" || fail "the single-process run failed: $(cat "$tmp/single.log")"
single=""
python3 scripts/slurm/same_results.py "$out/results.json" "$tmp/single/results.json"
python3 - "$out/results.json" <<'EOF' || fail "merged meta"
import json, sys
meta = json.load(open(sys.argv[1]))["meta"]
assert meta["complete"] is True and sorted(meta["shards"]) == ["1/3", "2/3", "3/3"], meta
assert all(p["host"] and p["cpu_model"] for p in meta["parts"]), meta["parts"]
EOF
scripts/slurm/resume.sh "$out" | tee "$tmp/resume2.txt"
grep -q 'nothing to do' "$tmp/resume2.txt" || fail "a second resume.sh did something"
echo "slurm test: passed" >&2
