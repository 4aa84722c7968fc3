#!/usr/bin/env bash
# The throughput figures, each beside its baseline in the same sitting:
#   - the default run (3 units): wall, process CPU / wall (how many of the
#     cores it kept busy), device seconds per kernel (metrics.json), against
#     the FFTW floor of its CPIs (cpis x BM_FftCpiFftwHost, measured just
#     before and just after the run; the mean of the two);
#   - BM_FrameFromSceneToDetections: one frame's wall and its real-time ratio;
#   - BM_NoiseStageVsPlainFill: the receiver-noise stage against plain
#     Philox + Box-Muller fills of the same cube (bench/noise_bench.cpp);
#   - the receiver noise's rate in the run: 2 n_p n_s complex normals per CPI
#     over beamform_factorised's device seconds.
# Usage: bench/throughput_figures.sh [BUILD_DIR] [SEMTA_PROGRAM]
#   (defaults build/release and BUILD_DIR/semta; SEMTA_CACHE_DIR as for any run)
set -euo pipefail
build=${1:-build/release}
semta=${2:-$build/semta}
B=$build/semta_bench
out=$(mktemp -d /tmp/semta-throughput.XXXXXX)
floor() { "$B" --benchmark_filter='^BM_FftCpiFftwHost/' --benchmark_repetitions=5 --benchmark_min_time=0.2 \
  --benchmark_report_aggregates_only=true --benchmark_format=json 2>/dev/null; }
floor >"$out/floor_before.json"
/usr/bin/time -f '%e %U %S' -o "$out/time.txt" "$semta" run --out "$out/run" --set simulation.timestampfile=false \
  >"$out/run.log" 2>&1
floor >"$out/floor_after.json"
"$B" --benchmark_filter='^BM_FrameFromSceneToDetections/|^BM_NoiseStageVsPlainFill/' --benchmark_repetitions=3 \
  --benchmark_report_aggregates_only=true --benchmark_format=json >"$out/frame.json" 2>/dev/null
python3 - "$out" <<'PY'
import json, sys
d = sys.argv[1]
def median(path, name):
    for b in json.load(open(f"{d}/{path}"))["benchmarks"]:
        if b.get("aggregate_name") == "median" and b["run_name"].startswith(name + "/"):
            return b
    raise SystemExit(f"{name}: not in {path}")
unit = {"ms": 1e-3, "us": 1e-6, "ns": 1e-9}
def seconds(b): return b["real_time"] * unit[b["time_unit"]]
fl = [seconds(median(p, "BM_FftCpiFftwHost")) for p in ("floor_before.json", "floor_after.json")]
m = json.load(open(f"{d}/run/semta/metrics.json"))
wall, user, sys_ = map(float, open(f"{d}/time.txt").read().split())
cpis = m["cpis"]
floor_s = cpis * sum(fl) / 2
r = m["radar"]
print(f"default run: {cpis} CPIs, wall {wall:.2f} s (metrics.json wall_s {m['wall_s']:.2f} s), "
      f"CPU {user + sys_:.2f} s = {(user + sys_) / wall:.2f} cores busy")
print(f"FFTW floor: BM_FftCpiFftwHost {fl[0] * 1e3:.3f} / {fl[1] * 1e3:.3f} ms per CPI (before / after) "
      f"-> {floor_s:.2f} s; run wall / floor = {wall / floor_s:.2f}x")
dev = m["stages_s"]["device"]
print("device seconds: " + ", ".join(f"{k} {v:.2f}" for k, v in sorted(dev.items(), key=lambda kv: -kv[1])))
import tomllib
n_p = tomllib.load(open(f"{d}/run/semta/scenario.toml", "rb"))["radar"]["n_p"]
normals = cpis * 2 * n_p * r["samples_per_pri"]
bf = dev.get("beamform_factorised", 0)
if bf:
    print(f"receiver noise in the run: {normals / bf * 1e-6:.0f} M complex normals/s of beamform_factorised device time")
f = median("frame.json", "BM_FrameFromSceneToDetections")
print(f"BM_FrameFromSceneToDetections: {seconds(f) * 1e3:.2f} ms per frame, "
      f"{f['realtime_ratio']:.2f}x real time (radar time of its 4 CPIs over the frame's wall)")
for arg in ("0", "1"):
    try:
        n = median("frame.json", f"BM_NoiseStageVsPlainFill/{arg}")
    except SystemExit:
        continue
    print(f"BM_NoiseStageVsPlainFill/{arg} ({n.get('label', '')}): stage {n['stage_ms']:.3f} ms, plain fill "
          f"{n['fill_v16_ms']:.3f} ms (16-lane) / {n['fill_scalar_ms']:.3f} ms (scalar) per CPI; "
          f"stage at {n['stage_vs_fill'] * 100:.0f}% of the 16-lane fill's rate; "
          f"{n['stage_Mnormals_per_s']:.0f} / {n['fill_v16_Mnormals_per_s']:.0f} / {n['fill_scalar_Mnormals_per_s']:.0f} M normals/s")
print(f"logs and outputs: {d}")
PY
