# Sourced by submit.sh and resume.sh after DIR/slurm/sweep.sh (suite, shards, partition,
# time_limit, bathbench, run_options): submits the shards of a sweep and the merge after them.
# Each appends the job id to DIR/slurm/jobs and prints it on stdout.
queue_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)

sbatch_common() {  # the options every job of the sweep gets
  common=(--job-name="bathbench-$(basename "$suite" .json)$1" --ntasks=1 --cpus-per-task=1)
  [[ -n $partition ]] && common+=(--partition="$partition")
  [[ -n $time_limit ]] && common+=(--time="$time_limit")
  return 0
}

# submit_shards DIR LIST: the array tasks LIST ("1-4", "2,5") of shard.sh, one CPU each (the
# suite's `threads`, default 1, should match).
submit_shards() {
  local dir=$1 list=$2 id common
  sbatch_common ""
  id=$(sbatch --parsable "${common[@]}" --array="$list" --output="$dir/logs/shard-%a.%A.out" \
    "$queue_dir/shard.sh" "$bathbench" "$suite" "$shards" "$dir" "${run_options[@]}")
  id=${id%%;*}  # "id;cluster" on a multi-cluster set-up
  [[ -n $id ]] || { echo "queue.sh: sbatch gave no job id for shards $list (see above)" >&2; return 2; }
  echo "$id shards $list" >>"$dir/slurm/jobs"
  echo "$id"
}

# submit_merge DIR [ARRAY]: merge.sh, after the job ARRAY has ended however it ended
# (afterany), so that it can name the shards that are missing.
submit_merge() {
  local dir=$1 after=${2:-} id common
  sbatch_common "-merge"
  [[ -n $after ]] && common+=(--dependency="afterany:$after" --kill-on-invalid-dep=no)
  id=$(sbatch --parsable "${common[@]}" --output="$dir/logs/merge.%j.out" \
    "$queue_dir/merge.sh" "$bathbench" "$shards" "$dir")
  id=${id%%;*}
  [[ -n $id ]] || { echo "queue.sh: sbatch gave no job id for the merge (see above)" >&2; return 2; }
  echo "$id merge" >>"$dir/slurm/jobs"
  echo "$id"
}
