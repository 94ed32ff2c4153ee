#!/usr/bin/env bash
# The variants report (issue 8): scenarios/suites/variants.json with every variant in its own
# process — `--shard K/N` with N = the number of variants runs exactly the K-th one, because
# cells are numbered variant-innermost — merged into one results.json with its tables, images
# and report.html; then scenarios/suites/variants_threads.json (the same registrations at 1 and
# 2 threads, one process per variant too). Needs a built tree (scripts/setup.sh).
#   OUT=out/variants  BUILD_DIR=build  SUITE=scenarios/suites/variants.json
set -euo pipefail
cd "$(dirname "$0")/.."
bathbench=${BUILD_DIR:-build}/bin/bathbench
out=${OUT:-out/variants}
[[ -x "$bathbench" ]] || { echo "variants: $bathbench not built (run scripts/setup.sh)" >&2; exit 2; }

# Runs suite $1 one variant per process into $2/parts/K, then merges into $2.
per_variant() {
  local suite=$1 dir=$2 n k parts=()
  n=$("$bathbench" run --suite "$suite" --out "$dir" --dry-run | awk '/^variants /{print NF-1}')
  [[ "$n" =~ ^[0-9]+$ && "$n" -gt 0 ]] || { echo "variants: no variants in $suite" >&2; exit 2; }
  for ((k = 1; k <= n; k++)); do
    echo "variants: $suite, variant $k/$n" >&2
    "$bathbench" run --suite "$suite" --shard "$k/$n" --out "$dir/parts/$k" --quiet >/dev/null
    parts+=("$dir/parts/$k/results.json")
  done
  "$bathbench" merge "${parts[@]}" --out "$dir"
}

start=$(date +%s)
per_variant "${SUITE:-scenarios/suites/variants.json}" "$out"
per_variant scenarios/suites/variants_threads.json "$out/threads"
echo "variants: done in $(($(date +%s) - start)) s; report in $out/report.html," \
  "threads in $out/threads/table1_runtime.md" >&2
