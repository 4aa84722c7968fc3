#!/usr/bin/env bash
# The test command: installs what is missing, builds the release preset and
# runs the whole test suite (ctest labels unit, kernel, system, stability,
# python) on the OpenCL device PoCL gives this machine. Usage: scripts/test.sh [ctest args]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh test
scripts/build.sh release
ctest --preset release "$@"
