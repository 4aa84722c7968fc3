#!/usr/bin/env python3
"""The no-simulation acceptance table (docs/no-simulation.md) from a campaign directory with fidelity points
"waveform" and "no_simulation" (scenarios/campaigns/nosim_vs_waveform.toml):
per unit and multistatic, the track RMSE (pooled over trials: sqrt of the
sample-weighted mean square), continuity (mean over trials, percent) and false
measurements per 100 frames (mean over trials), with the bounds
RMSE within 15%, continuity within 3 points, false rate within a factor 2.

Usage: python3 scripts/nosim_acceptance.py CAMPAIGN_DIR [NOSIM_DIR]
(NOSIM_DIR: the no_simulation rows from another campaign with the same seed
and trials, e.g. after new curves; the waveform rows stay from CAMPAIGN_DIR.)

The waveform side does not change with the no-simulation model, so run it
once and keep its trials.csv, then rerun only the no-simulation side:
  semta campaign scenarios/campaigns/nosim_vs_waveform.toml --out W   (once; both points)
  semta campaign scenarios/campaigns/nosim_vs_waveform_nosim_only.toml --out N
  python3 scripts/nosim_acceptance.py W N
CAMPAIGN_DIR needs only its waveform rows then. Trials are paired by their
trial number (common random numbers); the multistatic NEES (4 state
components) is shown for information, the mean over trials.
"""
import csv
import math
import sys


def main():
    rows = list(csv.DictReader(open(sys.argv[1] + "/trials.csv")))
    by = {}
    for r in rows:
        by.setdefault(r["fidelity"], []).append(r)
    w = by["waveform"]
    if len(sys.argv) > 2:
        n = [r for r in csv.DictReader(open(sys.argv[2] + "/trials.csv")) if r["fidelity"] == "no_simulation"]
    else:
        n = by["no_simulation"]
    if sorted(r["trial"] for r in w) != sorted(r["trial"] for r in n) or {r["seed"] for r in w} != {r["seed"] for r in n}:
        print("error: the waveform and no_simulation rows are not the same trials of the same seed", file=sys.stderr)
        return 2
    units = sorted({c.split("_")[0] for c in rows[0] if c.startswith("u") and c.endswith("_continuity")})

    def pooled(rs, prefix):
        s = k = 0.0
        for r in rs:
            if r.get(prefix + "_rmse_position_m"):
                m = float(r[prefix + "_samples"])
                s += m * float(r[prefix + "_rmse_position_m"]) ** 2
                k += m
        return math.sqrt(s / k) if k else float("nan")

    def mean(rs, col, scale=1.0):
        v = [float(r[col]) * scale for r in rs if r.get(col)]
        return sum(v) / len(v) if v else float("nan")

    print(f"trials: waveform {len(w)}, no_simulation {len(n)}")
    print("| quantity | waveform | no_simulation | bound | holds |")
    print("|---|---|---|---|---|")
    ok = True
    for u in units + ["multi"]:
        a, b = pooled(w, u + "_track"), pooled(n, u + "_track")
        h = abs(b - a) <= 0.15 * a
        ok &= h
        print(f"| {u} track RMSE position (m) | {a:.2f} | {b:.2f} | within 15% ({100 * (b - a) / a:+.1f}%) | {'yes' if h else 'NO'} |")
        a, b = mean(w, u + "_continuity", 100), mean(n, u + "_continuity", 100)
        h = abs(b - a) <= 3
        ok &= h
        print(f"| {u} continuity (%) | {a:.1f} | {b:.1f} | within 3 points ({b - a:+.1f}) | {'yes' if h else 'NO'} |")
        if u != "multi":
            a, b = mean(w, u + "_false_per_100_frames"), mean(n, u + "_false_per_100_frames")
            h = (a == 0 and b == 0) or (a > 0 and b > 0 and 0.5 <= b / a <= 2)
            ok &= h
            ratio = f"x{b / a:.2f}" if a > 0 else "-"
            print(f"| {u} false per 100 frames | {a:.3f} | {b:.3f} | factor 2 ({ratio}) | {'yes' if h else 'NO'} |")
    for col in ("multi_track_nees_state", "multi_fused_nees_state"):
        a, b = mean(w, col), mean(n, col)
        print(f"| {col} (mean over trials; 4 when consistent) | {a:.2f} | {b:.2f} | (information) | |")
    tw, tn = mean(w, "wall_s"), mean(n, "wall_s")
    print(f"| wall s per trial (mean) | {tw:.3f} | {tn:.5f} | | x{tw / tn:.0f} |")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
