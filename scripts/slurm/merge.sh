#!/usr/bin/env bash
# The job submit.sh and resume.sh queue after the shards: merges DIR/shards/*/results.json into
# DIR (results.json, tables, report).   merge.sh BATHBENCH N DIR     (run by sbatch)
# bathbench merge refuses, naming them, shards that are missing or were stopped before their
# end (exit 2; DIR keeps what it had): then scripts/slurm/resume.sh DIR runs them again.
set -euo pipefail
bathbench=$1 n=$2 dir=$3
parts=()
absent=()
for ((k = 1; k <= n; ++k)); do
  if [[ -f $dir/shards/$k/results.json ]]; then
    parts+=("$dir/shards/$k/results.json")
  else
    absent+=("$k/$n")
  fi
done
if ((${#parts[@]} == 0)); then
  echo "merge.sh: $dir/shards: no shard wrote a results.json (shards missing: ${absent[*]})" >&2
  exit 2
fi
exec "$bathbench" merge "${parts[@]}" --out "$dir"
