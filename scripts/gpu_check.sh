#!/usr/bin/env bash
# The checks to run once on a machine with an OpenCL GPU:
#   1. finds an OpenCL GPU through `semta devices` (the NVIDIA ICD where the
#      driver ships it: platform "NVIDIA CUDA"; any other GPU otherwise),
#   2. runs the kernel tests on it (SEMTA_TEST_DEVICE),
#   3. runs the FFT and chain benchmarks on it with VkFFT (SEMTA_BENCH_DEVICE),
#      and each kernel family's time with the default and the tuned work-group
#      sizes (BM_KernelFamiliesPerFrame),
#   4. prints the real-time factor of the default run (per unit: simulated
#      time / the unit's wall time, from metrics.json) and of a campaign of
#      single-unit trials (trials x simulated time / campaign wall time),
#      unbatched and batched (--batch B; their trials.csv must agree), and
#      BM_CampaignBatch; between them `semta tune` on the GPU and the default
#      run again with the tuned sizes (its detections and tracks must equal the
#      untuned run's), and `semta bench` on the GPU with those sizes (its
#      JSON report and roofline figure under $GPU_CHECK_OUT/bench).
# Usage: scripts/gpu_check.sh [BUILD_DIR]   (default build/release; build it first)
#   GPU_CHECK_DEVICE=I   use device I of `semta devices` whatever its type (tests the script on PoCL)
#   GPU_CHECK_TRIALS=N   campaign trials (default 16)
#   GPU_CHECK_BATCH=B    the batched campaign's --batch (default 8), checked against --batch 1
#   GPU_CHECK_COMPARE=D  a `semta bench` report drawn beside the GPU's in its roofline
# Output: a summary on stdout, the logs under $GPU_CHECK_OUT (default a fresh /tmp dir).
# Exit status: 0 every check passed; 1 a test, benchmark or run failed;
#              2 the build (semta, semta_tests, semta_bench) is missing;
#              3 no OpenCL GPU was found (nothing was run: the CPU figures are
#                bench/README.md's).
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
for b in semta semta_tests semta_bench; do
  if [ ! -x "$build/$b" ]; then
    echo "gpu_check: $build/$b missing: run scripts/build.sh release first" >&2
    exit 2
  fi
done
out=${GPU_CHECK_OUT:-$(mktemp -d /tmp/semta-gpu-check.XXXXXX)}
mkdir -p "$out"

# `semta devices` prints "[i] NAME" then indented "platform", "type" lines.
devices=$("$build/semta" devices 2>&1) || { echo "gpu_check: semta devices failed: $devices" >&2; exit 1; }
pick=$(awk '
  /^\[[0-9]+\]/ { idx = substr($1, 2, length($1) - 2); name = $0; sub(/^\[[0-9]+\] /, "", name); sub(/ +\(default\)$/, "", name) }
  /^ +platform/ { plat = $0; sub(/^ +platform +/, "", plat) }
  /^ +type/ && $2 == "GPU" {
    if (plat ~ /NVIDIA/ && nv == "") nv = idx "\t" name "\t" plat
    if (any == "") any = idx "\t" name "\t" plat
  }
  /^ +type/ && forced != "" && idx == forced { chosen = idx "\t" name "\t" plat }
  END { if (forced != "") print chosen; else if (nv != "") print nv; else if (any != "") print any }' \
  forced="${GPU_CHECK_DEVICE:-}" <<<"$devices")
if [ -z "$pick" ]; then
  echo "gpu_check: no OpenCL GPU found; the OpenCL devices here are:"
  grep -E '^\[|platform|type' <<<"$devices" | sed 's/^/  /'
  echo "gpu_check: nothing run (exit 3). On a GPU machine install the vendor's ICD (NVIDIA: the driver's libnvidia-compute + ocl-icd) and rerun."
  exit 3
fi
IFS=$'\t' read -r index name platform <<<"$pick"
echo "gpu_check: device [$index] $name ($platform); logs in $out"
export SEMTA_TEST_DEVICE=$index SEMTA_BENCH_DEVICE=$index
status=0

echo "== kernel tests on the GPU"
if "$build/semta_tests" --gtest_filter='Kernel*' >"$out/kernel_tests.log" 2>&1; then
  echo "   passed ($(grep -c '^\[       OK' "$out/kernel_tests.log") tests)"
else
  echo "   FAILED: $(grep '^\[  FAILED' "$out/kernel_tests.log" | head -5 | tr '\n' ' ')"
  status=1
fi

echo "== benchmarks (FFT per CPI by backend, the chain per CPI)"
if "$build/semta_bench" --benchmark_filter='BM_FftCpi/|BM_FftCpiDefault|BM_CpiReceiveToDetections|BM_KernelFamiliesPerFrame' \
  --benchmark_min_time=0.2 >"$out/bench.log" 2>&1; then
  grep -E '^BM_' "$out/bench.log" | sed 's/^/   /'
else
  echo "   FAILED (see $out/bench.log)"
  status=1
fi

# Real-time factor of a run: simulated time / wall time per unit (metrics.json).
rtf() {
  python3 - "$1" <<'EOF'
import json, sys
m = json.load(open(sys.argv[1]))
f = [u["real_time_factor"] for u in m["units"]]
print(f"wall {m['wall_s']:.2f} s, real-time factor per unit " + ", ".join(f"{x:.1f}x" for x in f) +
      f" (fft {m['fft_backend']})")
EOF
}
echo "== default run on the GPU, VkFFT"
# Its own empty cache: untuned whatever `semta tune` left in the user's cache.
if SEMTA_CACHE_DIR="$out/untuned_cache" "$build/semta" run --device "$index" --fft vkfft --out "$out/run" \
  --set simulation.timestampfile=false >"$out/run.log" 2>&1; then
  echo "   $(rtf "$out/run/semta/metrics.json")"
else
  echo "   FAILED: $(tail -1 "$out/run.log")"
  status=1
fi

echo "== semta tune on the GPU (work-group sizes per kernel), then the default run with the tuned sizes"
# A cache of its own, so the check neither reads nor changes the user's tuning.
tuned_cache="$out/tuned_cache"
if SEMTA_CACHE_DIR="$tuned_cache" "$build/semta" tune --device "$index" >"$out/tune.log" 2>&1 &&
  SEMTA_CACHE_DIR="$tuned_cache" "$build/semta" run --device "$index" --fft vkfft --out "$out/run_tuned" \
    --set simulation.timestampfile=false >"$out/run_tuned.log" 2>&1; then
  sed -n '/^per family/,/^kernels measured/p' "$out/tune.log" | sed 's/^/   /'
  echo "   tuned: $(rtf "$out/run_tuned/semta/metrics.json")"
  # VkFFT does not measure its plans, so the tuned run must repeat the untuned one exactly.
  if cmp -s "$out/run/semta/detections.csv" "$out/run_tuned/semta/detections.csv" &&
    cmp -s "$out/run/semta/tracks.csv" "$out/run_tuned/semta/tracks.csv"; then
    echo "   tuned detections.csv and tracks.csv identical to the untuned run's"
  else
    echo "   tuned run DIFFERS from the untuned run"
    status=1
  fi
else
  echo "   FAILED: $(tail -1 "$out/tune.log") $(tail -1 "$out/run_tuned.log" 2>/dev/null)"
  status=1
fi

echo "== semta bench on the GPU (per kernel: time, bytes, operations against the measured ceilings; tuned sizes)"
# The tuned cache of the step above, so the report uses (and says so) the tuned
# sizes; GPU_CHECK_COMPARE=DIR draws another report (e.g. the CPU's) beside it.
compare=()
[ -n "${GPU_CHECK_COMPARE:-}" ] && compare=(--compare "$GPU_CHECK_COMPARE")
if SEMTA_CACHE_DIR="$tuned_cache" "$build/semta" bench --device "$index" --fft vkfft --out "$out/bench" \
  "${compare[@]}" >"$out/bench_report.log" 2>&1; then
  sed -n '/^ceilings/,/^wrote/p' "$out/bench_report.log" | sed 's/^/   /'
  echo "   roofline: $out/bench/figures/benchRoofline.png"
else
  echo "   FAILED: $(tail -1 "$out/bench_report.log")"
  status=1
fi

trials=${GPU_CHECK_TRIALS:-16}
echo "== campaign: $trials single-unit trials of 2 s on the GPU, VkFFT"
cat >"$out/campaign.toml" <<EOF
[campaign]
name = "gpu_check"
scene = "default"
trials = $trials
seed = 1
fft = "vkfft"
device = "$index"
set = ["multi.num_receivers=1", "multi.simulation_time=2.0"]
EOF
batch=${GPU_CHECK_BATCH:-8}
for b in 1 "$batch"; do
  start=$(date +%s.%N)
  if "$build/semta" campaign "$out/campaign.toml" --out "$out/campaign_b$b" --jobs 1 --batch "$b" >"$out/campaign_b$b.log" 2>&1; then
    end=$(date +%s.%N)
    python3 -c "w = $end - $start; print(f'   --batch $b: wall {w:.2f} s, real-time factor {$trials * 2.0 / w:.1f}x ($trials trials x 2 s simulated / wall)')"
  else
    echo "   --batch $b FAILED: $(tail -1 "$out/campaign_b$b.log")"
    status=1
  fi
done
# Batched and unbatched trials.csv: the same but for the measured-time columns.
if ! python3 - "$out/campaign_b1/trials.csv" "$out/campaign_b$batch/trials.csv" <<'PY'
import csv, sys
def rows(p):
    t = list(csv.reader(open(p)))
    keep = [i for i, c in enumerate(t[0]) if not (c.startswith("wall_") or c.startswith("time_") or c == "wall_s")]
    return [[r[i] for i in keep] for r in t]
a, b = rows(sys.argv[1]), rows(sys.argv[2])
print("   batched trials.csv", "identical to unbatched (times aside)" if a == b else "DIFFERS from unbatched")
sys.exit(0 if a == b else 1)
PY
then status=1; fi
echo "== BM_CampaignBatch (B = 1..16, per-trial wall and process CPU) on the GPU"
if ! SEMTA_BENCH_DEVICE="$index" SEMTA_BENCH_FFT=vkfft "$build/semta_bench" --benchmark_filter='BM_CampaignBatch' >"$out/batch_bench.log" 2>&1; then
  echo "   FAILED: $(tail -1 "$out/batch_bench.log")"
  status=1
else
  grep BM_CampaignBatch "$out/batch_bench.log" | sed 's/^/   /'
fi
echo "gpu_check: exit $status"
exit $status
