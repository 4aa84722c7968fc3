"""The target model and the scene: the RCS tables over frequency and aspect
(run.h5 /rcs) and the trajectory seen from above with the units."""
import math

import numpy as np
import matplotlib.pyplot as plt

from .readers import LeftOut, trajectory_from_truth
from .style import TRUTH_COLOR, unit_color
from .targets import first_target_label, other_targets


def rcs_tables(run):
    f = run.h5()
    if "rcs" not in f:
        raise LeftOut("run.h5 has no /rcs tables")
    g = f["rcs"]
    freq = g["freq_hz"][()]
    aspect = g["aspect_deg"][()]
    table = g["rcs_dbsm"][()]
    if freq.size == 0 or aspect.size == 0 or table.shape != (aspect.size, freq.size):
        raise LeftOut(f"run.h5 /rcs tables are empty or mis-shaped ({table.shape} vs {aspect.size} x {freq.size})")
    return freq, aspect, table


def rcs_reference_lines(ax, run):
    rcs = run.get("target", "rcs", default={})
    if "ave_rcs" in rcs:
        ax.axhline(float(rcs["ave_rcs"]), color="0.3", ls="--", lw=1, label=f"ave_rcs {float(rcs['ave_rcs']):g} dBsm")


def view_rcs_freq(run):
    freq, aspect, table = rcs_tables(run)
    fig, ax = plt.subplots(figsize=(9, 5), layout="constrained")
    wanted = [(90.0, "broadside"), (45.0, ""), (0.0, "nose-on")]
    for i, (a, name) in enumerate(wanted):
        k = int(np.argmin(np.abs(((aspect - a) + 180) % 360 - 180)))
        label = f"aspect {aspect[k]:g}°" + (f" ({name})" if name else "")
        ax.plot(freq / 1e9, table[k], lw=1.6 if i == 0 else 1.2, color=f"C{i}", label=label)
    rcs_reference_lines(ax, run)
    f_c = float(run.get("radar", "f_c"))
    bw = float(run.get("radar", "bw", default=0.0))
    ax.axvspan((f_c - bw / 2) / 1e9, (f_c + bw / 2) / 1e9, color="0.5", alpha=0.15, lw=0,
               label=f"radar band f_c ± bw/2 ({bw / 1e6:g} MHz)")
    ax.set_xlabel("frequency (GHz)")
    ax.set_ylabel("RCS (dBsm)")
    ax.set_xlim(freq[0] / 1e9, freq[-1] / 1e9)
    model = run.get("target", "rcs", "rcs_model", default="?")
    spec = "with" if run.get("target", "rcs", "specular_on", default=False) else "without"
    ax.set_title(f"viewRCSFreq: target RCS over frequency (rcs_model = {model}, {spec} specular term)")
    ax.legend(loc="best")
    return fig


def aspects_seen(run):
    """Per unit, the aspect (deg, 0 nose-on, 90 broadside: target's left) of the line of sight to the unit, as
    the engine computed it (run.h5 /truth/aspect_deg)."""
    t = run.h5()["truth"]
    if "aspect_deg" not in t:
        raise LeftOut("run.h5 has no /truth/aspect_deg")
    unit = t["unit"][()].astype(np.int64)
    aspect = t["aspect_deg"][()]
    return {int(u): aspect[unit == u] for u in np.unique(unit)}


def view_rcs_ang(run):
    freq, aspect, table = rcs_tables(run)
    k = freq.size // 2
    curve = table[:, k]
    try:
        seen = aspects_seen(run)
    except LeftOut:
        seen = {}
    fig = plt.figure(figsize=(13, 5.2), layout="constrained")
    gs = fig.add_gridspec(1, 2, width_ratios=[1.7, 1])
    ax = fig.add_subplot(gs[0])
    ax.plot(aspect, curve, lw=0.9, color="black", label=f"RCS at {freq[k] / 1e9:.4g} GHz")
    rcs_reference_lines(ax, run)
    lo = max(np.floor((curve.max() - 50) / 10) * 10, np.floor((curve.min() - 5) / 10) * 10)
    for unit, a in seen.items():
        lo_a, hi_a = float(a.min()), float(a.max())
        if hi_a - lo_a > 180:  # the interval wraps through 0
            a = (a + 180) % 360 - 180
            lo_a, hi_a = float(a.min()), float(a.max())
        label = f"aspects seen by unit {unit} ({lo_a % 360:.1f}°–{hi_a % 360:.1f}°)"
        if hi_a - lo_a < 1.0:  # visible even when the aspect hardly changes
            mid = 0.5 * (lo_a + hi_a)
            lo_a, hi_a = mid - 0.5, mid + 0.5
        for shift in (0, 360):
            if lo_a + shift <= 360 and hi_a + shift >= 0:
                ax.axvspan(lo_a + shift, hi_a + shift, color=unit_color(unit), alpha=0.25, lw=0, label=label)
                label = None
    ax.set_ylim(lo, curve.max() + 5)
    ax.set_xlim(0, 360)
    ax.set_xticks(np.arange(0, 361, 45))
    ax.set_xlabel("aspect (deg; 0 nose-on, 90 and 270 broadside)")
    ax.set_ylabel("RCS (dBsm)")
    ax.legend(loc="lower right", ncols=2)
    ax.set_title("Cartesian (shaded: aspects of the line of sight to each unit during the run)", fontsize=10)
    pax = fig.add_subplot(gs[1], projection="polar")
    theta = np.radians(np.append(aspect, aspect[0] + 360))
    pax.plot(theta, np.append(curve, curve[0]), lw=0.8, color="black")
    pax.set_rlim(lo, curve.max() + 2)
    pax.set_theta_zero_location("E")
    pax.set_title("polar (nose at 0°; radius dBsm)", fontsize=10)
    pax.tick_params(labelsize=8)
    fig.suptitle(f"viewRCSAng: target RCS over aspect at the table's centre frequency {freq[k] / 1e9:.4g} GHz")
    return fig


def draw_units(ax, units, scale=1e3, arrow_len=None):
    for i in range(units.n):
        unit = int(units["unit"][i])
        x, y = units["x_m"][i] / scale, units["y_m"][i] / scale
        b = math.radians(units["boresight_deg"][i])
        ax.plot([x], [y], marker="^", ms=10, color=unit_color(unit), mec="black", ls="", zorder=5)
        ax.annotate(f"unit {unit}", (x, y), textcoords="offset points", xytext=(-8, -16), ha="right",
                    fontsize=9)
        if arrow_len:
            ax.annotate("", xy=(x + arrow_len * math.cos(b), y + arrow_len * math.sin(b)), xytext=(x, y),
                        arrowprops=dict(arrowstyle="->", color=unit_color(unit), lw=1.2))


def nice_step(x):
    """1, 2 or 5 times a power of ten, at least x."""
    e = 10 ** math.floor(math.log10(x))
    for m in (1, 2, 5, 10):
        if m * e >= x:
            return m * e
    return 10 * e


def view_traj(run):
    truth = run.truth()
    traj = trajectory_from_truth(truth)
    units = run.units()
    fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(13, 5.6), width_ratios=[1, 1.1], layout="constrained")
    ax0.plot(traj["x_m"] / 1e3, traj["y_m"] / 1e3, color=TRUTH_COLOR, lw=2,
             label=first_target_label(run, "target trajectory (truth)"))
    ax0.plot(traj["x_m"][:1] / 1e3, traj["y_m"][:1] / 1e3, "o", color=TRUTH_COLOR, ms=5, label="start")
    xs, ys = traj["x_m"], traj["y_m"]
    for _, name, colour, other in other_targets(run):
        o = trajectory_from_truth(other)
        ax0.plot(o["x_m"] / 1e3, o["y_m"] / 1e3, color=colour, lw=2, label=f"target trajectory (truth): {name}")
        ax0.plot(o["x_m"][:1] / 1e3, o["y_m"][:1] / 1e3, "o", color=colour, ms=5)
        ax1.plot(o["x_m"], o["y_m"], color=colour, lw=1.6, zorder=2, label=name)
        xs, ys = np.r_[xs, o["x_m"]], np.r_[ys, o["y_m"]]
    span = max(np.ptp(np.r_[units["x_m"], xs]), np.ptp(np.r_[units["y_m"], ys]), 1.0) / 1e3
    draw_units(ax0, units, arrow_len=0.12 * span)
    for i in range(units.n):
        j = int(np.argmin(np.abs(traj["time_s"] - traj["time_s"][0])))
        ax0.plot([units["x_m"][i] / 1e3, traj["x_m"][j] / 1e3], [units["y_m"][i] / 1e3, traj["y_m"][j] / 1e3],
                 color=unit_color(int(units["unit"][i])), lw=0.6, ls=":")
    ax0.set_aspect("equal", adjustable="datalim")
    ax0.set_xlabel("x, east (km)")
    ax0.set_ylabel("y, north (km)")
    ax0.set_title("scene (units: ▲ with boresight; dotted: line of sight at start)", fontsize=10)
    ax0.legend(loc="best")
    sc = ax1.scatter(traj["x_m"], traj["y_m"], c=traj["time_s"], s=8, cmap="plasma", zorder=3)
    ax1.plot(traj["x_m"], traj["y_m"], color="0.6", lw=0.8, zorder=2)
    duration = float(traj["time_s"][-1] - traj["time_s"][0])
    if duration > 0:
        step = nice_step(duration / 6)
        for t in np.arange(math.ceil(traj["time_s"][0] / step) * step, traj["time_s"][-1], step):
            j = int(np.argmin(np.abs(traj["time_s"] - t)))
            ax1.plot(traj["x_m"][j], traj["y_m"][j], "o", ms=5, mfc="white", mec="black", zorder=5)
            ax1.annotate(f"{t:g} s", (traj["x_m"][j], traj["y_m"][j]), textcoords="offset points", xytext=(8, -4),
                         fontsize=8.5)
    ax1.set_aspect("equal", adjustable="datalim")
    ax1.set_xlabel("x, east (m)")
    ax1.set_ylabel("y, north (m)")
    alt = float(np.median(traj["z_m"]))
    speed = float(np.median(np.hypot(traj["vx_mps"], traj["vy_mps"])))
    ax1.set_title(f"trajectory (altitude {alt:g} m, median speed {speed:.1f} m/s)", fontsize=10)
    fig.colorbar(sc, ax=ax1, label="time (s)", shrink=0.9)
    if other_targets(run):
        ax1.legend(loc="best", fontsize=8)
        fig.suptitle(f"viewTraj: top-down view of the {len(run.target_names())} targets' trajectories and the radar "
                     "units (right: the first target coloured by time)")
        return fig
    model = run.get("target", "trajectory", "model", default="?")
    fig.suptitle(f"viewTraj: top-down view of the target trajectory (model = {model}) and the radar units")
    return fig
