#!/usr/bin/env python3
"""Per target, no-simulation against the waveform level, from a campaign
directory with fidelity points "waveform" and "no_simulation" on a
several-target scene (scenarios/campaigns/targets_nosim_vs_waveform.toml):
the detection rate at SNR > 15 dB (mean over trials) and the measurement
RMSE of range and radial velocity (pooled over trials: sqrt of the
sample-weighted mean square), with the ratio no_simulation / waveform and
whether it is within 15%.

Usage: python3 scripts/targets_nosim_acceptance.py CAMPAIGN_DIR
Exit status 0 when every figure is within 15%, 1 otherwise.
"""
import csv
import math
import sys


def pooled(rows, prefix, q):
    n = sum(int(r[prefix + "_samples"]) for r in rows if r[prefix + "_samples"])
    if n == 0:
        return float("nan")
    s = sum(int(r[prefix + "_samples"]) * float(r[prefix + q]) ** 2 for r in rows
            if r[prefix + "_samples"] and int(r[prefix + "_samples"]) > 0)
    return math.sqrt(s / n)


def main():
    rows = list(csv.DictReader(open(sys.argv[1] + "/trials.csv")))
    by = {}
    for r in rows:
        by.setdefault(r["fidelity"], []).append(r)
    w, n = by["waveform"], by["no_simulation"]
    if sorted(r["trial"] for r in w) != sorted(r["trial"] for r in n):
        print("error: the two points are not the same trials", file=sys.stderr)
        return 2
    targets = sorted({c.split("_")[0] for c in rows[0] if c.startswith("t") and c.endswith("_detection_rate_high_snr")})
    ok = True
    print(f"{len(w)} paired trials")
    print(f"{'target':8} {'figure':28} {'waveform':>10} {'no_sim':>10} {'ratio':>7}  within 15%")
    for t in targets:
        figures = [("detection rate SNR > 15 dB",
                    sum(float(r[t + "_detection_rate_high_snr"]) for r in w) / len(w),
                    sum(float(r[t + "_detection_rate_high_snr"]) for r in n) / len(n)),
                   ("meas RMSE range (m)", pooled(w, t + "_meas", "_rmse_range_m"), pooled(n, t + "_meas", "_rmse_range_m")),
                   ("meas RMSE velocity (m/s)", pooled(w, t + "_meas", "_rmse_velocity_mps"),
                    pooled(n, t + "_meas", "_rmse_velocity_mps"))]
        for name, a, b in figures:
            ratio = b / a if a > 0 else float("nan")
            within = abs(ratio - 1) <= 0.15
            ok = ok and within
            print(f"{t:8} {name:28} {a:10.4g} {b:10.4g} {ratio:7.3f}  {'yes' if within else 'NO'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
