#!/usr/bin/env python3
"""Detection agreement of a fixed-point run with a float run of the same scene.

Usage: bench/fixed_point_agreement.py FLOAT_RUN_DIR FIXED_RUN_DIR

Both runs must see the same inputs frame by frame: the same seed and
steering = "truth" (the beam does not depend on either chain's tracks), and a
fixed int_type (the frame's integration does not depend on the tracks). For
each (unit, frame) with truth snr_db at or above metrics.json's high_snr_db
where the float chain has an on-target measurement (within
measurement_range_bins and measurement_doppler_bins of the truth, as
metrics.json defines them), it counts whether the fixed-point chain has one
too; and it gives both chains' false measurements per 100 frames. The bins
are metrics.json's `radar` block (the run's derived radar).
The bound: >= 99% found, false measurements within a factor of 2.
"""
import csv
import json
import sys
from collections import defaultdict


def load(run):
    with open(f"{run}/metrics.json") as f:
        metrics = json.load(f)
    r = metrics["radar"]
    window = metrics["units"][0]["errors"]["definitions"]
    bins = (r["range_bin_m"], r["velocity_bin_mps"], 2 * r["unambiguous_velocity_mps"],
            window["measurement_range_bins"], window["measurement_doppler_bins"])
    truth = {}
    with open(f"{run}/truth.csv") as f:
        for row in csv.DictReader(f):
            truth[(int(row["unit"]), int(row["frame"]))] = row
    dets = defaultdict(list)
    with open(f"{run}/detections.csv") as f:
        for row in csv.DictReader(f):
            dets[(int(row["unit"]), int(row["frame"]))].append(row)
    return bins, truth, dets, window["high_snr_db"]


def classify(bins, truth, dets, _high_snr_db):
    range_bin, velocity_bin, span, range_bins, doppler_bins = bins
    on, false = set(), 0
    for key, rows in dets.items():
        t = truth[key]
        for d in rows:
            dr = float(d["range_m"]) - float(t["range_m"])
            dv = float(d["radial_velocity_mps"]) - float(t["radial_velocity_mps"])
            dv -= span * round(dv / span)  # Doppler ambiguity
            if abs(dr) <= range_bins * range_bin and abs(dv) <= doppler_bins * velocity_bin:
                on.add(key)
            else:
                false += 1
    return on, false


def main():
    float_run, fixed_run = sys.argv[1], sys.argv[2]
    fl = load(float_run)
    fx = load(fixed_run)
    truth, high_snr_db = fl[1], fl[3]
    assert set(truth) == set(fx[1]), "the runs have different frames"
    on_fl, false_fl = classify(*fl)
    on_fx, false_fx = classify(*fx)
    high = {k for k, t in truth.items() if float(t["snr_db"]) >= high_snr_db}
    base = on_fl & high
    found = base & on_fx
    frames = len(truth)
    print(f"frames (all units): {frames}, with truth SNR >= {high_snr_db:g} dB: {len(high)}")
    print(f"float on-target at SNR >= {high_snr_db:g} dB: {len(base)}; also found by fixed point: {len(found)} "
          f"({100.0 * len(found) / max(len(base), 1):.2f}%)")
    print(f"fixed point on-target at SNR >= {high_snr_db:g} dB that the float chain missed: {len((on_fx & high) - on_fl)}")
    print(f"false measurements per 100 frames: float {100.0 * false_fl / frames:.2f}, "
          f"fixed point {100.0 * false_fx / frames:.2f}")
    ok = len(found) >= 0.99 * len(base) and (false_fx <= 2 * max(false_fl, 1))
    print("bound (>= 99% found, false within 2x):", "holds" if ok else "does not hold")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
