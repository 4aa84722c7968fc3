#!/usr/bin/env python3
"""Per-frame measurement errors against truth of one or more run directories
(truth.csv, detections.csv, metrics.json, run.h5 /frames: run with simulation.save_mat = true): the on-target
measurement of each frame (the window metrics.json defines, measurement_range_bins and measurement_doppler_bins;
the nearest when several), and per unit

  range error      mean, std, lag-k correlation of consecutive frames
  angle error      mean, std and lag-k correlation; mean and rms by steering
                   offset (angle - steer, beamwidths, signed) and by mode
  slope            least squares of the angle error on the signed offset:
                   what a monopulse slope or nonlinearity error leaves

so that the no-simulation draws can be compared with the waveform chain's
errors. The bins come from metrics.json's `radar` block (the run's derived
radar), never from the scene again.
Usage: python3 scripts/measurement_errors.py RUN_DIR [RUN_DIR...]
"""
import csv
import json
import math
import sys

import h5py
import numpy as np


def load(run):
    truth = {}
    for r in csv.DictReader(open(run + "/truth.csv")):
        truth[(int(r["unit"]), int(r["frame"]))] = r
    with h5py.File(run + "/run.h5", "r") as h:
        f = h["/frames"]
        steer = {(int(u), int(k)): (s, m.decode() if isinstance(m, bytes) else m)
                 for u, k, s, m in zip(f["unit"][:], f["frame"][:], f["steer_angle_deg"][:], f["mode"][:])}
    scen = open(run + "/scenario.toml").read()
    with open(run + "/metrics.json") as f:
        metrics = json.load(f)
    return truth, steer, list(csv.DictReader(open(run + "/detections.csv"))), scen, metrics


def key_value(text, section, key):
    sec = None
    for line in text.splitlines():
        line = line.strip()
        if line.startswith("["):
            sec = line.strip("[]")
        elif sec == section and line.split("=")[0].strip() == key:
            return line.split("=", 1)[1].split("#")[0].strip()
    return None


def lagcorr(x, frames, lag):
    d = dict(zip(frames, x))
    a = [(d[f], d[f + lag]) for f in frames if f + lag in d]
    if len(a) < 10:
        return float("nan")
    a = np.array(a)
    return float(np.corrcoef(a[:, 0], a[:, 1])[0, 1])


def block_factor(x, frames, n):
    """var(mean of n consecutive frames) * n / var(one frame): 1 for white errors, g_n of
    track/glint_correlation.hpp eq. 2 for an AR(1) sequence (blocks with all n frames present)."""
    d = dict(zip(frames, x))
    means = []
    for start in range(min(frames), max(frames) + 1, n):
        v = [d[f] for f in range(start, start + n) if f in d]
        if len(v) == n:
            means.append(sum(v) / n)
    if len(means) < 5:
        return float("nan")
    return float(np.var(means) * n / np.var(x))


def main():
    for run in sys.argv[1:]:
        truth, steer, dets, scen, metrics = load(run)
        bw_deg = float(key_value(scen, "radar", "beamwidth"))
        radar = metrics["radar"]
        range_bin = radar["range_bin_m"]
        v_bin = radar["velocity_bin_mps"]
        span = 2 * radar["unambiguous_velocity_mps"]  # the Doppler axis: +- unambiguous_velocity_mps
        window = metrics["units"][0]["errors"]["definitions"]
        range_bins, doppler_bins = window["measurement_range_bins"], window["measurement_doppler_bins"]
        best = {}
        false = []
        for m in dets:
            k = (int(m["unit"]), int(m["frame"]))
            t = truth[k]
            dr = float(m["range_m"]) - float(t["range_m"])
            dv = (float(m["radial_velocity_mps"]) - float(t["radial_velocity_mps"]) + span / 2) % span - span / 2
            if abs(dr) > range_bins * range_bin or abs(dv) > doppler_bins * v_bin:
                false.append((k, dr / range_bin, dv / v_bin, float(m["snr_db"]), float(t["snr_db"]), int(m["cells"])))
                continue
            d = abs(dr) / range_bin + abs(dv) / v_bin
            if k not in best or d < best[k][0]:
                best[k] = (d, m, dr, dv)
        print(f"== {run}")
        frames_total = len(truth)
        print(f" false measurements: {len(false)} in {frames_total} frames ({100 * len(false) / frames_total:.3f} per 100)")
        for k, r, v, snr_m, snr_t, cells in false:
            print(f"   unit {k[0]} frame {k[1]} mode {steer[k][1]}: {r:+.1f} range bins, {v:+.1f} Doppler bins from the "
                  f"target, SNR {snr_m:.1f} dB, {cells} cells; truth SNR {snr_t:.1f} dB")
        for unit in sorted({k[0] for k in best}):
            ks = sorted(k for k in best if k[0] == unit)
            frames = [k[1] for k in ks]
            dr = np.array([best[k][2] for k in ks])
            ang = [(k, best[k][1]["angle_deg"]) for k in ks]
            ang = [(k, float(a)) for k, a in ang if a not in ("nan", "")]
            af = [k[1] for k, _ in ang]
            da = np.array([a - float(truth[k]["angle_deg"]) for k, a in ang])
            off = np.array([(float(truth[k]["angle_deg"]) - steer[k][0]) / bw_deg for k, _ in ang])
            mode = [steer[k][1] for k, _ in ang]
            snr = np.array([float(best[k][1]["snr_db"]) for k, _ in ang])
            print(f" unit {unit}: {len(ks)} on-target frames; range err mean {dr.mean():+.3f} std {dr.std():.3f} m; "
                  f"lag 1/2/4/8 corr " + " ".join(f"{lagcorr(dr, frames, L):+.2f}" for L in (1, 2, 4, 8))
                  + "; block factor 4/8/16 " + " ".join(f"{block_factor(dr, frames, n):.2f}" for n in (4, 8, 16)))
            print(f"   angle err (deg) mean {da.mean():+.4f} std {da.std():.4f} (n {len(da)}); lag 1/2/4/8 corr "
                  + " ".join(f"{lagcorr(da, af, L):+.2f}" for L in (1, 2, 4, 8)) + f"; mean SNR {snr.mean():.1f} dB"
                  + "; block factor 4/8/16 " + " ".join(f"{block_factor(da, af, n):.2f}" for n in (4, 8, 16)))
            for md in sorted(set(mode)):
                sel = np.array([x == md for x in mode])
                if sel.sum() < 5:
                    continue
                o, e = off[sel], da[sel]
                slope = float(np.polyfit(o, e, 1)[0]) if len(o) > 3 and o.std() > 0 else float("nan")
                print(f"   mode {md}: n {sel.sum()}, mean {e.mean():+.4f}, std {e.std():.4f} deg; offset std "
                      f"{o.std():.4f} bw; err on offset slope {slope:+.4f} deg/bw")
                edges = [-0.6, -0.3, -0.15, -0.05, 0.05, 0.15, 0.3, 0.6]
                line = "     by offset (bw):"
                for lo, hi in zip(edges[:-1], edges[1:]):
                    s = (o >= lo) & (o < hi)
                    if s.sum() >= 5:
                        line += f" [{lo:+.2f},{hi:+.2f}) n {s.sum()} mean {e[s].mean():+.3f} rms {math.sqrt((e[s] ** 2).mean()):.3f};"
                print(line)


if __name__ == "__main__":
    main()
