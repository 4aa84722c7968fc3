"""Per-unit views over the whole run: the clustered measurements and the SNR
against the truth, each unit's Kalman tracks, and the errors of measurements,
tracks and smoothed tracks against the truth."""
import numpy as np
import matplotlib.pyplot as plt
from matplotlib.lines import Line2D
from matplotlib.transforms import Bbox

from .readers import LeftOut, trajectory_from_truth, unit_ids, wrap_velocity
from .style import FALSE_COLOR, TRUTH_COLOR, unit_color
from .target import draw_units
from .targets import first_target_label, other_targets, target_handles


def measurement_on_target(run, det):
    """Per row of detections.csv, whether it is on target: errors.csv's flag (metrics.json's criterion)."""
    e = run.errors()
    e = e.where(e["source"] == "measurement")
    flag = {(int(u), int(i)): bool(o) for u, i, o in zip(e["unit"], e["id"], e["on_target"])}
    seen = {}
    hit = np.zeros(det.n, dtype=bool)
    for j, u in enumerate(det.ints("unit")):
        i = seen.get(int(u), 0)  # the row's place among its unit's rows (errors.csv id)
        seen[int(u)] = i + 1
        if (int(u), i) not in flag:
            raise LeftOut(f"errors.csv has no measurement row for unit {int(u)}, measurement {i}")
        hit[j] = flag[(int(u), i)]
    return hit


def view_detections(run):
    truth = run.truth()
    det = run.detections()
    if det.n == 0:
        raise LeftOut("detections.csv has no measurements (nothing was detected)")
    hit = measurement_on_target(run, det)
    half = run.unambiguous_velocity_mps
    fig, axs = plt.subplots(2, 2, figsize=(13, 8.5), layout="constrained")
    (a_r, a_v), (a_a, a_rv) = axs
    units = unit_ids(run)
    for unit in units:
        c = unit_color(unit)
        t = truth.where(truth.ints("unit") == unit).sorted_by("time_s")
        sel = det.ints("unit") == unit
        d = det.where(sel)
        h = hit[sel]
        tv = t["radial_velocity_mps"]
        tvw = wrap_velocity(tv, half)
        kw = dict(color=TRUTH_COLOR, lw=0.9, zorder=6)
        a_r.plot(t["time_s"], t["range_m"] / 1e3, **kw)
        a_v.plot(t["time_s"], tv, **kw)
        if np.any(np.abs(tvw - tv) > 1e-6):
            a_v.plot(t["time_s"], tvw, ls=":", **kw)
        a_a.plot(t["time_s"], t["angle_deg"], **kw)
        a_rv.plot(t["range_m"] / 1e3, tvw, **kw)
        for _, _, colour, other in other_targets(run):
            o = other.where(other.ints("unit") == unit).sorted_by("time_s")
            okw = dict(color=colour, lw=0.9, zorder=6)
            ow = wrap_velocity(o["radial_velocity_mps"], half)
            a_r.plot(o["time_s"], o["range_m"] / 1e3, **okw)
            a_v.plot(o["time_s"], ow, **okw)
            a_a.plot(o["time_s"], o["angle_deg"], **okw)
            a_rv.plot(o["range_m"] / 1e3, ow, **okw)
        for ax, x, y in ((a_r, d["time_s"], d["range_m"] / 1e3), (a_v, d["time_s"], d["radial_velocity_mps"]),
                         (a_a, d["time_s"], d["angle_deg"]), (a_rv, d["range_m"] / 1e3, d["radial_velocity_mps"])):
            ax.scatter(x[h], y[h], s=9, color=c, zorder=3)
            ax.scatter(x[~h], y[~h], s=28, marker="x", color=c, lw=1.1, zorder=4)
    a_r.set_ylabel("range (km)")
    a_v.set_ylabel("radial velocity (m/s, + receding)")
    a_a.set_ylabel("angle from broadside (deg)")
    for ax in (a_r, a_v, a_a):
        ax.set_xlabel("time (s)")
    a_rv.set_xlabel("range (km)")
    a_rv.set_ylabel("radial velocity (m/s)")
    a_r.set_title("range", fontsize=10)
    a_v.set_title("radial velocity", fontsize=10)
    a_a.set_title("monopulse angle (invalid angles not shown)", fontsize=10)
    a_rv.set_title("in range-Doppler cube coordinates (velocity folded to ±λ·PRF/4)", fontsize=10)
    handles = [Line2D([], [], color=unit_color(u), lw=3, label=f"unit {u}") for u in units]
    handles += [Line2D([], [], color=TRUTH_COLOR, lw=0.9, label=first_target_label(run, "truth"))]
    handles += target_handles(run, lw=0.9)
    handles += [Line2D([], [], color="0.3", ls="", marker="o", ms=4, label="measurement on target"),
                Line2D([], [], color="0.3", ls="", marker="x", ms=6, label="measurement off target (false)")]
    fig.legend(handles=handles, loc="outside lower center", ncols=len(handles))
    n_false = int((~hit).sum())
    fig.suptitle(f"viewDetections: clustered detections (measurements) vs truth — {det.n} measurements, "
                 f"{n_false} off target (> {run.definition('measurement_range_bins'):g} range or "
                 f"{run.definition('measurement_doppler_bins'):g} Doppler bins from truth)")
    return fig


def view_snr(run):
    truth = run.truth()
    try:
        det = run.detections()
    except LeftOut:
        det = None
    units = unit_ids(run)
    units = [u for u in units if (truth.ints("unit") == u).any()]
    fig, axs = plt.subplots(len(units), 1, figsize=(11, 1.6 + 2.5 * len(units)), sharex=True, squeeze=False,
                            layout="constrained")
    hit = measurement_on_target(run, det) if det is not None else None
    fast = run.get("simulation", "fast_simulation", default=False)
    min_snr = float(run.get("radar", "min_SNR", default=float("nan")))
    for ax, unit in zip(axs[:, 0], units):
        c = unit_color(unit)
        t = truth.where(truth.ints("unit") == unit).sorted_by("time_s")
        ax.plot(t["time_s"], t["snr_db"], color="black", lw=1.4, zorder=5)
        for _, _, colour, other in other_targets(run):
            o = other.where(other.ints("unit") == unit).sorted_by("time_s")
            ax.plot(o["time_s"], o["snr_db"], color=colour, lw=1.4, zorder=5)
        note = ""
        if det is not None:
            sel = det.ints("unit") == unit
            d = det.where(sel)
            h = hit[sel]
            ax.scatter(d["time_s"][h], d["snr_db"][h], s=10, color=c, zorder=3)
            if (~h).any():
                ax.scatter(d["time_s"][~h], d["snr_db"][~h], s=30, marker="x", color=FALSE_COLOR, zorder=4)
            note = f": {int(h.sum())} measurements on target, {int((~h).sum())} off target"
            if h.any():
                idx = {int(f): i for i, f in enumerate(t["frame"])}
                diff = [d["snr_db"][h][j] - t["snr_db"][idx[int(f)]] for j, f in enumerate(d["frame"][h])
                        if int(f) in idx]
                if diff:
                    note += f"; median measured − truth {np.median(diff):+.1f} dB"
        if fast:
            ax.axhline(min_snr, color="C3", ls="--", lw=1)
        ax.set_ylabel("SNR (dB)")
        ax.set_title(f"unit {unit}{note}", fontsize=10)
    axs[-1, 0].set_xlabel("time (s)")
    handles = [Line2D([], [], color="black", lw=1.4,
                      label=first_target_label(run, "truth SNR (radar equation at ave_rcs)"))]
    handles += [Line2D([], [], color=c, lw=1.4, label=f"truth SNR: {name}") for _, name, c, _ in other_targets(run)]
    handles += [Line2D([], [], ls="", marker="o", ms=4, color="0.4", label="measured SNR, on target (unit colour)"),
               Line2D([], [], ls="", marker="x", ms=6, color=FALSE_COLOR, label="measured SNR, off target")]
    if fast:
        handles.append(Line2D([], [], color="C3", ls="--", lw=1,
                              label=f"min_SNR {min_snr:g} dB (fast_simulation skips below)"))
    fig.legend(handles=handles, loc="outside lower center", ncols=len(handles))
    fig.suptitle("viewSNR: SNR per frame — truth (one CPI, no window or pattern losses) and measured "
                 "(peak over the CFAR noise estimate)")
    return fig


# ---------------------------------------------------------------- figures: tracking and errors

def track_groups(tracks):
    keys = sorted({(int(u), int(k)) for u, k in zip(tracks["unit"], tracks["track"])})
    for unit, k in keys:
        yield unit, k, tracks.where((tracks.ints("unit") == unit) & (tracks.ints("track") == k)).sorted_by("frame")


def draw_tracks(ax, tracks, scale, smoothed=None):
    counts = {}
    for unit, _, tr in track_groups(tracks):
        c = unit_color(unit)
        x, y = tr["x_m"] / scale, tr["y_m"] / scale
        status = tr["status"]
        ax.plot(x, y, color=c, lw=0.9, alpha=0.4, zorder=3)
        conf = status == "confirmed"
        if conf.any():
            xc = np.where(conf, x, np.nan)
            yc = np.where(conf, y, np.nan)
            ax.plot(xc, yc, color=c, lw=2.4, zorder=4)
        dele = status == "deleted"
        if dele.any():
            ax.plot(x[dele], y[dele], "x", color=c, ms=7, mew=1.6, zorder=5)
        n = counts.setdefault(unit, [0, 0])
        n[0] += 1
        n[1] += int(conf.any())
    if smoothed is not None:
        for unit, _, tr in track_groups(smoothed):
            conf = tr["status"] == "confirmed"
            if conf.any():
                ax.plot(np.where(conf, tr["x_m"] / scale, np.nan), np.where(conf, tr["y_m"] / scale, np.nan),
                        color=unit_color(unit), lw=1.0, ls=(0, (2, 1.5)), zorder=6)
    return counts


def view_tracking_single(run):
    tracks = run.tracks()
    if tracks.n == 0:
        raise LeftOut("tracks.csv has no tracks (no track was initiated)")
    truth = run.truth()
    units = run.units()
    smoothed = run.tracks_smoothed()
    traj = trajectory_from_truth(truth)
    fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(14, 6.6), width_ratios=[0.75, 1.25], layout="constrained")
    # Scene overview (km).
    ax0.plot(traj["x_m"] / 1e3, traj["y_m"] / 1e3, color=TRUTH_COLOR, lw=1.5, zorder=6)
    draw_units(ax0, units)
    draw_tracks(ax0, tracks, 1e3)
    ax0.set_aspect("equal", adjustable="datalim")
    ax0.set_xlabel("x, east (km)")
    ax0.set_ylabel("y, north (km)")
    ax0.set_title("scene", fontsize=10)
    # About the trajectory (m).
    ax1.plot(traj["x_m"], traj["y_m"], color="0.55", lw=6, alpha=0.35, zorder=2, solid_capstyle="round")
    ax1.plot(traj["x_m"], traj["y_m"], color=TRUTH_COLOR, lw=1.0, zorder=7)
    ax1.plot(traj["x_m"][:1], traj["y_m"][:1], "o", color=TRUTH_COLOR, ms=5, zorder=7)
    counts = draw_tracks(ax1, tracks, 1.0, smoothed)
    xmin, xmax = traj["x_m"].min(), traj["x_m"].max()
    ymin, ymax = traj["y_m"].min(), traj["y_m"].max()
    for _, _, colour, other in other_targets(run):
        o = trajectory_from_truth(other)
        ax0.plot(o["x_m"] / 1e3, o["y_m"] / 1e3, color=colour, lw=1.5, zorder=6)
        ax1.plot(o["x_m"], o["y_m"], color=colour, lw=1.0, zorder=7)
        ax1.plot(o["x_m"][:1], o["y_m"][:1], "o", color=colour, ms=5, zorder=7)
        xmin, xmax = min(xmin, o["x_m"].min()), max(xmax, o["x_m"].max())
        ymin, ymax = min(ymin, o["y_m"].min()), max(ymax, o["y_m"].max())
    pad = max(0.12 * max(xmax - xmin, ymax - ymin), 50.0)
    # Limits from the truth alone (a stray track must not shrink the view); equal aspect widens them to the box.
    ax1.dataLim = Bbox([[xmin - pad, ymin - pad], [xmax + pad, ymax + pad]])
    ax1.autoscale_view(tight=True)
    ax1.set_aspect("equal", adjustable="datalim")
    ax1.set_xlabel("x, east (m)")
    ax1.set_ylabel("y, north (m)")
    ax1.set_title("about the trajectory (tracks outside are clipped)", fontsize=10)
    handles = [Line2D([], [], color="0.55", lw=6, alpha=0.35, label=first_target_label(run, "truth trajectory (● start)"))]
    handles += target_handles(run, lw=1.0)
    for u in sorted(counts):
        err = run.unit_errors(u) or {}
        rmse = err.get("track", {}).get("rmse_position_m")
        rm = f", RMSE {rmse:.1f} m" if rmse is not None and err.get("track", {}).get("samples", 0) else ""
        handles.append(Line2D([], [], color=unit_color(u), lw=2.4,
                              label=f"unit {u}: {counts[u][0]} tracks, {counts[u][1]} confirmed{rm}"))
    handles += [Line2D([], [], color="0.3", lw=2.4, label="confirmed"),
                Line2D([], [], color="0.3", lw=0.9, alpha=0.4, label="tentative"),
                Line2D([], [], color="0.3", ls="", marker="x", mew=1.6, label="deleted")]
    if smoothed is not None:
        handles.append(Line2D([], [], color="0.3", lw=1.0, ls=(0, (2, 1.5)), label="smoothed (bi_single), confirmed"))
    ax1.legend(handles=handles, loc="best", fontsize=8)
    fig.suptitle("viewTrackingSingle: single-unit Kalman tracks (x/y) of every unit over the truth trajectory")
    return fig


ERROR_COLUMNS = (("range_error_m", "range error (m)", "rmse_range_m", "m"),
                 ("radial_velocity_error_mps", "radial velocity error (m/s)", "rmse_radial_velocity_mps", "m/s"),
                 ("angle_error_deg", "angle error (deg)", "rmse_angle_deg", "°"),
                 ("position_error_m", "position error (m, x/y)", "rmse_position_m", "m"))


def error_series(errors, unit, det, tracks, smoothed, run=None):
    """(metrics.json key, label, errors.csv rows, plot style) of one unit's on-target measurements (with a valid
    angle), track and smoothed track: the rows metrics.json's RMSEs are taken over. With several targets the
    first target's rows, then each other target's measurements in its colour, named."""
    e = errors.where((errors.ints("unit") == unit) & (errors["on_target"] > 0))
    others = other_targets(run) if run is not None else []
    if others:
        e_all = e
        e = e.where(e["target"] == run.target_names()[0])
    series = []
    for source, label, have, kw in (
            ("measurement", "measurements", det is not None, dict(ls="", marker=".", ms=4, color="0.45")),
            ("track", "track", tracks is not None, dict(lw=1.5, color=unit_color(unit))),
            ("track_smoothed", "smoothed track", smoothed is not None, dict(lw=1.2, ls="--", color="black"))):
        if not have:
            continue
        rows = e.where(e["source"] == source)
        if source == "measurement":
            rows = rows.where(np.isfinite(rows["angle_error_deg"]))
        if rows.n:
            # With several targets the unit's RMSEs pool every target: name this target's entry of errors.targets.
            key = f"target:{run.target_names()[0]}:{source}" if others else source
            series.append((key, first_target_label(run, label) if others else label, rows, kw))
    for _, name, colour, _ in others:
        rows = e_all.where((e_all["source"] == "measurement") & (e_all["target"] == name))
        rows = rows.where(np.isfinite(rows["angle_error_deg"]))
        if rows.n:
            series.append((f"target:{name}:measurement", f"measurements: {name}", rows,
                           dict(ls="", marker=".", ms=4, color=colour)))
    return series


def view_errors_single(run):
    truth = run.truth()
    try:
        det = run.detections()
    except LeftOut:
        det = None
    try:
        tracks = run.tracks()
    except LeftOut as e:
        if det is None:
            raise LeftOut(f"{e} and no detections.csv") from None
        tracks = None
    smoothed = run.tracks_smoothed() if tracks is not None else None
    if not run.has("units.csv"):
        raise LeftOut("no units.csv (the unit positions are needed for the errors)")
    units = [u for u in unit_ids(run) if (truth.ints("unit") == u).any()]
    errors = run.errors()
    per_unit = {u: error_series(errors, u, det, tracks, smoothed, run) for u in units}
    if not any(per_unit.values()):
        raise LeftOut("no measurement on target and no confirmed track within "
                      f"{run.definition('on_target_distance_m'):g} m of the truth (nothing to compare)")
    fig, axs = plt.subplots(len(units), 4, figsize=(16, 1.4 + 2.9 * len(units)), squeeze=False, sharex=True,
                            layout="constrained")
    for row, unit in enumerate(units):
        metrics = run.unit_errors(unit) or {}
        series = per_unit[unit]
        for col, (key, ylabel, mkey, unit_s) in enumerate(ERROR_COLUMNS):
            ax = axs[row, col]
            ax.axhline(0, color="0.6", lw=0.8)
            for mname, label, e, kw in series:
                y = e[key]
                if mname.startswith("target:"):  # "target:<name>:<source>": the target's entry of errors.targets
                    _, tname, source = mname.split(":", 2)
                    m = next((t.get(source, {}) for t in metrics.get("targets", []) if t.get("target") == tname), {})
                else:
                    m = metrics.get(mname, {})
                if m.get(mkey) is not None and m.get("samples", 0):
                    rmse = float(m[mkey])
                    fmt = f"{rmse:.3f}" if key == "angle_error_deg" else f"{rmse:.2f}"
                    text = f"{label}: RMSE {fmt} {unit_s}"
                else:
                    text = f"{label} (no RMSE in metrics.json)"
                order = np.argsort(e["time_s"], kind="stable")
                ax.plot(e["time_s"][order], y[order], label=text, **kw)
            if series:
                ys = np.abs(np.concatenate([s[2][key] for s in series]))
                lim = max(float(np.percentile(ys, 99)) * 1.25, 1e-3)
                ax.set_ylim(0 if key == "position_error_m" else -lim, lim)
                ax.legend(loc="upper right", fontsize=7.5)
            else:
                ax.text(0.5, 0.5, "no on-target measurement or confirmed track", transform=ax.transAxes,
                        ha="center", fontsize=8.5)
            ax.set_ylabel(ylabel)
            if col == 0:
                ax.set_title(f"unit {unit}", loc="left", fontsize=10, fontweight="bold")
    for col in range(4):
        axs[-1, col].set_xlabel("time (s)")
    fig.suptitle("viewErrorsSingle: single-unit errors vs truth over time (tracks: nearest confirmed within "
                 f"{run.definition('on_target_distance_m'):g} m; measurements: on target; RMSE from metrics.json; "
                 "y clipped at 1.25 x the 99th percentile)")
    return fig
