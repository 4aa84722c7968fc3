#!/usr/bin/env bash
# Time to the first frame (metrics.json setup_s) of `semta run`, for the
# cases of bench/README.md ("First run"), each next to its baseline in the same invocation:
#   cold      fresh SEMTA_CACHE_DIR and POCL_CACHE_DIR (a fresh machine right
#             after the build), the default scene
#   new shape warm kernel cache, a scene whose FFT shapes were never seen
#             (n_p = 48), with the default choice (FFTW on a CPU device,
#             not measured) and, as the baseline, --fft auto (the
#             measurement every new shape used to wait for)
# Usage: bench/first_run.sh [path/to/semta]   (short runs: 0.2 s simulated)
set -euo pipefail
semta=${1:-build/release/semta}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
short="--set multi.simulation_time=0.2 --set simulation.timestampfile=false"
field() { python3 -c "import json,sys; m=json.load(open(sys.argv[1])); print(m$2)" "$1/metrics.json"; }
run() {  # name, env..., -- args...
  local name=$1; shift
  local t0 t1
  t0=$(date +%s.%N)
  env "$@" $short --set simulation.filename="$name" --out "$work/runs" >/dev/null 2>&1
  t1=$(date +%s.%N)
  printf '%-34s setup_s %6.2f  command %6.2f s  programs built %s  FFT %s (%s)\n' "$name" \
    "$(field "$work/runs/$name" "['setup_s']")" "$(echo "$t1 - $t0" | bc)" \
    "$(field "$work/runs/$name" "['setup']['programs_built']")" \
    "$(field "$work/runs/$name" "['fft_backend']")" "$(field "$work/runs/$name" "['fft_backend_choice']")"
}
cache="SEMTA_CACHE_DIR=$work/semta-cache POCL_CACHE_DIR=$work/pocl-cache"
run cold-default $cache "$semta" run
run warm-default $cache "$semta" run
run new-shape-n_p48-default $cache "$semta" run --set radar.n_p=48
run new-shape-n_p96-fft-auto-baseline $cache "$semta" run --set radar.n_p=96 --fft auto
