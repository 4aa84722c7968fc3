#!/usr/bin/env bash
# Installs what semta needs on a Debian machine: the packages of DESIGN.md and
# the Python plot dependencies. Idempotent; prints nothing when all is present.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config git ccache
  ocl-icd-opencl-dev opencl-headers opencl-clhpp-headers pocl-opencl-icd clinfo
  libvkfft-dev libclfft-dev libfftw3-dev
  libeigen3-dev librandom123-dev libtomlplusplus-dev libcli11-dev
  libhdf5-dev nlohmann-json3-dev libcpp-httplib-dev libsqlite3-dev libjs-chart.js chromium
  libgtest-dev libgmock-dev libbenchmark-dev
  libopenmpi-dev openmpi-bin
  python3 python3-pip
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# Plot dependencies (scripts/plot.py): numpy, h5py, matplotlib.
python=$(command -v python3)
if ! "$python" -c "import numpy, h5py, matplotlib" >/dev/null 2>&1; then
  echo "setup: installing Python packages from scripts/requirements.txt"
  "$python" -m pip install -q -r scripts/requirements.txt 2>/dev/null ||
    "$python" -m pip install -q --break-system-packages -r scripts/requirements.txt
fi
