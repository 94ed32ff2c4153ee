#!/usr/bin/env bash
# The sanitizer run (fuzz/README.md): builds the fast tests with AddressSanitizer and
# UndefinedBehaviorSanitizer (gcc; -fno-sanitize-recover, so the first error fails its test)
# into build-asan/ and runs them with ctest. Only the tests of datasets/ and the gate's compare
# are built: the tests of algorithms/, bench/harness and the command line need every backend
# (PCL, Open3D) compiled with the sanitizers, which alone would take longer than CI allows.
#   SANITIZE_BUILD_DIR=build-asan  JOBS=$(nproc)  further arguments go to ctest
set -euo pipefail
cd "$(dirname "$0")/.."
build=${SANITIZE_BUILD_DIR:-build-asan}
jobs=${JOBS:-$(nproc)}
# Test executables and why each is here or not (its cost is in fuzz/README.md).
tests=(test_io_cloud test_io_bounds test_io_recorded    # PCD, PLY, LZF, TUM PNG readers
       test_sequence_scenario test_sequence_folder        # scenario and sequence.json readers
       test_sequence_render test_sequence_motion          # rasterizer, noise, ground truth
       test_sequence_body_motion                          # the real body through the renderer
       test_synthetic_body test_synthetic_makehuman       # the body and its MakeHuman loader
       test_gate_compare)                                 # the gate's JSON reading
# Left out: test_io_pcl_interop, test_io_open3d_interop, test_sequence_pcl (PCL/Open3D builds).

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B "$build" -DBATHBENCH_SANITIZE=ON -DBATHBENCH_BUILD_BENCHMARKS=OFF \
  -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-g -O1" "${launcher[@]}" >/dev/null
targets=()
for t in "${tests[@]}"; do targets+=(--target "$t"); done
cmake --build "$build" -j "$jobs" "${targets[@]}"

export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
label=$(IFS='|'; echo "^(${tests[*]})\$")
ctest --test-dir "$build" -L "$label" --output-on-failure -j "$jobs" "$@"
