#!/usr/bin/env bash
# The fuzz run (fuzz/README.md): builds the libFuzzer targets of fuzz/ with clang, ASan and UBSan
# into build-fuzz/, then for each target runs every committed input once (fuzz/corpus/<target>,
# fuzz/regressions/<target>) and fuzzes from them for FUZZ_SECONDS. A crash, a leak, an input
# slower than 10 s, an allocation above 2 GB or an error that does not name the file fails the
# run; the input that did it is kept in $FUZZ_BUILD_DIR/artifacts/ and the log is printed.
#   FUZZ_BUILD_DIR=build-fuzz  FUZZ_SECONDS=30  FUZZ_SEED=1 (0: a random seed)  JOBS=$(nproc)
#   FUZZ_TARGETS="pcd ply sequence scenario suite ros2_image"  (fuzz_<name>)
# Needs clang-14 and libclang-rt-14-dev (scripts/setup.sh installs them).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${FUZZ_BUILD_DIR:-build-fuzz}
seconds=${FUZZ_SECONDS:-30}
seed=${FUZZ_SEED:-1}
jobs=${JOBS:-$(nproc)}
read -r -a names <<<"${FUZZ_TARGETS:-pcd ply sequence scenario suite ros2_image}"

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
# -O1: the usual speed/compile-time trade for fuzzing; Debug keeps assertions (Eigen's too).
CC=clang-14 CXX=clang++-14 cmake -S . -B "$build" -DBATHBENCH_FUZZ=ON -DBATHBENCH_BUILD_TESTS=OFF \
  -DBATHBENCH_BUILD_BENCHMARKS=OFF -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-g -O1" \
  "${launcher[@]}" >/dev/null
targets=()
for n in "${names[@]}"; do targets+=(--target "fuzz_$n"); done
cmake --build "$build" -j "$jobs" "${targets[@]}"

artifacts=$build/artifacts
mkdir -p "$artifacts"
work=$(mktemp -d "${TMPDIR:-/tmp}/bathbench-fuzz-run.XXXXXX")
trap 'rm -rf "$work"' EXIT
export TMPDIR=$work  # the targets' scratch folders
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}
common=(-timeout=10 -rss_limit_mb=2048 -artifact_prefix="$artifacts/")

failed=()
for n in "${names[@]}"; do
  bin=$build/bin/fuzz_$n
  inputs=(fuzz/corpus/"$n")
  [[ -d fuzz/regressions/$n ]] && inputs+=(fuzz/regressions/"$n")
  log=$work/$n.log
  start=$(date +%s)
  # 1. Every committed input once; 2. new inputs for $seconds (written to a scratch corpus, the
  # committed one is only read).
  if "$bin" "${common[@]}" -runs=0 "${inputs[@]}" >"$log" 2>&1 &&
    mkdir -p "$work/corpus_$n" &&
    "$bin" "${common[@]}" -seed="$seed" -max_total_time="$seconds" -print_final_stats=1 \
      "$work/corpus_$n" "${inputs[@]}" >>"$log" 2>&1; then
    execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || true)
    echo "fuzz: fuzz_$n clean: ${execs:-?} inputs in $(($(date +%s) - start)) s" >&2
  else
    tail -60 "$log" >&2
    echo "fuzz: fuzz_$n FAILED (reproducer in $artifacts/; rerun: $bin $artifacts/<file>)" >&2
    failed+=("fuzz_$n")
  fi
done
if ((${#failed[@]})); then
  echo "fuzz: failed: ${failed[*]}" >&2
  exit 1
fi
