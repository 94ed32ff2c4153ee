#!/usr/bin/env bash
# Installs those of the named Debian packages that are missing (apt-get update first, only then),
# with sudo unless root. scripts/setup.sh and scripts/slurm/test.sh call it.
#   scripts/install_missing.sh WHO PACKAGE...    (WHO prefixes the message: "setup", ...)
set -euo pipefail
who=$1
shift
missing=()
for p in "$@"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
((${#missing[@]})) || exit 0
echo "$who: installing ${missing[*]}" >&2
sudo_cmd=()
[[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
"${sudo_cmd[@]}" apt-get update
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
