#!/usr/bin/env bash
# One task of the array submit.sh queues: shard $SLURM_ARRAY_TASK_ID of N into DIR/shards/K.
#   shard.sh BATHBENCH SUITE N DIR [RUN OPTIONS]     (run by sbatch; not by hand)
# bathbench writes into DIR/shards/K/.bathbench-staging.PID and moves its outputs in at the
# end, so the folder holds a whole earlier attempt or a whole new one. When Slurm stops the
# task (scancel, the time limit: SIGTERM to every process of the job, SIGKILL KillWait seconds
# later) bathbench gets the SIGTERM itself and writes the runs it finished, complete: false;
# this shell only waits for it (forwarding the signal would be a second one, which kills at
# once) and records the exit code in DIR/shards/K/task.txt for resume.sh.
set -uo pipefail
bathbench=$1 suite=$2 n=$3 dir=$4
shift 4
k=${SLURM_ARRAY_TASK_ID:?shard.sh: not a Slurm array task}
out=$dir/shards/$k
mkdir -p "$out"

cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)
record() {  # the attempt so far, written whole (temporary name, then rename)
  {
    echo "job=${SLURM_ARRAY_JOB_ID:-?}_${k}"
    echo "job_id=${SLURM_JOB_ID:-?}"
    echo "node=$(hostname -s)"
    echo "cpu_model=$cpu"
    echo "started=$started"
    echo "exit_code=$1"
  } >"$out/.task.txt.$$"
  mv "$out/.task.txt.$$" "$out/task.txt"
}
started=$(date -u +%Y-%m-%dT%H:%M:%SZ)
record ""  # empty: running, or killed before it could say

signalled=0
trap 'signalled=1' TERM INT  # set before the child starts; the child gets the default back
"$bathbench" run --suite "$suite" --shard "$k/$n" --out "$out" "$@" &
pid=$!
wait "$pid"
rc=$?
# A trapped signal ends `wait` early: wait again for bathbench to write and exit (127: it
# had already been reaped, the first status was its own).
while ((signalled)); do
  signalled=0
  wait "$pid"
  status=$?
  ((status == 127)) || rc=$status
done
record "$rc"
echo "shard $k/$n on $(hostname -s): exit $rc" >&2
exit "$rc"
