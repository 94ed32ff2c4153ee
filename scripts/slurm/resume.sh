#!/usr/bin/env bash
# Resubmits the shards of a sweep (scripts/slurm/submit.sh) whose results are missing,
# incomplete (stopped by the scheduler), stale or failed, and a merge after them; the shards
# that are complete are kept. With every shard complete it submits only the merge, if the
# merged results.json is missing or older than a shard, and otherwise nothing.
#   scripts/slurm/resume.sh DIR
# Refuses (exit 1) while a job of the sweep is still queued or running. Needs python3.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
dir=${1:?usage: scripts/slurm/resume.sh DIR}
[[ -f $dir/slurm/sweep.sh ]] || { echo "resume.sh: $dir/slurm/sweep.sh: missing (not a sweep of submit.sh)" >&2; exit 2; }
dir=$(realpath "$dir")
# shellcheck source=/dev/null
source "$dir/slurm/sweep.sh"
source "$here/queue.sh"

# Jobs of this sweep that Slurm still holds (squeue -r: one line per array task).
busy=()
if [[ -f $dir/slurm/jobs ]]; then
  queued=$(squeue -h -r -o '%F %K %T')
  while read -r id _; do
    while read -r job task state; do
      [[ $job == "$id" ]] && busy+=("job $id${task:+ task $task} $state")
    done <<<"$queued"
  done <"$dir/slurm/jobs"
fi
if ((${#busy[@]})); then
  echo "resume.sh: still queued or running: ${busy[*]}; resume when they have ended (or scancel them)" >&2
  exit 1
fi

redo=() merge_state=""
while read -r what state why; do
  if [[ $what == merge ]]; then
    merge_state="$state${why:+ ($why)}"
  elif [[ $state == redo ]]; then
    echo "shard $what/$shards: $why"
    redo+=("$what")
  fi
done < <(python3 "$here/shard_status.py" "$suite" "$shards" "$dir")

if ((${#redo[@]})); then
  list=$(IFS=,; echo "${redo[*]}")
  array=$(submit_shards "$dir" "$list")
  merge=$(submit_merge "$dir" "$array")
  echo "shards $list of $shards: job array $array"
  echo "merge: job $merge (after the array, however its tasks end)"
elif [[ $merge_state != ok ]]; then
  merge=$(submit_merge "$dir")
  echo "every shard complete; merge: job $merge (the merged results: $merge_state)"
else
  echo "every shard complete and merged: nothing to do"
fi
