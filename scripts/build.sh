#!/usr/bin/env bash
# Configures and builds a preset (default: release), all its targets or the
# ones named. Usage: scripts/build.sh [preset] [target...]
# Configuring again each time is cheap and picks up packages that
# scripts/setup.sh installed since (the tests' frameworks come with `setup.sh test`).
# Progress lines are dropped; compiler messages and errors are shown.
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
shift || true
targets=()
for t in "$@"; do targets+=(--target "$t"); done
if ! log=$(cmake --preset "$preset" 2>&1); then
  printf '%s\n' "$log" >&2
  exit 1
fi
cmake --build --preset "$preset" "${targets[@]}" -- -j"$(nproc)" |
  { grep -vE '^\[[0-9]+/[0-9]+\] (Building|Linking|Embedding|Generating|Re-checking|Re-running)' || true; }
