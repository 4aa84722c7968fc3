#!/usr/bin/env bash
# The main job: installs what `semta run` needs, builds the semta program (not
# the tests or benchmarks), and runs `semta run` on the built-in default scene
# (extra arguments go to `semta run`).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh run
scripts/build.sh release semta_cli
exec build/release/semta run "$@"
