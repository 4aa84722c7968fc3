#!/usr/bin/env bash
# The two commands of the README from a fresh clone, timed: scripts/run.sh
# (build the program, run the default scene) and then scripts/test.sh (build
# the tests and benchmarks, run the suite), with ccache off (CCACHE_DISABLE=1)
# and the Debian packages already installed, as bench/README.md ("Build and
# first run") reports them. Prints wall and CPU seconds per command and the
# 1-minute load average before each (2 cores: above 2 the machine was shared).
# Usage: bench/build_time.sh [REPO]   (default: this checkout; its HEAD is cloned)
set -euo pipefail
repo=$(cd "${1:-$(dirname "$0")/..}" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
git clone -q "$repo" "$work/semta"
cd "$work/semta"
export CCACHE_DISABLE=1 SEMTA_CACHE_DIR="$work/cache" POCL_CACHE_DIR="$work/pocl-cache"
timed() {  # name, command...
  local name=$1; shift
  local load
  load=$(cut -d' ' -f1 /proc/loadavg)
  /usr/bin/time -f "$name: wall %e s, user %U s, sys %S s, load before $load, exit %x" -o "$work/$name.time" "$@" \
    > "$work/$name.log" 2>&1 || true
  cat "$work/$name.time"
}
echo "build_time: $(git log -1 --format='%h %s' | cut -c1-72), $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
timed run.sh scripts/run.sh
timed test.sh scripts/test.sh
grep -E '^(real|user)|tests passed|tests failed' "$work/test.sh.log" || true
