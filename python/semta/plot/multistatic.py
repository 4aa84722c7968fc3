"""The multistatic views: the units' primary tracks and the fused track over the
truth with their uncertainty ellipses, and the multistatic errors and NEES over
time (tracks_multi.csv, metrics.json "multistatic")."""
import numpy as np
import matplotlib.pyplot as plt
from matplotlib.lines import Line2D
from matplotlib.transforms import Bbox

from .readers import trajectory_from_truth, unit_ids
from .style import MULTI_COLOR, TRUTH_COLOR, unit_color


def truth_interpolator(truth):
    """Truth x, y, vx, vy at any time, interpolated over every unit's truth rows (all on one trajectory)."""
    order = np.argsort(truth["time_s"], kind="stable")
    t = truth["time_s"][order]
    cols = {k: truth[k][order] for k in ("x_m", "y_m", "vx_mps", "vy_mps")}
    return lambda times: {k: np.interp(times, t, v) for k, v in cols.items()}


def primary_tracks(tracks, unit):
    """Per frame, the unit's confirmed track with the most associated records so far (the fusion's input,
    host/multi primary_records): frame -> row index."""
    u = tracks.where(tracks.ints("unit") == unit)
    seen, best = {}, {}
    for j in range(u.n):
        k = int(u["track"][j])
        seen[k] = seen.get(k, 0) + 1
        if u["status"][j] != "confirmed":
            continue
        f = int(u["frame"][j])
        if f not in best or seen[k] > best[f][1] or (seen[k] == best[f][1] and k < best[f][2]):
            best[f] = (j, seen[k], k)
    frames = sorted(best)
    return u, np.array([best[f][0] for f in frames], dtype=int)


def ellipse_points(cxx, cyy, cxy, sigmas=2.0, n=64):
    vals, vecs = np.linalg.eigh(np.array([[cxx, cxy], [cxy, cyy]]))
    a = np.linspace(0, 2 * np.pi, n)
    circle = np.stack([np.cos(a), np.sin(a)])
    return vecs @ (sigmas * np.sqrt(np.maximum(vals, 0))[:, None] * circle)


def view_tracking_multi(run):
    multi = run.tracks_multi()
    truth = run.truth()
    units = run.units()
    tracks = run.tracks() if run.has("tracks.csv") else None
    traj = trajectory_from_truth(truth)
    at = truth_interpolator(truth)
    fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(14, 6.6), width_ratios=[1.0, 1.0], layout="constrained")
    # The trajectory, the units' primary tracks and the multistatic track (m).
    ax0.plot(traj["x_m"], traj["y_m"], color="0.55", lw=6, alpha=0.35, zorder=2, solid_capstyle="round")
    ax0.plot(traj["x_m"], traj["y_m"], color=TRUTH_COLOR, lw=1.0, zorder=7)
    handles = [Line2D([], [], color="0.55", lw=6, alpha=0.35, label="truth trajectory")]
    mse = run.multistatic_errors()
    if tracks is not None:
        for u in unit_ids(run):
            tu, rows = primary_tracks(tracks, u)
            if len(rows):
                ax0.plot(tu["x_m"][rows], tu["y_m"][rows], color=unit_color(u), lw=1.0, zorder=4)
                e = next((x for x in mse.get("units", []) if x.get("unit") == u), {})
                rm = f", RMSE {e['rmse_position_m']:.2f} m" if e.get("samples") else ""
                handles.append(Line2D([], [], color=unit_color(u), lw=1.0, label=f"unit {u} primary track{rm}"))
    ax0.plot(multi["x_m"], multi["y_m"], color=MULTI_COLOR, lw=2.2, zorder=8)
    tr = mse.get("track", {})
    rm = f", RMSE {tr['rmse_position_m']:.2f} m" if tr.get("samples") else ""
    handles.append(Line2D([], [], color=MULTI_COLOR, lw=2.2, label=f"multistatic track ({mse.get('fusion', '?')}"
                          f"{', bidirectional' if mse.get('bidirectional') else ''}){rm}"))
    xmin, xmax = traj["x_m"].min(), traj["x_m"].max()
    ymin, ymax = traj["y_m"].min(), traj["y_m"].max()
    pad = max(0.12 * max(xmax - xmin, ymax - ymin), 50.0)
    ax0.dataLim = Bbox([[xmin - pad, ymin - pad], [xmax + pad, ymax + pad]])
    ax0.autoscale_view(tight=True)
    ax0.set_aspect("equal", adjustable="datalim")
    ax0.set_xlabel("x, east (m)")
    ax0.set_ylabel("y, north (m)")
    ax0.legend(handles=handles, loc="best", fontsize=8)
    ax0.set_title("tracks about the trajectory", fontsize=10)
    # Why fusion gains: at the middle of the run, each unit's estimate and its 2-sigma ellipse (long across
    # its line of sight) and the fused one, relative to the truth.
    k = multi.n // 2
    t0 = multi["time_s"][k]
    tt = at(np.array([t0]))
    ax1.plot([0], [0], "+", color=TRUTH_COLOR, ms=14, mew=2, zorder=9, label="truth")
    if tracks is not None:
        for u in unit_ids(run):
            tu, rows = primary_tracks(tracks, u)
            if not len(rows):
                continue
            j = rows[np.argmin(np.abs(tu["time_s"][rows] - t0))]
            dx, dy = tu["x_m"][j] - tt["x_m"][0], tu["y_m"][j] - tt["y_m"][0]
            # tracks.csv holds no x-y covariance: the unit's ellipse is drawn with the cross term of a
            # range/cross-range error along and across its line of sight (the long axis across it).
            ui = int(np.nonzero(units.ints("unit") == u)[0][0])
            los = np.array([tt["x_m"][0] - units["x_m"][ui], tt["y_m"][0] - units["y_m"][ui]])
            los /= np.linalg.norm(los)
            vx, vy = tu["var_x"][j], tu["var_y"][j]
            c, s_ = los
            # var_x = a c^2 + b s^2, var_y = a s^2 + b c^2 for along (a) and across (b) variances.
            det = c ** 4 - s_ ** 4
            if abs(det) > 1e-6:
                a = (vx * c * c - vy * s_ * s_) / det
                b = (vy * c * c - vx * s_ * s_) / det
                a, b = max(a, 0.0), max(b, 0.0)
                cxy = (a - b) * c * s_
            else:
                cxy = 0.0
            e = ellipse_points(vx, vy, cxy)
            ax1.plot(dx, dy, "o", color=unit_color(u), ms=6, zorder=8, label=f"unit {u} track")
            ax1.plot(dx + e[0], dy + e[1], color=unit_color(u), lw=1.0)
            ax1.annotate("", xy=(dx + 6 * los[0], dy + 6 * los[1]), xytext=(dx, dy),
                         arrowprops=dict(arrowstyle="->", color=unit_color(u), lw=0.8))
    e = ellipse_points(multi["var_x"][k], multi["var_y"][k], multi["cov_xy"][k])
    fx, fy = multi["x_m"][k] - tt["x_m"][0], multi["y_m"][k] - tt["y_m"][0]
    ax1.plot(fx, fy, "s", color=MULTI_COLOR, ms=7, zorder=10, label=f"multistatic ({int(multi['units'][k])} units)")
    ax1.plot(fx + e[0], fy + e[1], color=MULTI_COLOR, lw=2.0, zorder=10)
    ax1.set_aspect("equal", adjustable="datalim")
    ax1.set_xlabel("x error (m)")
    ax1.set_ylabel("y error (m)")
    ax1.legend(loc="best", fontsize=8)
    ax1.set_title(f"estimates at t = {t0:.2f} s relative to the truth, 2-sigma ellipses (arrows: line of sight)",
                  fontsize=10)
    fig.suptitle("viewTrackingMulti: multistatic fusion of the units' tracks and the multistatic track")
    return fig


def view_errors_multi(run):
    multi = run.tracks_multi()
    truth = run.truth()
    tracks = run.tracks() if run.has("tracks.csv") else None
    at = truth_interpolator(truth)
    mse = run.multistatic_errors()
    tt = at(multi["time_s"])
    ex, ey = multi["x_m"] - tt["x_m"], multi["y_m"] - tt["y_m"]
    ev = np.hypot(multi["vx_mps"] - tt["vx_mps"], multi["vy_mps"] - tt["vy_mps"])
    fig, axs = plt.subplots(4, 1, figsize=(13, 12), sharex=True, layout="constrained")
    tr = mse.get("track", {})
    for u in unit_ids(run) if tracks is not None else []:
        tu, rows = primary_tracks(tracks, u)
        if not len(rows):
            continue
        ut = at(tu["time_s"][rows])
        e = next((x for x in mse.get("units", []) if x.get("unit") == u), {})
        lab = f"unit {u}" + (f": RMSE {e['rmse_position_m']:.2f} m" if e.get("samples") else "")
        axs[0].plot(tu["time_s"][rows], np.hypot(tu["x_m"][rows] - ut["x_m"], tu["y_m"][rows] - ut["y_m"]),
                    color=unit_color(u), lw=0.9, label=lab)
        labv = f"unit {u}" + (f": RMSE {e['rmse_velocity_mps']:.2f} m/s" if e.get("samples") else "")
        axs[1].plot(tu["time_s"][rows], np.hypot(tu["vx_mps"][rows] - ut["vx_mps"], tu["vy_mps"][rows] - ut["vy_mps"]),
                    color=unit_color(u), lw=0.9, label=labv)
    lab = "multistatic" + (f": RMSE {tr['rmse_position_m']:.2f} m" if tr.get("samples") else "")
    axs[0].plot(multi["time_s"], np.hypot(ex, ey), color=MULTI_COLOR, lw=1.8, label=lab)
    axs[0].set_yscale("log")
    axs[0].set_ylabel("position error (m)")
    axs[0].legend(loc="upper right", fontsize=8)
    labv = "multistatic" + (f": RMSE {tr['rmse_velocity_mps']:.2f} m/s" if tr.get("samples") else "")
    axs[1].plot(multi["time_s"], ev, color=MULTI_COLOR, lw=1.8, label=labv)
    axs[1].set_yscale("log")
    axs[1].set_ylabel("ground velocity error (m/s)")
    axs[1].legend(loc="upper right", fontsize=8)
    # Position NEES (2 degrees of freedom) of the multistatic track from tracks_multi.csv's 2x2 covariance.
    det = multi["var_x"] * multi["var_y"] - multi["cov_xy"] ** 2
    ok = det > 0
    nees = np.full(multi.n, np.nan)
    nees[ok] = (multi["var_y"][ok] * ex[ok] ** 2 - 2 * multi["cov_xy"][ok] * ex[ok] * ey[ok] +
                multi["var_x"][ok] * ey[ok] ** 2) / det[ok]
    axs[2].plot(multi["time_s"], nees, color=MULTI_COLOR, lw=0.9, label="multistatic, position NEES")
    axs[2].axhline(2, color="0.3", ls="--", lw=1, label="2: consistent (chi-square, 2 dof)")
    if tr.get("nees", {}).get("samples"):
        axs[2].axhline(tr["nees"]["mean_position"], color=MULTI_COLOR, ls=":", lw=1.2,
                       label=f"mean {tr['nees']['mean_position']:.2f} (metrics.json)")
    for e in mse.get("units", []):
        if e.get("nees", {}).get("samples"):
            axs[2].axhline(e["nees"]["mean_position"], color=unit_color(int(e["unit"])), ls=":", lw=1.0,
                           label=f"unit {e['unit']} mean {e['nees']['mean_position']:.2f}")
    axs[2].set_yscale("log")
    axs[2].set_ylabel("NEES")
    axs[2].legend(loc="upper right", fontsize=7.5, ncol=2)
    axs[3].step(multi["time_s"], multi["units"], where="mid", color=MULTI_COLOR, lw=1.4)
    coasted = multi["status"] == "coasted"
    if coasted.any():
        axs[3].plot(multi["time_s"][coasted], multi["units"][coasted], "x", color="black", label="coasted")
        axs[3].legend(loc="lower right", fontsize=8)
    axs[3].set_ylabel("units fused")
    axs[3].set_xlabel("time (s)")
    axs[3].set_ylim(-0.2, max(float(np.nanmax(multi["units"])), 1) + 0.5)
    fig.suptitle("viewErrorsMulti: multistatic errors vs truth over time beside each unit's primary track "
                 f"({mse.get('frames_without_fused_point', 0)} frames without a fused point)")
    return fig
