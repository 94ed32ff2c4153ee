#!/usr/bin/env bash
# Installs what bathbench needs from Debian's packages (only what is missing), then configures
# and builds into build/. Idempotent: a second run installs nothing and rebuilds only changes.
#   BUILD_DIR=build  BUILD_TYPE=Release (when not set)  JOBS=$(nproc)
#   TARGETS="bathbench ..." builds only those (scripts/run.sh: the command line alone)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake pkg-config git
          libpcl-dev pcl-tools libopen3d-dev libeigen3-dev nlohmann-json3-dev
          libosmesa6-dev libpng-dev libbenchmark-dev libgtest-dev
          clang-14 libclang-rt-14-dev  # the fuzz targets (scripts/fuzz.sh): clang and libFuzzer
          # RealSense .bag import (issue 18): Debian's ROS 1 bag reader and message headers
          librosbag-storage-dev libsensor-msgs-dev libstd-msgs-dev libroscpp-core-dev
          libsqlite3-dev  # ROS 2 bag import (rosbag2's sqlite3 storage; Debian has no rosbag2)
          python3-open3d  # examples/python_open3d, the exec backend's worked method (issue 18)
          # report.html's 3D viewer (issue 18): headless Chromium runs its screenshot test
          # (ctest -R viewer_screenshot, skipped without it); npm below fetches three.js
          chromium)
# Debian's npm only when there is no npm at all (a Node.js from elsewhere brings its own, and
# Debian's would conflict with it).
command -v npm >/dev/null || packages+=(npm)

scripts/install_missing.sh setup "${packages[@]}"

# three.js for the viewer, exactly as reports/viewer/package-lock.json pins it (report.html
# inlines it; without it the page says where the viewer would be). Skipped when already there.
if [[ ! -f reports/viewer/node_modules/three/package.json ]] ||
   [[ reports/viewer/package-lock.json -nt reports/viewer/node_modules/three/package.json ]]; then
  (cd reports/viewer && npm ci --no-audit --no-fund)
fi

build_dir=${BUILD_DIR:-build}
jobs=${JOBS:-$(nproc)}
cmake_args=(-S . -B "$build_dir")
# Release unless the user chose otherwise (the CMakeLists defaults to Release too).
[[ -n "${BUILD_TYPE:-}" ]] && cmake_args+=(-DCMAKE_BUILD_TYPE="$BUILD_TYPE")
cmake "${cmake_args[@]}" >/dev/null
targets=()
for t in ${TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$build_dir" -j "$jobs" "${targets[@]}"
echo "setup: built ${TARGETS:-everything} in $build_dir (the command line: $build_dir/bin/bathbench)" >&2
