#!/usr/bin/env python3
"""Detection agreement of a fixed-point run with a float run of the same scene.

Usage: bench/fixed_point_agreement.py FLOAT_RUN_DIR FIXED_RUN_DIR

Both runs must see the same inputs frame by frame: the same seed and
steering = "truth" (the beam does not depend on either chain's tracks), and a
fixed int_type (the frame's integration does not depend on the tracks). For
each (unit, frame) with truth snr_db >= 15 dB where the float chain has an
on-target measurement (within 3 range bins and 2 Doppler bins of the truth,
the definition of metrics.json), it counts whether the fixed-point chain has
one too; and it gives both chains' false measurements per 100 frames.
The issue's bound: >= 99% found, false measurements within a factor of 2.
"""
import csv
import math
import sys
import tomllib
from collections import defaultdict

C = 299792458.0


def load(run):
    with open(f"{run}/scenario.toml", "rb") as f:
        scene = tomllib.load(f)
    r = scene["radar"]
    range_bin = C / (2 * r["f_s"])
    velocity_bin = (C / r["f_c"]) * r["prf"] / (2 * r["n_p"])
    truth = {}
    with open(f"{run}/truth.csv") as f:
        for row in csv.DictReader(f):
            truth[(int(row["unit"]), int(row["frame"]))] = row
    dets = defaultdict(list)
    with open(f"{run}/detections.csv") as f:
        for row in csv.DictReader(f):
            dets[(int(row["unit"]), int(row["frame"]))].append(row)
    return range_bin, velocity_bin, r["n_p"], truth, dets


def classify(range_bin, velocity_bin, n_p, truth, dets):
    on, false = set(), 0
    span = n_p * velocity_bin
    for key, rows in dets.items():
        t = truth[key]
        for d in rows:
            dr = float(d["range_m"]) - float(t["range_m"])
            dv = float(d["radial_velocity_mps"]) - float(t["radial_velocity_mps"])
            dv -= span * round(dv / span)  # Doppler ambiguity
            if abs(dr) <= 3 * range_bin and abs(dv) <= 2 * velocity_bin:
                on.add(key)
            else:
                false += 1
    return on, false


def main():
    float_run, fixed_run = sys.argv[1], sys.argv[2]
    fl = load(float_run)
    fx = load(fixed_run)
    truth = fl[3]
    assert set(truth) == set(fx[3]), "the runs have different frames"
    on_fl, false_fl = classify(*fl)
    on_fx, false_fx = classify(*fx)
    high = {k for k, t in truth.items() if float(t["snr_db"]) >= 15}
    base = on_fl & high
    found = base & on_fx
    frames = len(truth)
    print(f"frames (all units): {frames}, with truth SNR >= 15 dB: {len(high)}")
    print(f"float on-target at SNR >= 15 dB: {len(base)}; also found by fixed point: {len(found)} "
          f"({100.0 * len(found) / max(len(base), 1):.2f}%)")
    print(f"fixed point on-target at SNR >= 15 dB that the float chain missed: {len((on_fx & high) - on_fl)}")
    print(f"false measurements per 100 frames: float {100.0 * false_fl / frames:.2f}, "
          f"fixed point {100.0 * false_fx / frames:.2f}")
    ok = len(found) >= 0.99 * len(base) and (false_fx <= 2 * max(false_fl, 1))
    print("bound (>= 99% found, false within 2x):", "holds" if ok else "does not hold")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
