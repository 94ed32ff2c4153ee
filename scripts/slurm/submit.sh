#!/usr/bin/env bash
# Runs a suite on a Slurm cluster (issue 20): a job array with one `bathbench run --shard K/N`
# per task, one CPU each, and a merge job that starts when every task has ended, however it
# ended (afterany), so that it can name the shards that are missing. Prints the job ids.
#
#   scripts/slurm/submit.sh --suite FILE --out DIR [--shards N] [--partition P] [--time T]
#       [--bathbench BIN] [-- RUN OPTIONS]     (e.g. -- --backends icp,paper --repeats 3)
#
# DIR/shards/K/        shard K's outputs, moved in by bathbench in one step at its end
# DIR/shards/K/task.txt  its last attempt: Slurm job, node, CPU model, exit code
# DIR/logs/            every task's and merge's Slurm output (the progress lines)
# DIR/slurm/sweep.sh   the settings resume.sh resubmits with; DIR/slurm/jobs: the job ids
# DIR/results.json     the merge (and its tables and report), once every shard is complete
#
# Paths are made absolute: the tasks run on other nodes, which must see the same file system
# (the build, the suite, DIR). The tasks are not --exclusive: timings compare only between
# nodes of one type (meta.cpu_model and meta.host of each shard; the merge's meta.parts).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)

suite="" out="" shards=4 partition="" time_limit="" bathbench="$repo/build/bin/bathbench"
run_options=()
usage() { sed -n '6,7p' "$0" | sed 's/^# *//' >&2; exit 2; }
while (($#)); do
  case $1 in
    --suite) suite=${2:?--suite needs a file}; shift 2 ;;
    --out) out=${2:?--out needs a folder}; shift 2 ;;
    --shards) shards=${2:?--shards needs a number}; shift 2 ;;
    --partition) partition=${2:?--partition needs a name}; shift 2 ;;
    --time) time_limit=${2:?--time needs a limit}; shift 2 ;;
    --bathbench) bathbench=${2:?--bathbench needs a path}; shift 2 ;;
    --) shift; run_options=("$@"); break ;;
    -h|--help) usage ;;
    *) echo "submit.sh: unknown argument '$1'" >&2; usage ;;
  esac
done
[[ -n $suite && -n $out ]] || usage
[[ -f $suite ]] || { echo "submit.sh: --suite $suite: no such file" >&2; exit 2; }
[[ $shards =~ ^[1-9][0-9]*$ ]] || { echo "submit.sh: --shards '$shards': not a number >= 1" >&2; exit 2; }
[[ -x $bathbench ]] || { echo "submit.sh: $bathbench: not built (scripts/setup.sh)" >&2; exit 2; }
command -v sbatch >/dev/null || { echo "submit.sh: sbatch not found (no Slurm here?)" >&2; exit 2; }
# The suite and options are checked here, before anything is queued.
"$bathbench" run --suite "$suite" --out "$out/shards/1" --shard "1/$shards" --dry-run \
  "${run_options[@]}" >/dev/null

mkdir -p "$out/shards" "$out/logs" "$out/slurm"
suite=$(realpath "$suite") out=$(realpath "$out") bathbench=$(realpath "$bathbench")
# What resume.sh needs to submit the same shards again.
{
  echo "# written by scripts/slurm/submit.sh; read by scripts/slurm/resume.sh"
  declare -p suite shards partition time_limit bathbench run_options
} >"$out/slurm/sweep.sh.tmp.$$"
mv "$out/slurm/sweep.sh.tmp.$$" "$out/slurm/sweep.sh"

source "$here/queue.sh"
array=$(submit_shards "$out" "1-$shards")
merge=$(submit_merge "$out" "$array")
echo "shards 1-$shards of $shards: job array $array"
echo "merge: job $merge (after the array, however its tasks end)"
