#!/usr/bin/env python3
"""System test of a run directory's outputs: run.h5 (the documented contract) and the figures.

    python3 tests/system/test_outputs.py PATH/TO/semta

Runs a short scene with save_mat, save_figs and every figure format, then checks
  - run.h5: every documented group, dataset and attribute; shapes and axes consistent
    with each other and with the scene; the tables equal to the CSV files;
  - errors.csv (= run.h5 /errors): one row per measurement and per frame with a confirmed
    track, errors recomputed here from truth, detections and tracks, on-target flags by the
    documented criterion, and the RMSEs of metrics.json equal to the RMS of its on-target rows;
    the derived radar of metrics.json and run.h5 against an independent evaluation;
  - figures/: every view figure this run can have exists in png, svg and pdf, each a
    valid file, and the PNGs are not blank; the others are left out with a reason line;
  - `semta plot RUN --only viewRDCube` on a reduce_mat run: one reason line, exit 0;
  - `semta plot /nonexistent`: exit 2 with one line;
  - python3 -m semta.plot directly: unknown --only / --format values and a non-run directory
    exit 2 with one line; the CSV-only figures without run.h5 (and without tracks.csv);
    byte-identical output when drawn twice;
  - the package `semta plot` extracts from the binary: a damaged copy in the cache is
    replaced, and a `semta` package in the working directory is not the one run.
A plain script (no pytest): the first failed check prints FAIL and exits 1.
"""
import csv
import json
import math
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import tomllib
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402

SPEED_OF_LIGHT = 299792458.0
PYTHON_DIR = Path(__file__).resolve().parents[2] / "python"  # holds the semta package (semta.plot)
PLOT_ENV = {**os.environ, "PYTHONPATH": str(PYTHON_DIR)}
FORMATS = ("png", "svg", "pdf")

# The seed's view figures; the multistatic ones need more than one unit.
MULTI_VIEWS = ("viewTrackingMulti", "viewErrorsMulti")
MULTI_LEFT_OUT = "num_receivers = 1: no multistatic fusion (no tracks_multi.csv)"
TRACKS_MULTI_COLUMNS = ["time_s", "x_m", "y_m", "vx_mps", "vy_mps", "var_x", "var_y", "cov_xy", "units", "status"]
MULTI_ERROR_ATTRS = tuple(f"{p}_{q}" for p in ("track", "fused")
                          for q in ("samples", "rmse_position_m", "rmse_velocity_mps", "nees_position", "nees_state")) + (
    "continuity", "frames_without_fused_point")
SINGLE_VIEWS = ("viewRCSFreq", "viewRCSAng", "viewTraj", "viewRxSignal", "viewCorrelationFFT", "viewRangeTimeDomain",
         "viewRangeCube", "viewRDCube", "viewIncoherentCube", "viewDetections", "viewSNR", "viewTrackingSingle",
         "viewErrorsSingle")
VIEWS = SINGLE_VIEWS + MULTI_VIEWS
H5_VIEWS = ("viewRCSFreq", "viewRCSAng", "viewRxSignal", "viewCorrelationFFT", "viewRangeTimeDomain",
            "viewRangeCube", "viewRDCube", "viewIncoherentCube")
CSV_VIEWS = ("viewTraj", "viewDetections", "viewSNR", "viewTrackingSingle", "viewErrorsSingle")
IMAGE_VIEWS = ("viewRangeCube", "viewRDCube", "viewIncoherentCube")  # mostly colour map

# ---- the run.h5 contract (host/io/run_h5.cpp; the brief's list) ----
ROOT_ATTRS = ("f_c_hz", "f_s_hz", "bw_hz", "t_p_s", "prf_hz", "n_p", "n_ant", "cpi_per_frame", "range_bin_m",
              "velocity_bin_mps", "wavelength_m", "unambiguous_velocity_mps", "noise_power_w", "target_altitude_m",
              "scene_toml", "device", "fft_backend", "seed")
GROUP_DATASETS = {
    "axes": ("range_m", "fast_time_s", "velocity_mps", "doppler_hz", "range_frequency_hz", "time_s"),
    "trajectory": ("time_s", "position_m", "velocity_mps"),
    "rcs": ("freq_hz", "aspect_deg", "rcs_dbsm"),
    "units": ("position_m", "boresight_deg"),
    "truth": ("unit", "frame", "time_s", "x_m", "y_m", "z_m", "vx_mps", "vy_mps", "range_m", "radial_velocity_mps",
              "angle_deg", "snr_db", "aspect_deg", "target"),
    "detections": ("unit", "frame", "time_s", "range_m", "radial_velocity_mps", "angle_deg", "power_db", "snr_db",
                   "cells"),
    "tracks": ("unit", "track", "frame", "time_s", "x_m", "y_m", "vx_mps", "vy_mps", "var_x", "var_y", "status"),
    "errors": ("unit", "frame", "time_s", "source", "id", "on_target", "range_error_m", "radial_velocity_error_mps",
               "angle_error_deg", "position_error_m", "target"),
}
ERRORS_CSV = GROUP_DATASETS["errors"]
SMOOTHED_DATASETS = GROUP_DATASETS["tracks"]
ERROR_ATTRS = tuple(f"{p}_{q}" for p in ("track", "track_smoothed", "measurement")
                    for q in ("samples", "rmse_range_m", "rmse_radial_velocity_mps", "rmse_angle_deg",
                              "rmse_position_m")) + ("continuity", "false_per_100_frames")
FRAME_ATTRS = ("unit", "frame", "steer_angle_deg", "integration", "cpi")
FRAME_CUBES = ("rx_signal", "rx_sum", "correlation_spectrum", "range_cube", "rd_power", "hit_mask", "detection_map")
BOLTZMANN = 1.380649e-23
T0_K = 290.0


class Failed(Exception):
    pass


def check(cond, msg):
    if not cond:
        raise Failed(msg)


T0 = time.monotonic()


def ok(msg):
    print(f"ok [{time.monotonic() - T0:5.1f} s]: {msg}", flush=True)


def run(cmd, timeout=600, env=None, cwd=None):
    t0 = time.monotonic()
    p = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=timeout, env=env, cwd=cwd)
    return p, time.monotonic() - t0


def lines(text):
    return [ln for ln in text.splitlines() if ln.strip()]


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    check(rows, f"{path}: empty (no header)")
    header, body = rows[0], rows[1:]
    return header, {name: [r[j] for r in body] for j, name in enumerate(header)}, len(body)


def one_run_dir(out):
    dirs = sorted(p for p in Path(out).iterdir() if p.is_dir())
    check(len(dirs) == 1, f"{out}: expected one run directory, found {[d.name for d in dirs]}")
    return dirs[0]


def text_attr(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def close(a, b, rel=1e-9, abs_=0.0):
    # No sample: metrics.json says null and run.h5 NaN; those agree.
    a = math.nan if a is None else float(a)
    b = math.nan if b is None else float(b)
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return math.isclose(a, b, rel_tol=rel, abs_tol=abs_)


def uniform_step(x, name):
    x = np.asarray(x, float)
    check(x.size >= 2, f"{name}: fewer than 2 values")
    d = np.diff(x)
    check(np.allclose(d, d[0], rtol=1e-9, atol=1e-12 * max(1.0, abs(d[0]))), f"{name}: not uniformly spaced")
    return float(d[0])


# ---------------------------------------------------------------- run.h5

def check_h5(run_dir, scene):
    path = run_dir / "run.h5"
    check(path.is_file(), f"{path}: missing (save_mat = true)")
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        raise Failed(f"{path}: h5py cannot open it: {e}") from None
    with f:
        for a in ROOT_ATTRS:
            check(a in f.attrs, f"run.h5: root attribute {a} missing")
        radar = scene["radar"]
        for attr, key in (("f_c_hz", "f_c"), ("f_s_hz", "f_s"), ("bw_hz", "bw"), ("t_p_s", "t_p"), ("prf_hz", "prf"),
                          ("n_p", "n_p"), ("n_ant", "n_ant"), ("cpi_per_frame", "cpi_per_frame")):
            check(close(f.attrs[attr], radar[key]), f"run.h5: attribute {attr} = {f.attrs[attr]} but the scene's "
                                                    f"radar.{key} = {radar[key]}")
        check(int(f.attrs["seed"]) == int(scene["simulation"]["seed"]), "run.h5: seed differs from the scene")
        tomllib.loads(text_attr(f.attrs["scene_toml"]))  # parses as TOML
        groups = dict(GROUP_DATASETS)
        if scene["radar"].get("bi_single", False):
            groups["tracks_smoothed"] = SMOOTHED_DATASETS
        for g, names in groups.items():
            check(g in f and isinstance(f[g], h5py.Group), f"run.h5: group /{g} missing")
            for n in names:
                check(n in f[g] and isinstance(f[g][n], h5py.Dataset), f"run.h5: dataset /{g}/{n} missing")
        check("errors" in f and "frame" in f, "run.h5: group /errors or /frame missing")

        f_c, f_s, prf = float(radar["f_c"]), float(radar["f_s"]), float(radar["prf"])
        n_p, n_ant, t_p = int(radar["n_p"]), int(radar["n_ant"]), float(radar["t_p"])
        lam = SPEED_OF_LIGHT / f_c
        n_s = int(round(f_s / prf))
        pulse_samples = int(round(t_p * f_s))
        ax = f["axes"]
        rng, fast, vel, dop, rfreq, times = (ax[n][()] for n in GROUP_DATASETS["axes"])
        for name, a in zip(GROUP_DATASETS["axes"], (rng, fast, vel, dop, rfreq, times)):
            check(a.ndim == 1 and np.all(np.isfinite(a)), f"run.h5 /axes/{name}: not a finite 1-D axis")
        check(rng.size == n_s and fast.size == n_s, f"run.h5: range/fast-time axes have {rng.size}/{fast.size} "
                                                    f"samples, n_s = f_s/prf = {n_s}")
        check(vel.size == n_p and dop.size == n_p, f"run.h5: velocity/doppler axes have {vel.size}/{dop.size} "
                                                   f"bins, n_p = {n_p}")
        n_fft = rfreq.size
        check(n_fft >= n_s + pulse_samples - 1, f"run.h5: n_fft = {n_fft} < n_s + pulse samples - 1 = "
                                                f"{n_s + pulse_samples - 1} (the correlation would wrap)")
        dr = uniform_step(rng, "/axes/range_m")
        check(close(dr, SPEED_OF_LIGHT / (2 * f_s)), f"run.h5: range step {dr} m != c/(2 f_s) = "
                                                      f"{SPEED_OF_LIGHT / (2 * f_s)} m")
        check(close(dr, f.attrs["range_bin_m"]), "run.h5: range step differs from attribute range_bin_m")
        check(close(uniform_step(fast, "/axes/fast_time_s"), 1 / f_s), "run.h5: fast-time step != 1/f_s")
        check(close(rng[0], SPEED_OF_LIGHT * fast[0] / 2, abs_=1e-9), "run.h5: range_m[0] != c fast_time_s[0] / 2")
        dv = uniform_step(vel, "/axes/velocity_mps")
        check(close(abs(dv), lam * prf / (2 * n_p)), f"run.h5: velocity step {dv} m/s, |step| != lambda prf/(2 n_p) "
                                                      f"= {lam * prf / (2 * n_p)} m/s")
        check(close(abs(dv), f.attrs["velocity_bin_mps"]), "run.h5: velocity step differs from velocity_bin_mps")
        check(close(uniform_step(dop, "/axes/doppler_hz"), prf / n_p), "run.h5: Doppler step != prf/n_p")
        check(abs(dop[n_p // 2]) < 1e-9 * prf, "run.h5: doppler_hz[n_p/2] is not 0 (rows are fftshifted)")
        check(np.allclose(vel, -dop * lam / 2, rtol=1e-9, atol=1e-9),
              "run.h5: velocity_mps != -doppler_hz lambda/2 (positive radial velocity = receding)")
        check(rfreq[0] == 0 and close(rfreq[1], f_s / n_fft), "run.h5: range_frequency_hz is not in FFT order "
                                                              "with step f_s/n_fft")
        check(np.all(np.abs(rfreq) <= f_s / 2 + 1e-6), "run.h5: range_frequency_hz beyond +-f_s/2")
        tr = f["trajectory"]
        check(tr["time_s"].shape == times.shape, "run.h5: /trajectory/time_s and /axes/time_s differ in length")
        check(tr["position_m"].shape == (times.size, 3) and tr["velocity_mps"].shape == (times.size, 3),
              "run.h5: /trajectory position/velocity are not [frames x 3]")
        rcs = f["rcs"]
        check(rcs["rcs_dbsm"].shape == (rcs["aspect_deg"].size, rcs["freq_hz"].size),
              f"run.h5: /rcs/rcs_dbsm shape {rcs['rcs_dbsm'].shape} is not [aspect x freq]")
        check(np.all(np.isfinite(rcs["rcs_dbsm"][()])), "run.h5: /rcs/rcs_dbsm holds NaN or inf")
        _, units_csv, n_units = read_csv(run_dir / "units.csv")
        check(f["units/position_m"].shape == (n_units, 3), "run.h5: /units/position_m is not [units x 3]")
        check(np.allclose(f["units/position_m"][:, 0], [float(v) for v in units_csv["x_m"]]),
              "run.h5: /units/position_m differs from units.csv")

        # the tables equal the CSV files
        metrics = json.loads((run_dir / "metrics.json").read_text())
        frames = int(metrics["frames_per_unit"])
        check(times.size == frames, f"run.h5: /axes/time_s has {times.size} frames, metrics.json {frames}")
        tables = [("truth", "truth.csv"), ("detections", "detections.csv"), ("tracks", "tracks.csv"),
                  ("errors", "errors.csv")]
        if "tracks_smoothed" in groups:
            tables.append(("tracks_smoothed", "tracks_smoothed.csv"))
        for g, name in tables:
            header, cols, n = read_csv(run_dir / name)
            for col in header:
                check(col in f[g], f"run.h5: /{g}/{col} missing ({name} has it)")
                d = f[g][col][()]
                check(d.shape == (n,), f"run.h5: /{g}/{col} has shape {d.shape}, {name} has {n} rows")
                if col in ("status", "source", "target"):
                    check([text_attr(x) for x in d] == cols[col], f"run.h5: /{g}/status differs from {name}")
                else:
                    ref = np.array([float(x) for x in cols[col]])
                    check(np.allclose(d, ref, rtol=1e-9, atol=1e-9, equal_nan=True),
                          f"run.h5: /{g}/{col} differs from {name}")
        n_targets = len(set(read_csv(run_dir / "truth.csv")[1]["target"]))
        check(read_csv(run_dir / "truth.csv")[2] == n_units * frames * n_targets,
              "truth.csv: rows != units x frames_per_unit x targets")

        for u in metrics["units"]:
            g = f"errors/unit_{u['unit']}"
            check(g in f, f"run.h5: group /{g} missing")
            for a in ERROR_ATTRS:
                check(a in f[g].attrs, f"run.h5: /{g} attribute {a} missing")
            e = u["errors"]
            for kind in ("track", "measurement"):
                check(int(f[g].attrs[f"{kind}_samples"]) == int(e[kind]["samples"]) and
                      close(f[g].attrs[f"{kind}_rmse_range_m"], e[kind]["rmse_range_m"]),
                      f"run.h5: /{g} {kind} errors differ from metrics.json")

        check_derived_radar(f, metrics, radar)
        check_aspect(f)

        fr = f["frame"]
        for a in FRAME_ATTRS:
            check(a in fr.attrs, f"run.h5: /frame attribute {a} missing")
        integration = text_attr(fr.attrs["integration"])
        check(integration in ("binary", "incoherent"), f"run.h5: /frame integration = {integration!r}")
        check(int(fr.attrs["unit"]) == int(scene["simulation"]["saved_unit"]) and
              int(fr.attrs["frame"]) == int(scene["simulation"]["saved_frame"]),
              "run.h5: /frame unit/frame differ from the scene's saved_unit/saved_frame")
        cubes = list(FRAME_CUBES) + (["incoherent_power"] if integration == "incoherent" else [])
        for n in cubes:
            check(n in fr, f"run.h5: /frame/{n} missing ({integration} frame, reduce_mat = false)")
        if integration == "binary":
            check("incoherent_power" not in fr, "run.h5: /frame/incoherent_power in a binary frame")
        shapes = {"rx_signal": (n_ant, n_p, n_s), "rx_sum": (n_p, n_s), "correlation_spectrum": (n_p, n_fft),
                  "range_cube": (n_p, n_s), "rd_power": (n_p, n_s), "incoherent_power": (n_p, n_s),
                  "hit_mask": (n_p, n_s), "detection_map": (n_p, n_s)}
        for n in cubes:
            d = fr[n]
            check(d.shape == shapes[n], f"run.h5: /frame/{n} has shape {d.shape}, expected {shapes[n]}")
            kind = d.dtype.kind
            if n in ("rx_signal", "rx_sum", "correlation_spectrum", "range_cube"):
                check(kind == "c", f"run.h5: /frame/{n} is {d.dtype}, not complex (compound r, i)")
            elif n in ("rd_power", "incoherent_power"):
                check(kind == "f", f"run.h5: /frame/{n} is {d.dtype}, not real")
            else:
                check(d.dtype == np.uint32, f"run.h5: /frame/{n} is {d.dtype}, not uint32")
            a = d[()]
            check(np.all(np.isfinite(a)), f"run.h5: /frame/{n} holds NaN or inf")
            check(np.any(a != 0) or n == "detection_map", f"run.h5: /frame/{n} is all zero")
        rd = fr["rd_power"][()]
        check(np.all(rd >= 0), "run.h5: /frame/rd_power has negative power")
        hit = fr["hit_mask"][()]
        dmap = fr["detection_map"][()]
        check(np.all(hit < (1 << int(radar["cpi_per_frame"]))), "run.h5: hit_mask has bits beyond cpi_per_frame")
        check(np.all((dmap == 0) | (hit != 0)), "run.h5: detection_map declares cells no CPI detected")
        lo, hi = radar["rng_limits"]
        cols = np.nonzero(dmap.any(axis=0))[0]
        check(cols.size == 0 or (rng[cols].min() >= lo - dr and rng[cols].max() <= hi + dr),
              "run.h5: detection_map declares cells outside rng_limits")
        ok(f"run.h5: contract, shapes, axes (n_s {n_s}, n_p {n_p}, n_fft {n_fft}, n_ant {n_ant}) and tables "
           f"({integration} saved frame)")
        return integration


def check_derived_radar(f, metrics, radar):
    """metrics.json "radar" = run.h5's attributes = an evaluation here from the scene's keys."""
    check("radar" in metrics, "metrics.json: no \"radar\" (the derived radar the figures read)")
    m = metrics["radar"]
    f_c, f_s, prf, n_p = float(radar["f_c"]), float(radar["f_s"]), float(radar["prf"]), int(radar["n_p"])
    lam = SPEED_OF_LIGHT / f_c
    want = {"wavelength_m": lam, "range_bin_m": SPEED_OF_LIGHT / (2 * f_s), "velocity_bin_mps": lam * prf / (2 * n_p),
            "unambiguous_velocity_mps": lam * prf / 4,
            "noise_power_w": BOLTZMANN * T0_K * f_s * 10 ** (float(radar["rx_nf"]) / 10),
            "samples_per_pri": math.floor(f_s / prf + 1e-9), "pulse_samples": math.ceil(float(radar["t_p"]) * f_s - 1e-9)}
    for k, v in want.items():
        check(k in m and close(m[k], v), f"metrics.json radar.{k} = {m.get(k)}, expected {v}")
        if k in f.attrs:
            check(close(f.attrs[k], m[k]), f"run.h5 attribute {k} = {f.attrs[k]} differs from metrics.json {m[k]}")
    check(close(f.attrs["target_altitude_m"], m["target_altitude_m"]), "run.h5 target_altitude_m != metrics.json")


def check_aspect(f):
    """/truth/aspect_deg: the azimuth of the line of sight to the unit in the target's body frame (x along the
    horizontal velocity, 0 nose-on, 90 broadside left), evaluated here from the truth and the unit positions."""
    t = f["truth"]
    units = f["units/position_m"][()]
    u = t["unit"][()].astype(int)
    heading = np.arctan2(t["vy_mps"][()], t["vx_mps"][()])
    los = np.arctan2(units[u, 1] - t["y_m"][()], units[u, 0] - t["x_m"][()])
    want = np.degrees(los - heading) % 360.0
    got = t["aspect_deg"][()]
    d = (got - want + 180.0) % 360.0 - 180.0
    check(got.size and np.all((got >= 0) & (got < 360)) and np.all(np.abs(d) < 1e-6),
          f"run.h5 /truth/aspect_deg differs from the body-frame line of sight by up to {np.abs(d).max():.3g} deg")


def check_errors(run_dir):
    """errors.csv against the truth, detections and tracks it is computed from, and against metrics.json."""
    metrics = json.loads((run_dir / "metrics.json").read_text())
    m_radar = metrics["radar"]
    header, e, n = read_csv(run_dir / "errors.csv")
    check(tuple(header) == ERRORS_CSV, f"errors.csv: columns {header}, expected {ERRORS_CSV}")
    num = {k: np.array([float(x) for x in e[k]]) for k in header if k not in ("source", "target")}
    src = np.array(e["source"])
    check(set(src) <= {"measurement", "track", "track_smoothed"}, f"errors.csv: sources {set(src)}")
    _, truth, _ = read_csv(run_dir / "truth.csv")
    key = {(int(u), int(fr)): i for i, (u, fr) in enumerate(zip(truth["unit"], truth["frame"]))}
    tv = {k: np.array([float(x) for x in truth[k]]) for k in ("range_m", "radial_velocity_mps", "x_m", "y_m", "time_s")}
    _, det, n_det = read_csv(run_dir / "detections.csv")
    meas = src == "measurement"
    check(int(meas.sum()) == n_det, f"errors.csv: {int(meas.sum())} measurement rows, detections.csv {n_det} rows")
    # Measurement rows, in detections.csv order: errors recomputed here, and the on-target criterion.
    rb, vb, half = m_radar["range_bin_m"], m_radar["velocity_bin_mps"], m_radar["unambiguous_velocity_mps"]
    rows = np.nonzero(meas)[0]
    count = {}
    for j, i in enumerate(rows):
        u, fr = int(det["unit"][j]), int(det["frame"][j])
        check(int(num["unit"][i]) == u and int(num["frame"][i]) == fr and int(num["id"][i]) == count.get(u, 0),
              f"errors.csv: measurement row {j} is not detections.csv row {j}")
        count[u] = count.get(u, 0) + 1
        t = key[(u, fr)]
        dr = float(det["range_m"][j]) - tv["range_m"][t]
        dv = (float(det["radial_velocity_mps"][j]) - tv["radial_velocity_mps"][t] + half) % (2 * half) - half
        check(close(num["range_error_m"][i], dr, abs_=1e-9) and
              close(num["radial_velocity_error_mps"][i], dv, abs_=1e-9),
              f"errors.csv: measurement row {j}: errors {num['range_error_m'][i]}, "
              f"{num['radial_velocity_error_mps'][i]} != {dr}, {dv} from detections.csv - truth.csv")
        on = abs(dr) <= 3 * rb and abs(dv) <= 2 * vb
        check(bool(num["on_target"][i]) == on, f"errors.csv: measurement row {j}: on_target {num['on_target'][i]} "
                                              f"but |dR| = {abs(dr):.2f} m, |dv| = {abs(dv):.3f} m/s")
        check(math.isnan(num["angle_error_deg"][i]) == (det["angle_deg"][j] == "nan"),
              f"errors.csv: measurement row {j}: angle error NaN-ness differs from the measurement's angle")
    # Track rows: at most one per unit, frame and source, a confirmed track of tracks.csv at that frame, with
    # its ground distance to the truth as position error.
    for source, name in (("track", "tracks.csv"), ("track_smoothed", "tracks_smoothed.csv")):
        sel = np.nonzero(src == source)[0]
        if not (run_dir / name).is_file():
            check(sel.size == 0, f"errors.csv: {source} rows without {name}")
            continue
        _, trk, _ = read_csv(run_dir / name)
        pos = {(int(u), int(k), int(fr)): (float(x), float(y), st) for u, k, fr, x, y, st in
               zip(trk["unit"], trk["track"], trk["frame"], trk["x_m"], trk["y_m"], trk["status"])}
        seen = set()
        for i in sel:
            u, fr, k = int(num["unit"][i]), int(num["frame"][i]), int(num["id"][i])
            check((u, fr) not in seen, f"errors.csv: two {source} rows for unit {u} frame {fr}")
            seen.add((u, fr))
            check((u, k, fr) in pos and pos[(u, k, fr)][2] == "confirmed",
                  f"errors.csv: {source} row names track {k} of unit {u} at frame {fr}, not confirmed in {name}")
            x, y, _ = pos[(u, k, fr)]
            t = key[(u, fr)]
            d = math.hypot(x - tv["x_m"][t], y - tv["y_m"][t])
            check(close(num["position_error_m"][i], d, rel=1e-9, abs_=1e-9),
                  f"errors.csv: {source} row unit {u} frame {fr}: position error {num['position_error_m'][i]} != {d}")
            check(bool(num["on_target"][i]) == (d <= 100.0), f"errors.csv: {source} row unit {u} frame {fr}: "
                                                              f"on_target {num['on_target'][i]} at {d:.1f} m")
    # The RMSEs of metrics.json are the RMS of the on-target rows (measurements: with a valid angle).
    n_rmse = 0
    for u in metrics["units"]:
        errs = u["errors"]
        for source in ("measurement", "track", "track_smoothed"):
            if source not in errs:
                continue
            sel = (src == source) & (num["unit"] == u["unit"]) & (num["on_target"] > 0)
            if source == "measurement":
                check(int(sel.sum()) == int(errs["detection"]["on_target_measurements"]),
                      f"errors.csv: {int(sel.sum())} on-target measurements, metrics.json "
                      f"{errs['detection']['on_target_measurements']}")
                sel &= np.isfinite(num["angle_error_deg"])
            check(int(sel.sum()) == int(errs[source]["samples"]),
                  f"errors.csv: unit {u['unit']} {source}: {int(sel.sum())} on-target rows, metrics.json samples "
                  f"{errs[source]['samples']}")
            for col, mk in (("range_error_m", "rmse_range_m"), ("radial_velocity_error_mps", "rmse_radial_velocity_mps"),
                            ("angle_error_deg", "rmse_angle_deg"), ("position_error_m", "rmse_position_m")):
                if not sel.any():
                    continue
                rms = float(np.sqrt(np.mean(num[col][sel] ** 2)))
                check(close(rms, errs[source][mk], rel=1e-9), f"errors.csv: unit {u['unit']} {source}: RMS of "
                                                               f"{col} {rms} != metrics.json {mk} {errs[source][mk]}")
                n_rmse += 1
    check(n_rmse >= 8, f"errors.csv: only {n_rmse} RMSEs compared (a run without on-target measurements and tracks "
                       f"checks nothing)")
    ok(f"errors.csv: {n} rows ({n_det} measurements), recomputed errors and on-target flags, {n_rmse} RMSEs of "
       f"metrics.json")


# ---------------------------------------------------------------- figure files

def check_png(path, name):
    data = path.read_bytes()
    check(data[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: no PNG signature")
    length, ctype = struct.unpack(">I4s", data[8:16])
    check(ctype == b"IHDR" and length == 13, f"{path}: first chunk is not IHDR")
    w, h = struct.unpack(">II", data[16:24])
    check(300 <= w <= 4000 and 200 <= h <= 4000, f"{path}: implausible size {w} x {h}")
    img = mpimg.imread(path)
    check(img.shape[:2] == (h, w), f"{path}: decoded size {img.shape} differs from IHDR {w} x {h}")
    rgb = np.asarray(img[..., :3], float)
    check(np.all(np.isfinite(rgb)), f"{path}: NaN pixels")
    var = float(rgb.var())
    check(var > 1e-3, f"{path}: blank (pixel variance {var:.2e})")
    # An axes frame with labels but no data covers ~2% of the pixels; every figure draws more than 4%.
    q = np.round(rgb * 255).astype(np.uint32).reshape(-1, 3)
    packed = (q[:, 0] << 16) | (q[:, 1] << 8) | q[:, 2]
    drawn = 1.0 - np.bincount(packed).max() / packed.size
    check(drawn > 0.04, f"{path}: nearly empty ({drawn:.1%} of the pixels differ from the background)")
    if name in IMAGE_VIEWS:
        check(drawn > 0.3, f"{path}: the colour map image is missing ({drawn:.1%} drawn)")


def check_svg(path):
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError as e:
        raise Failed(f"{path}: not XML: {e}") from None
    check(root.tag == "svg" or root.tag.endswith("}svg"), f"{path}: root element is {root.tag}, not svg")
    check(len(list(root.iter())) > 50, f"{path}: almost no elements")


def check_pdf(path):
    data = path.read_bytes()
    check(data.startswith(b"%PDF-"), f"{path}: does not start with %PDF")
    check(data.rstrip().endswith(b"%%EOF"), f"{path}: does not end with %%EOF")
    check(len(data) > 2000, f"{path}: too small for a figure ({len(data)} bytes)")


def check_figures(run_dir, names, formats, stdout, label):
    for name in names:
        check(any(ln.startswith(f"{name}: wrote") for ln in stdout.splitlines()),
              f"{label}: no '{name}: wrote' line in the output")
        for fmt in formats:
            p = run_dir / "figures" / f"{name}.{fmt}"
            check(p.is_file(), f"{label}: {p} missing")
            {"png": lambda: check_png(p, name), "svg": lambda: check_svg(p), "pdf": lambda: check_pdf(p)}[fmt]()
    leftovers = [p.name for p in (run_dir / "figures").iterdir() if p.name.startswith(".")]
    check(not leftovers, f"{label}: temporary files left in figures/: {leftovers}")


def expect_left_out(stdout, name, reason, label):
    want = f"{name}: left out: {reason}"
    check(want in stdout.splitlines(), f"{label}: expected the line '{want}', got:\n{stdout}")


def check_embedded_package(semta, rd, tmp):
    """The package semta plot extracts from the binary into the cache: a damaged copy is replaced (not run), and
    a `semta` package in the working directory does not stand in for it."""
    cache = tmp / "cache"
    env = {k: v for k, v in os.environ.items() if k not in ("SEMTA_PYTHON_DIR", "PYTHONPATH")}
    env["SEMTA_CACHE_DIR"] = str(cache)
    want = [f"viewTrackingMulti: left out: {MULTI_LEFT_OUT}"]
    p, _ = run([semta, "plot", rd, "--only", "viewTrackingMulti"], env=env)
    check(p.returncode == 0 and lines(p.stdout) == want, f"semta plot (fresh cache): exit {p.returncode}, "
                                                         f"{p.stdout!r} {p.stderr!r}")
    copies = [d for d in cache.iterdir() if d.name.startswith("python-")]
    check(len(copies) == 1 and not [d for d in cache.iterdir() if d.name.startswith(".")],
          f"cache: expected one python-<hash> folder and no temporaries, found {sorted(cache.iterdir())}")
    cli_py = copies[0] / "semta" / "plot" / "cli.py"
    original = cli_py.read_text()
    cli_py.write_text("raise SystemExit(77)\n")
    (copies[0] / "semta" / "plot" / "views.py").unlink()
    fake = tmp / "cwd"
    (fake / "semta" / "plot").mkdir(parents=True)
    for init in ("semta/__init__.py", "semta/plot/__init__.py", "semta/plot/__main__.py"):
        (fake / init).write_text("raise SystemExit(78)\n")
    p, _ = run([semta, "plot", rd, "--only", "viewTrackingMulti"], env=env, cwd=fake)
    check(p.returncode == 0 and lines(p.stdout) == want, f"semta plot (damaged cache, a semta package in the "
                                                         f"working directory): exit {p.returncode}, {p.stdout!r} "
                                                         f"{p.stderr!r}")
    check(cli_py.read_text() == original and (copies[0] / "semta" / "plot" / "views.py").is_file(),
          "semta plot: the damaged package in the cache was not replaced")
    ok("semta plot: the embedded package, extracted once into the cache; a damaged copy replaced; a semta "
       "package in the working directory not used")


# ---------------------------------------------------------------- the test

def main(argv):
    if len(argv) != 2:
        print("usage: test_outputs.py PATH/TO/semta", file=sys.stderr)
        return 2
    semta = Path(argv[1]).resolve()
    check(semta.is_file(), f"{semta}: no such program")
    check((PYTHON_DIR / "semta" / "plot" / "__main__.py").is_file(), f"{PYTHON_DIR}/semta/plot: missing")
    tmp = Path(tempfile.mkdtemp(prefix="semta_test_outputs_"))
    t_start = time.monotonic()
    try:
        # 1. A short run with everything.
        out = tmp / "full"
        p, dt = run([semta, "run", "--set", "simulation.save_mat=true", "--set", "simulation.save_figs=true",
                     "--set", 'simulation.save_format=["png","svg","pdf"]', "--set", "multi.simulation_time=1.0",
                     "--set", "multi.num_receivers=1", "--out", out])
        check(p.returncode == 0, f"semta run exited {p.returncode}:\n{p.stderr[-3000:]}")
        rd = one_run_dir(out)
        ok(f"semta run ({dt:.1f} s) -> {rd.name}")
        for name in ("scenario.toml", "units.csv", "truth.csv", "detections.csv", "tracks.csv", "errors.csv",
                     "metrics.json"):
            check((rd / name).is_file(), f"{rd}: {name} missing")
        scene = tomllib.loads((rd / "scenario.toml").read_text())
        integration = check_h5(rd, scene)
        check_errors(rd)

        expected = [v for v in SINGLE_VIEWS if not (v == "viewIncoherentCube" and integration == "binary")]
        for name in MULTI_VIEWS:
            expect_left_out(p.stdout, name, MULTI_LEFT_OUT, "semta run (one unit)")
        check_figures(rd, expected, FORMATS, p.stdout, "semta run with save_figs")
        if integration == "binary":
            expect_left_out(p.stdout, "viewIncoherentCube", "the saved frame is binary (M-of-N)", "semta run")
        ok(f"{len(expected)} figures x {len(FORMATS)} formats valid and not blank")

        # 2. reduce_mat: `semta plot --only viewRDCube` says why in one line.
        out_r = tmp / "reduced"
        p, dt = run([semta, "run", "--set", "simulation.save_mat=true", "--set", "simulation.reduce_mat=true",
                     "--set", "multi.simulation_time=0.5", "--set", "multi.num_receivers=1", "--out", out_r])
        check(p.returncode == 0, f"semta run (reduce_mat) exited {p.returncode}:\n{p.stderr[-3000:]}")
        rr = one_run_dir(out_r)
        with h5py.File(rr / "run.h5", "r") as f:
            check("frame" in f and not any(n in f["frame"] for n in FRAME_CUBES),
                  "run.h5 of a reduce_mat run still holds cubes")
        p, _ = run([semta, "plot", rr, "--only", "viewRDCube"])
        check(p.returncode == 0, f"semta plot --only viewRDCube (reduce_mat) exited {p.returncode}:\n{p.stderr}")
        want = "viewRDCube: left out: run.h5 has no cubes (reduce_mat = true)"
        check(lines(p.stdout) == [want], f"semta plot (reduce_mat): expected exactly '{want}', got {lines(p.stdout)}")
        check(not (rr / "figures" / "viewRDCube.png").exists(), "semta plot (reduce_mat) wrote viewRDCube anyway")
        ok("semta plot --only viewRDCube on a reduce_mat run: one reason line, exit 0")

        # 3. Not a run directory.
        p, _ = run([semta, "plot", "/nonexistent"])
        check(p.returncode == 2, f"semta plot /nonexistent exited {p.returncode}, expected 2")
        check(len(lines(p.stderr)) == 1 and not lines(p.stdout),
              f"semta plot /nonexistent: expected one line on stderr, got:\n{p.stderr}{p.stdout}")
        ok(f"semta plot /nonexistent: exit 2, '{lines(p.stderr)[0]}'")

        # 4. python3 -m semta.plot itself: bad arguments.
        py = [sys.executable, "-P", "-m", "semta.plot"]
        for args, needle in (([rd, "--only", "viewBogus"], "viewBogus"), ([rd, "--format", "jpg"], "jpg"),
                             ([tmp, "--only", "viewTraj"], "scenario.toml")):
            p, _ = run(py + args, env=PLOT_ENV)
            check(p.returncode == 2, f"semta.plot {args[1:]}: exit {p.returncode}, expected 2")
            err = lines(p.stderr)
            check(len(err) == 1 and needle in err[0], f"semta.plot {args[1:]}: expected one line naming {needle}, "
                                                       f"got {err}")
            if needle == "viewBogus":
                check("viewRDCube" in err[0], "semta.plot: the unknown --only line does not list the valid names")
        p, _ = run(py + [rd, "--only", "viewTrackingMulti"], env=PLOT_ENV)
        check(p.returncode == 0 and lines(p.stdout) == [f"viewTrackingMulti: left out: {MULTI_LEFT_OUT}"],
              f"semta.plot --only viewTrackingMulti (one unit): expected one 'left out' line, got {p.stdout!r}")
        ok("semta.plot: unknown names and formats, non-run directories exit 2 with one line")

        # 5. The CSV-only figures without run.h5, then without tracks.csv.
        bare = tmp / "bare"
        shutil.copytree(rd, bare, ignore=shutil.ignore_patterns("figures", "run.h5"))
        p, _ = run(py + [bare, "--format", "png"], env=PLOT_ENV)
        check(p.returncode == 0, f"semta.plot without run.h5 exited {p.returncode}:\n{p.stderr}")
        check_figures(bare, CSV_VIEWS, ("png",), p.stdout, "semta.plot without run.h5")
        for name in H5_VIEWS:
            expect_left_out(p.stdout, name, "no run.h5 (save_mat = false)", "semta.plot without run.h5")
        check(len(lines(p.stdout)) == len(VIEWS), f"semta.plot without run.h5: expected {len(VIEWS)} lines, got\n"
                                                  f"{p.stdout}")
        (bare / "tracks.csv").unlink()
        shutil.rmtree(bare / "figures")
        p, _ = run(py + [bare, "--format", "png", "--only", "viewTrackingSingle", "--only", "viewErrorsSingle"],
                   env=PLOT_ENV)
        check(p.returncode == 0, f"semta.plot without tracks.csv exited {p.returncode}:\n{p.stderr}")
        expect_left_out(p.stdout, "viewTrackingSingle", "no tracks.csv (save_track_single = false)",
                        "semta.plot without tracks.csv")
        check_figures(bare, ["viewErrorsSingle"], ("png",), p.stdout, "semta.plot without tracks.csv")
        ok("CSV-only figures without run.h5 and without tracks.csv")

        # 6. Three units: tracks_multi.csv, the multistatic block of metrics.json, run.h5 /tracks_multi,
        # /fused, /errors/multistatic, and the two multistatic figures.
        out_m = tmp / "multi"
        p, dt = run([semta, "run", "--set", "simulation.save_figs=true", "--set", "multi.simulation_time=1.0",
                     "--out", out_m])
        check(p.returncode == 0, f"semta run (3 units) exited {p.returncode}:\n{p.stderr[-3000:]}")
        rm = one_run_dir(out_m)
        check(any(ln.startswith("multi ") for ln in p.stdout.splitlines()),
              f"semta run (3 units): no multistatic row in the summary:\n{p.stdout}")
        header, cols, n = read_csv(rm / "tracks_multi.csv")
        check(header == TRACKS_MULTI_COLUMNS, f"tracks_multi.csv: columns {header}, expected {TRACKS_MULTI_COLUMNS}")
        check(n > 20, f"tracks_multi.csv: only {n} rows for 39 frames")
        for c in TRACKS_MULTI_COLUMNS[:-1]:
            check(all(math.isfinite(float(v)) for v in cols[c]), f"tracks_multi.csv: {c} holds NaN or inf")
        check(set(cols["status"]) <= {"fused", "coasted"}, f"tracks_multi.csv: statuses {set(cols['status'])}")
        m = json.loads((rm / "metrics.json").read_text())["multistatic"]
        check(m is not None, "metrics.json: multistatic is null for 3 units")
        for k in ("fusion", "track", "fused_points", "units", "continuity", "first_track_on_target_s",
                  "frames_without_fused_point"):
            check(k in m, f"metrics.json multistatic: {k} missing")
        check(len(m["units"]) == 3 and all("nees" in u for u in m["units"]), "metrics.json: per-unit NEES missing")
        with h5py.File(rm / "run.h5", "r") as f:
            for c in TRACKS_MULTI_COLUMNS:
                check(f"tracks_multi/{c}" in f, f"run.h5: /tracks_multi/{c} missing")
                d = f[f"tracks_multi/{c}"][()]
                if c == "status":
                    check([text_attr(x) for x in d] == cols[c], "run.h5: /tracks_multi/status differs from the CSV")
                else:
                    check(np.allclose(d, [float(x) for x in cols[c]], rtol=1e-9, atol=1e-9),
                          f"run.h5: /tracks_multi/{c} differs from tracks_multi.csv")
            check(f["tracks_multi/covariance"].shape == (n, 4, 4), "run.h5: /tracks_multi/covariance not rows x 4 x 4")
            check("fused/x_m" in f and f["fused/x_m"].size > 0, "run.h5: /fused missing or empty")
            g = f["errors/multistatic"]
            for a in MULTI_ERROR_ATTRS:
                check(a in g.attrs, f"run.h5: /errors/multistatic attribute {a} missing")
            check(close(g.attrs["track_rmse_position_m"], m["track"]["rmse_position_m"]),
                  "run.h5: /errors/multistatic differs from metrics.json")
        check_figures(rm, MULTI_VIEWS, ("png",), p.stdout, "semta run (3 units) with save_figs")
        ok(f"3 units ({dt:.1f} s): tracks_multi.csv, metrics.json multistatic, run.h5 /tracks_multi /fused "
           f"/errors/multistatic, viewTrackingMulti and viewErrorsMulti")

        # 7. Deterministic output.
        twice = []
        for k in range(2):
            d = tmp / f"again{k}"
            shutil.copytree(rd, d, ignore=shutil.ignore_patterns("figures"))
            p, _ = run(py + [d, "--only", "viewRDCube", "--format", "png", "--format", "svg"], env=PLOT_ENV)
            check(p.returncode == 0, f"semta.plot --only viewRDCube exited {p.returncode}:\n{p.stderr}")
            twice.append([(d / "figures" / f"viewRDCube.{x}").read_bytes() for x in ("png", "svg")])
        check(twice[0] == twice[1], "semta.plot: two drawings of viewRDCube differ (output not deterministic)")
        ok("figures are byte-identical when drawn twice")

        # 8. The package semta plot extracts from the binary.
        check_embedded_package(semta, rd, tmp)
    except Failed as e:
        print(f"FAIL: {e}", file=sys.stderr)
        print(f"(files kept in {tmp})", file=sys.stderr)
        return 1
    except subprocess.TimeoutExpired as e:
        print(f"FAIL: timed out: {e}", file=sys.stderr)
        return 1
    shutil.rmtree(tmp, ignore_errors=True)
    print(f"PASS: test_outputs ({time.monotonic() - t_start:.1f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
