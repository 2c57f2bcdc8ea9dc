#!/usr/bin/env bash
# Installs the Debian packages named as arguments that are not installed yet.
# Runs apt-get as root, or through sudo; does nothing when everything is present.
# NO_RECOMMENDS=1 leaves out the packages Debian only recommends.
set -euo pipefail
missing=()
for pkg in "$@"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "installing missing Debian packages: ${missing[*]}"
if [ "$(id -u)" -eq 0 ]; then
  sudo=()
elif command -v sudo >/dev/null 2>&1; then
  sudo=(sudo)
else
  echo "error: missing packages ${missing[*]} and not root (no sudo); install them and retry" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
# NO_RECOMMENDS=1: only what the packages depend on (the Makefile's TEST_PACKAGES).
recommends=()
[ "${NO_RECOMMENDS:-0}" = 1 ] && recommends=(--no-install-recommends)
"${sudo[@]}" apt-get install -y -qq "${recommends[@]}" "${missing[@]}"
