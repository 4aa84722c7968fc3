#!/usr/bin/env python3
"""The README's tables, printed as Markdown from the directory a run or a
campaign wrote, so that each table and the figure beside it (`semta plot
DIR`) come from the same run.

Usage: python3 scripts/readme_tables.py RUN_DIR | CAMPAIGN_DIR [--reference POINT]

A run directory (metrics.json) gives the first table of the README: per
unit the track errors, continuity, time to the first track, the raw
measurements' and the smoothed track's position RMSE and the real-time
factor, then the multistatic track.

A campaign with fidelity points (scenarios/campaigns/error_vs_runtime.toml)
gives the error-against-run-time table: per point the run time per trial
(median and quartiles of wall_s), the errors (mean ± 95% CI over trials)
and, next to each, the paired difference from the reference point (the
first fidelity point unless --reference names another; common random
numbers make the pairs). A campaign that sweeps target.rcs.ave_rcs with
the predictions (scenarios/campaigns/snr_sweep.toml) gives the SNR table.
Exit status 2 with one line on stderr when DIR is neither, or the columns
are not there.
"""
import argparse
import csv
import json
import math
import os
import sys

DASH = "—"


def number(text):
    try:
        v = float(text)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def mean_ci(row, name, digits=2):
    m, ci = number(row.get(name + "_mean")), number(row.get(name + "_ci95"))
    if m is None:
        return DASH
    return f"{m:.{digits}f} ± {(ci or 0.0):.{digits}f}"


def paired(row, name, is_reference):
    if is_reference:
        return DASH
    m, ci = number(row.get(name + "_paired_diff_mean")), number(row.get(name + "_paired_diff_ci95"))
    if m is None:
        return DASH
    return f"{m:+.2f} ± {(ci or 0.0):.2f}"


def run_time(row):
    med, lo, hi = (number(row.get("wall_s_" + q)) for q in ("median", "q25", "q75"))
    if med is None:
        return DASH
    return f"{med:.3g} ({lo:.3g}-{hi:.3g})"


def error_vs_runtime(rows, reference):
    ref = reference or rows[0]["fidelity"]
    out = ["| point | run time / trial [s] | track RMSE position [m] | paired vs %s [m] | multistatic RMSE [m] "
           "| paired vs %s [m] | multistatic NEES (4) | meas. RMSE range [m] | paired vs %s [m] | continuity |"
           % (ref, ref, ref),
           "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        is_ref = r["fidelity"] == ref
        cont = number(r.get("continuity_mean"))
        out.append("| " + " | ".join([
            r["fidelity"], run_time(r),
            mean_ci(r, "track_rmse_position_m"), paired(r, "track_rmse_position_m", is_ref),
            mean_ci(r, "multi_track_rmse_position_m"), paired(r, "multi_track_rmse_position_m", is_ref),
            mean_ci(r, "multi_track_nees_state"),
            mean_ci(r, "meas_rmse_range_m"), paired(r, "meas_rmse_range_m", is_ref),
            DASH if cont is None else f"{cont:.3f}"]) + " |")
    return out


def sig2(v, unit):
    """Two significant digits, trailing zeros kept (7.0 m, 0.98 m, 39 m)."""
    if v is None:
        return ""
    decimals = max(0, 1 - math.floor(math.log10(abs(v)))) if v != 0 else 1
    return f"{v:.{decimals}f} {unit}".rstrip()


def percent(v):
    if v is None:
        return ""
    return "100 %" if round(v * 100, 1) == 100.0 else f"{v * 100:.1f} %"


def fixed(v, digits, unit):
    return "" if v is None else f"{v:.{digits}f} {unit}"


def run_table(metrics):
    out = ["| unit | track RMSE position | range | radial velocity | angle | continuity | first track "
           "| raw measurement RMSE position | smoothed (bi_single) | real time |",
           "|---|---|---|---|---|---|---|---|---|---|"]
    for u in metrics["units"]:
        e = u.get("errors") or {}
        track, meas, smooth = e.get("track") or {}, e.get("measurement") or {}, e.get("track_smoothed") or {}
        rt = u.get("real_time_factor")
        out.append("| " + " | ".join([
            str(u["unit"]), sig2(track.get("rmse_position_m"), "m"), fixed(track.get("rmse_range_m"), 2, "m"),
            fixed(track.get("rmse_radial_velocity_mps"), 2, "m/s"), fixed(track.get("rmse_angle_deg"), 3, "deg"),
            percent(e.get("continuity")), fixed(e.get("first_track_on_target_s"), 2, "s"),
            sig2(meas.get("rmse_position_m"), "m"), sig2(smooth.get("rmse_position_m"), "m"),
            "" if rt is None else sig2(rt, "").strip() + "x"]) + " |")
    m = metrics.get("multistatic")
    if m:
        t = m.get("track") or {}
        v = t.get("rmse_velocity_mps")
        out.append("| " + " | ".join([
            "multistatic", sig2(t.get("rmse_position_m"), "m"), "",
            "" if v is None else fixed(v, 2, "m/s (ground)"), "", percent(m.get("continuity")),
            fixed(m.get("first_track_on_target_s"), 2, "s"), "", "", ""]) + " |")
    return out


def snr_sweep(rows):
    out = ["| ave_rcs [dBsm] | truth SNR [dB] | detection rate | predicted (1 CPI) | meas. RMSE range [m] | CRB [m] |",
           "|---|---|---|---|---|---|"]
    for r in rows:
        def plain(name, fmt):
            v = number(r.get(name + "_mean"))
            return DASH if v is None else format(v, fmt)
        out.append("| " + " | ".join([
            format(float(r["target.rcs.ave_rcs"]), ".1f"), plain("truth_snr_db_mean", ".1f"),
            mean_ci(r, "detection_rate"), plain("predicted_detection_rate_cpi", ".2f"),
            mean_ci(r, "meas_rmse_range_m"), plain("predicted_crb_range_std_m", ".2f")]) + " |")
    return out


def tidy(lines):
    """Empty cells as "| |", the way the README writes them."""
    out = []
    for line in lines:
        while "|  |" in line:
            line = line.replace("|  |", "| |")
        out.append(line)
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("campaign_dir", metavar="DIR", help="a run directory or a campaign directory")
    ap.add_argument("--reference", help="fidelity point the paired columns are taken against (default: the first)")
    args = ap.parse_args()
    metrics_path = os.path.join(args.campaign_dir, "metrics.json")
    if os.path.isfile(metrics_path):
        try:
            with open(metrics_path) as f:
                metrics = json.load(f)
            lines = run_table(metrics)
        except (OSError, ValueError, KeyError, TypeError) as e:
            print(f"readme_tables: {metrics_path}: not a run's metrics.json ({e})", file=sys.stderr)
            return 2
        print("\n".join(tidy(lines)))
        return 0
    path = os.path.join(args.campaign_dir, "summary.csv")
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        print(f"readme_tables: {args.campaign_dir}: neither a run directory (metrics.json) nor a campaign "
              f"directory (summary.csv: {e.strerror})", file=sys.stderr)
        return 2
    if not rows:
        print(f"readme_tables: {path}: no points", file=sys.stderr)
        return 2
    if "target.rcs.ave_rcs" in rows[0] and "predicted_detection_rate_cpi_mean" in rows[0]:
        lines = snr_sweep(rows)
    elif "fidelity" in rows[0] and "wall_s_median" in rows[0]:
        if args.reference and args.reference not in {r["fidelity"] for r in rows}:
            print(f"readme_tables: --reference {args.reference}: no such fidelity point in {path}", file=sys.stderr)
            return 2
        lines = error_vs_runtime(rows, args.reference)
    else:
        print(f"readme_tables: {path}: neither an SNR sweep nor fidelity points with run times", file=sys.stderr)
        return 2
    print("\n".join(tidy(lines)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
