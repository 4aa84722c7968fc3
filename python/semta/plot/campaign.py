"""The figures of a campaign directory (host/campaign/summary.hpp writes
summary.json): error against run time per point (log time, CI bars, the Pareto
front marked), every error against every sweep axis, detection and range error
against SNR."""
import math

import matplotlib.pyplot as plt

from .readers import LeftOut


CAMPAIGN_ERRORS = [
    ("track_rmse_position_m", "track RMSE, position [m]"),
    ("track_rmse_range_m", "track RMSE, range [m]"),
    ("meas_rmse_range_m", "measurement RMSE, range [m]"),
    ("meas_rmse_angle_deg", "measurement RMSE, angle [deg]"),
    ("detection_rate_high_snr", "detection rate, truth SNR > 15 dB"),
    ("continuity", "track continuity"),
    ("multi_track_rmse_position_m", "multistatic track RMSE, position [m]"),
    ("detection_rate", "detection rate (all simulated frames)"),
]


def campaign_points(summary):
    return [p for p in summary["points"] if p.get("run_time", {}).get("wall_s", {}).get("median") is not None]


def point_label(p):
    sweep = ", ".join(f"{k.split('.')[-1]}={v}" for k, v in p["sweep"].items())
    return p["fidelity"] + (f" ({sweep})" if sweep else "")


def metric(p, name):
    m = p["metrics"].get(name)
    if not m or m.get("mean") is None:
        return None, None
    return m["mean"], m.get("ci95") or 0.0


def pareto(points):
    """Indices of the points no other point beats in both run time and error (lower is better)."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    front, best = [], math.inf
    for i in order:
        if points[i][1] < best - 1e-6 * abs(best):  # equal to rounding (fp32 vs fp64): not better
            front.append(i)
            best = points[i][1]
    return front


def campaign_error_vs_runtime(summary):
    pts = campaign_points(summary)
    lower_is_better = ("track_rmse_position_m", "track_rmse_range_m", "meas_rmse_range_m", "meas_rmse_angle_deg",
                       "multi_track_rmse_position_m")
    errors = [(n, l) for n, l in CAMPAIGN_ERRORS
              if n in lower_is_better and any(metric(p, n)[0] is not None for p in pts)]
    if not pts or not errors:
        raise LeftOut("no point has a run time and an error")
    fig, axes = plt.subplots(1, len(errors), figsize=(4.6 * len(errors), 4.2), squeeze=False)
    for ax, (name, label) in zip(axes[0], errors):
        xy = []
        for k, p in enumerate(pts):
            mean, ci = metric(p, name)
            if mean is None:
                continue
            rt = p["run_time"]["wall_s"]
            x, lo, hi = rt["median"], rt["q25"], rt["q75"]
            ax.errorbar([x], [mean], yerr=[[ci], [ci]], xerr=[[max(x - lo, 0)], [max(hi - x, 0)]], fmt="o",
                        capsize=3, color=f"C{k % 10}", label=point_label(p))
            xy.append((x, mean))
        front = pareto(xy)
        if len(front) > 1:
            fx, fy = zip(*sorted(xy[i] for i in front))
            ax.plot(fx, fy, "--", color="0.4", lw=1, zorder=0, label="Pareto front")
        for i in front:
            ax.plot([xy[i][0]], [xy[i][1]], "s", mfc="none", mec="black", ms=11, zorder=0)
        ax.set_xscale("log")
        ax.set_xlabel("run time per trial [s] (median, quartiles)")
        ax.set_ylabel(label + " (mean, 95% CI)")
        ax.grid(True, which="both", alpha=0.3)
    axes[0][0].legend(fontsize=7, loc="best")
    fig.suptitle(f"campaign {summary['campaign']}: error against run time, {summary['trials_per_point']} trials per point")
    fig.tight_layout()
    return fig


def campaign_errors_vs_axis(summary, key):
    pts = campaign_points(summary)
    errors = [(n, l) for n, l in CAMPAIGN_ERRORS if any(metric(p, n)[0] is not None for p in pts)]
    if not errors:
        raise LeftOut("no point has an error")
    fig, axes = plt.subplots(1, len(errors), figsize=(4.2 * len(errors), 4.0), squeeze=False)
    groups = {}
    for p in pts:
        rest = tuple((k, v) for k, v in p["sweep"].items() if k != key)
        groups.setdefault((p["fidelity"], rest), []).append(p)
    for ax, (name, label) in zip(axes[0], errors):
        for g, (gk, members) in enumerate(groups.items()):
            rows = [(m["sweep"][key], *metric(m, name)) for m in members if metric(m, name)[0] is not None]
            if not rows or not all(isinstance(r[0], (int, float)) for r in rows):
                continue
            rows.sort()
            xs, ys, cs = zip(*rows)
            text = gk[0] + "".join(f", {k.split('.')[-1]}={v}" for k, v in gk[1])
            ax.errorbar(xs, ys, yerr=cs, marker="o", capsize=3, color=f"C{g % 10}", label=text)
        ax.set_xlabel(key)
        ax.set_ylabel(label + " (mean, 95% CI)")
        ax.grid(True, alpha=0.3)
    axes[0][0].legend(fontsize=7, loc="best")
    fig.suptitle(f"campaign {summary['campaign']}: errors against {key}")
    fig.tight_layout()
    return fig


def campaign_detection_vs_snr(summary):
    pts = [p for p in campaign_points(summary)
           if metric(p, "truth_snr_db_mean")[0] is not None and metric(p, "detection_rate")[0] is not None]
    # A curve needs points of one fidelity at different SNRs (a sweep that moves it):
    # fidelity points of one scene all sit at its one SNR and make no curve.
    groups = {}
    for p in pts:
        groups.setdefault(p["fidelity"], []).append(p)
    groups = {fid: sorted(g, key=lambda p: metric(p, "truth_snr_db_mean")[0]) for fid, g in groups.items()}
    groups = {fid: g for fid, g in groups.items()
              if len(g) >= 2 and metric(g[-1], "truth_snr_db_mean")[0] - metric(g[0], "truth_snr_db_mean")[0] > 0.1}
    if not groups:
        raise LeftOut("no fidelity point with two or more points at different SNRs (an SNR sweep makes them)")
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4.2))
    for i, (fid, group) in enumerate(groups.items()):
        snr = [metric(p, "truth_snr_db_mean")[0] for p in group]
        pd, pd_ci = zip(*(metric(p, "detection_rate") for p in group))
        a1.errorbar(snr, pd, yerr=pd_ci, marker="o", capsize=3, label=f"measured ({fid})")
        pred = [metric(p, "predicted_detection_rate_cpi")[0] for p in group]
        if all(v is not None for v in pred):
            a1.plot(snr, pred, "--", color="0.3", label="radar equation + Albersheim, one CPI" if i == 0 else None)
        rm = [(x, *metric(p, "meas_rmse_range_m")) for x, p in zip(snr, group) if metric(p, "meas_rmse_range_m")[0] is not None]
        if rm:
            xs, ys, cs = zip(*rm)
            a2.errorbar(xs, ys, yerr=cs, marker="o", capsize=3, label=f"measured RMSE ({fid})")
        crb = [(x, metric(p, "predicted_crb_range_std_m")[0]) for x, p in zip(snr, group)
               if metric(p, "predicted_crb_range_std_m")[0] is not None]
        if crb:
            xs, ys = zip(*crb)
            a2.plot(xs, ys, "--", color="0.3", label="Cramer-Rao bound" if i == 0 else None)
    a1.set_xlabel("truth SNR of one CPI [dB] (mean over frames)")
    a1.set_ylabel("detection rate (frames with an on-target measurement)")
    a1.set_ylim(-0.05, 1.05)
    a2.set_xlabel("truth SNR of one CPI [dB] (mean over frames)")
    a2.set_ylabel("measurement range error [m]")
    a2.set_yscale("log")
    for a in (a1, a2):
        a.grid(True, which="both", alpha=0.3)
        a.legend(fontsize=7)
    fig.suptitle(f"campaign {summary['campaign']}: detection and range error against SNR")
    fig.tight_layout()
    return fig


def campaign_views(summary):
    """The campaign's figures by name, each a function of no argument returning a Figure."""
    keys = sorted({k for pt in summary["points"] for k in pt["sweep"]})
    views = {"campaignErrorVsRunTime": lambda: campaign_error_vs_runtime(summary),
             "campaignDetectionVsSnr": lambda: campaign_detection_vs_snr(summary)}
    for k in keys:
        views["campaignErrorsVs_" + k.replace(".", "_")] = (lambda k=k: campaign_errors_vs_axis(summary, k))
    return views
