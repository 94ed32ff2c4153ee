#!/usr/bin/env bash
# Set-up, then the main job: the paper's Tables 1-2 on the built-in synthetic sequences.
#   OUT=out/paper  REPEATS=(the suite's)  EXTRA: further arguments for `bathbench run`
set -euo pipefail
cd "$(dirname "$0")/.."
TARGETS=${TARGETS:-bathbench} scripts/setup.sh  # the tests are scripts/test.sh's to build
out=${OUT:-out/paper}
args=(run --suite scenarios/suites/paper_tables.json --out "$out")
[[ -n "${REPEATS:-}" ]] && args+=(--repeats "$REPEATS")
"${BUILD_DIR:-build}/bin/bathbench" "${args[@]}" "$@"
echo "run: tables in $out/table1_runtime.md and $out/table2_rmse.md, report in $out/report.html"
