#!/usr/bin/env bash
# Installs every Debian package the volohm stack needs. Does nothing when all are present.
# Uses sudo when not root. Safe to run repeatedly.
set -euo pipefail

PACKAGES=(
  build-essential cmake git ccache pkg-config clang libclang-rt-14-dev
  libompl-dev libfcl-dev liboctomap-dev libceres-dev libeigen3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libyaml-cpp-dev nlohmann-json3-dev
  libboost-math-dev libboost-serialization-dev libboost-filesystem-dev
  libboost-system-dev libode-dev
  zlib1g-dev libpng-dev gnuplot-nox
  python3-dev pybind11-dev python3-numpy python3-pytest
  python3-cloudpickle python3-typing-extensions
  chromium
)

missing=()
for pkg in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$pkg")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO="sudo"
fi

echo "install_deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
