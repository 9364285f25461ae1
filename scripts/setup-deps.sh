#!/usr/bin/env bash
# Installs the Debian 12 packages far_polar needs, only those missing.
# Runs `apt-get update` once, and only when something has to be installed.
set -euo pipefail

PACKAGES=(
    cmake g++ make pkg-config python3
    libosd-dev libopenmesh-dev libglfw3-dev libosmesa6-dev libgl-dev libegl-dev
    libgtest-dev libbenchmark-dev libpng-dev
    xvfb xauth
    clang libclang-rt-14-dev
)
# Extra packages named by a component (one per line, # comments), if present.
for extra in "$(dirname "$0")"/deps-*.txt; do
    [ -f "$extra" ] || continue
    while read -r pkg; do
        pkg="${pkg%%#*}"
        pkg="$(echo "$pkg" | xargs)"
        [ -n "$pkg" ] && PACKAGES+=("$pkg")
    done <"$extra"
done

missing=()
for pkg in "${PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$pkg")
    fi
done
if [ ${#missing[@]} -eq 0 ]; then
    echo "setup-deps: all ${#PACKAGES[@]} Debian packages present"
    exit 0
fi
echo "setup-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -q
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
