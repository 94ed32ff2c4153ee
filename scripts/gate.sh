#!/usr/bin/env bash
# The regression gate on the smoke suite: runs scenarios/suites/smoke.json into a temporary
# folder and compares it with the committed baseline (reports/baseline/results.json), printing
# the table. Exit code of `bathbench compare`: 0 nothing regressed, 1 a regression, 2 unusable
# input (e.g. the suite changed: refresh the baseline with scripts/refresh_baseline.sh).
#   BUILD_DIR=build  GATE_OUT=(a mktemp folder, removed afterwards unless given)
#   Further arguments go to `bathbench compare` (e.g. --speed-rel 0.5 --format json).
# Then runs the gate's self-check (build/bin/gate_selfcheck) when it is built.
# Needs a built tree (scripts/setup.sh); .ci/run calls it after the tests.
set -euo pipefail
cd "$(dirname "$0")/.."
bathbench=${BUILD_DIR:-build}/bin/bathbench
baseline=reports/baseline/results.json
[[ -x "$bathbench" ]] || { echo "gate: $bathbench not built (run scripts/setup.sh)" >&2; exit 2; }
[[ -f "$baseline" ]] || { echo "gate: no baseline $baseline (scripts/refresh_baseline.sh)" >&2; exit 2; }

if [[ -n "${GATE_OUT:-}" ]]; then
  out=$GATE_OUT
  mkdir -p "$out"
else
  out=$(mktemp -d "${TMPDIR:-/tmp}/bathbench-gate.XXXXXX")
  trap 'rm -rf "$out"' EXIT
fi

start=$(date +%s)
# The smoke suite's second sequence is a recorded folder under its --out (smoke.json says so).
"$bathbench" generate --scenario scenarios/postures/twist.json --set subject=s1 --set frames=4 \
  --set camera.width=424 --set camera.height=240 --out "$out/recorded/twist_s1" >/dev/null
"$bathbench" run --suite scenarios/suites/smoke.json --out "$out" --quiet >/dev/null
run_s=$(($(date +%s) - start))

set +e
"$bathbench" compare --baseline "$baseline" --current "$out/results.json" "$@"
rc=$?
set -e
echo "gate: smoke suite ran in ${run_s} s; compare exit code $rc" \
  "(0 pass, 1 regression, 2 unusable input)" >&2
((rc == 0)) || exit $rc

# The gate's own check: a backend slowed 20x must fail the speed check in a real run, and
# unchanged code must pass (tests/gate/gate_selfcheck.cpp; wall-clock, so not in ctest).
selfcheck=${BUILD_DIR:-build}/bin/gate_selfcheck
if [[ -x "$selfcheck" ]]; then
  "$selfcheck" || { echo "gate: the gate's self-check failed (see above)" >&2; exit 1; }
fi
