#!/usr/bin/env bash
# Install the Debian packages leapflap needs. Idempotent: packages already
# present are skipped, so running it twice costs one dpkg query.
# Usage: scripts/install-deps.sh [--with-browser]
#   --with-browser  also install Chromium (for the report's browser test)
set -euo pipefail

pkgs=(
  build-essential cmake pkg-config git
  libsundials-dev libgsl-dev libinih-dev libcjson-dev libnlopt-dev zlib1g-dev
  libplplot-dev plplot-driver-cairo
  libopenmpi-dev openmpi-bin
  libmujoco-dev
  clang libclang-rt-14-dev libomp-dev clang-format
  python3 python3-numpy
)
if [ "${1:-}" = "--with-browser" ] || [ "${LEAPFLAP_WITH_BROWSER:-0}" = 1 ]; then
  pkgs+=(chromium)
fi

missing=()
for p in "${pkgs[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#pkgs[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
