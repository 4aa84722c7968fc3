#!/usr/bin/env bash
# Installs what semta needs on a Debian machine. Idempotent; prints nothing
# when all is present. Usage: scripts/setup.sh [run|test]
#   run   what `semta run` needs: the compiler, OpenCL (ICD + PoCL), the FFT
#         libraries, the header libraries and what the server and recordings link
#   test  (default) also the test and benchmark frameworks, OpenMPI, the browser
#         the dashboard test drives, and the Python packages of the figures, of
#         the Python package's build and tests, and of the peer tests
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-test}
case "$what" in run|test) ;; *) echo "setup: expected 'run' or 'test', got '$what'" >&2; exit 2 ;; esac

packages=(
  build-essential cmake ninja-build pkg-config git ccache
  ocl-icd-opencl-dev opencl-headers opencl-clhpp-headers pocl-opencl-icd
  libvkfft-dev libclfft-dev libfftw3-dev
  libeigen3-dev librandom123-dev libtomlplusplus-dev libcli11-dev
  libhdf5-dev nlohmann-json3-dev libcpp-httplib-dev libsqlite3-dev libssl-dev libjs-chart.js
  python3
)
if [ "$what" = test ]; then
  packages+=(
    clinfo chromium
    libgtest-dev libgmock-dev libbenchmark-dev
    libopenmpi-dev openmpi-bin
    python3-pip python3-dev
  )
fi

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

# The figures (semta plot, save_figs) and the SigMF peer test need numpy, h5py,
# matplotlib and sigmf; the tracking peer tests scipy (linear_sum_assignment)
# and stonesoup (GOSPA, OSPA, SIAP, JPDA); the Python package (ctest label
# python) nanobind and scikit-build-core to build, pandas, pytest,
# nbclient/nbformat/ipykernel (the notebook of docs/examples). A plain
# `semta run` needs none of them.
if [ "$what" = test ]; then
  python=$(command -v python3)
  if ! "$python" -c "import numpy, h5py, matplotlib, sigmf, scipy, stonesoup, nanobind, scikit_build_core, pandas, pytest, nbclient, nbformat, ipykernel" >/dev/null 2>&1; then
    echo "setup: installing Python packages from scripts/requirements.txt"
    "$python" -m pip install -q -r scripts/requirements.txt 2>/dev/null ||
      "$python" -m pip install -q --break-system-packages -r scripts/requirements.txt
  fi
fi
