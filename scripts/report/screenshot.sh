#!/usr/bin/env bash
# Screenshot of a report page in headless Chromium, to look at it as a person would.
#   scripts/report/screenshot.sh out/paper/report.html /tmp/report.png [HEIGHT_PX]
# Needs Debian's `chromium` (apt-get install -y chromium); not a build or test dependency.
set -euo pipefail
if [[ $# -lt 2 ]]; then
  echo "usage: $0 REPORT.html OUT.png [HEIGHT_PX]" >&2
  exit 2
fi
page=$(realpath "$1")
out=$2
height=${3:-3000}
command -v chromium >/dev/null || { echo "error: chromium not installed (apt-get install -y chromium)" >&2; exit 2; }
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
# No network at all: the page must not need it.
chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --user-data-dir="$profile" --screenshot="$out" --window-size=1400,"$height" \
  "file://$page" 2>/dev/null
echo "$out"
