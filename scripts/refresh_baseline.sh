#!/usr/bin/env bash
# Refreshes the regression gate's baseline: runs the smoke suite and copies its results.json
# to reports/baseline/results.json. Never automatic: look at the differences it makes (the
# compare table printed below), then commit the new baseline yourself in a reviewed commit.
#   BUILD_DIR=build
set -euo pipefail
cd "$(dirname "$0")/.."
bathbench=${BUILD_DIR:-build}/bin/bathbench
baseline=reports/baseline/results.json
[[ -x "$bathbench" ]] || { echo "refresh: $bathbench not built (run scripts/setup.sh)" >&2; exit 2; }

out=$(mktemp -d "${TMPDIR:-/tmp}/bathbench-baseline.XXXXXX")
trap 'rm -rf "$out"' EXIT
"$bathbench" generate --scenario scenarios/postures/twist.json --set subject=s1 --set frames=4 \
  --set camera.width=424 --set camera.height=240 --out "$out/recorded/twist_s1" >/dev/null
"$bathbench" run --suite scenarios/suites/smoke.json --out "$out" --quiet >/dev/null

if [[ -f "$baseline" ]]; then
  echo "refresh: the new results against the old baseline:" >&2
  "$bathbench" compare --baseline "$baseline" --current "$out/results.json" || true
fi
mkdir -p "$(dirname "$baseline")"
cp "$out/results.json" "$baseline.tmp" && mv "$baseline.tmp" "$baseline"
cat >&2 <<MSG
refresh: wrote $baseline (git revision $(git rev-parse --short HEAD 2>/dev/null || echo '?')).
refresh: this is NOT committed. Review it (git diff --stat $baseline; the table above), then
refresh:   git add $baseline && git commit -m "baseline: refresh smoke results (why)" -- $baseline
MSG
