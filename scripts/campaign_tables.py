#!/usr/bin/env python3
"""The README's campaign tables, printed as Markdown from a campaign
directory's summary.csv, so that each table and the figure beside it
(`semta plot DIR`) come from the same run.

Usage: python3 scripts/campaign_tables.py CAMPAIGN_DIR [--reference POINT]

A campaign with fidelity points (scenarios/campaigns/error_vs_runtime.toml)
gives the error-against-run-time table: per point the run time per trial
(median and quartiles of wall_s), the errors (mean ± 95% CI over trials)
and, next to each, the paired difference from the reference point (the
first fidelity point unless --reference names another; common random
numbers make the pairs). A campaign that sweeps target.rcs.ave_rcs with
the predictions (scenarios/campaigns/snr_sweep.toml) gives the SNR table.
Exit status 2 with one line on stderr when DIR has no summary.csv or the
columns are not there.
"""
import argparse
import csv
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


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("campaign_dir")
    ap.add_argument("--reference", help="fidelity point the paired columns are taken against (default: the first)")
    args = ap.parse_args()
    path = os.path.join(args.campaign_dir, "summary.csv")
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        print(f"campaign_tables: {path}: {e.strerror}", file=sys.stderr)
        return 2
    if not rows:
        print(f"campaign_tables: {path}: no points", file=sys.stderr)
        return 2
    if "target.rcs.ave_rcs" in rows[0] and "predicted_detection_rate_cpi_mean" in rows[0]:
        lines = snr_sweep(rows)
    elif "fidelity" in rows[0] and "wall_s_median" in rows[0]:
        if args.reference and args.reference not in {r["fidelity"] for r in rows}:
            print(f"campaign_tables: --reference {args.reference}: no such fidelity point in {path}", file=sys.stderr)
            return 2
        lines = error_vs_runtime(rows, args.reference)
    else:
        print(f"campaign_tables: {path}: neither an SNR sweep nor fidelity points with run times", file=sys.stderr)
        return 2
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
