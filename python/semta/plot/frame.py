"""The saved frame (run.h5 /frame: the cubes of one unit's frame, with its
axes, truth and measurements) and the range-Doppler drawing the cube views
share: images with peak-held range bins, truth and measurement marks, the zoom
about the truth."""
import numpy as np
import matplotlib.pyplot as plt
from matplotlib.lines import Line2D
from matplotlib.patches import Rectangle

from .readers import LeftOut, text_attr, wrap_velocity
from .style import MEAS_MARK, TRUTH_MARK, color_limits, db10, peak_hold


CUBE_DATASETS = ("rx_signal", "rx_sum", "correlation_spectrum", "range_cube", "rd_power", "incoherent_power",
                 "hit_mask", "detection_map")


def missing_frame_reason(run):
    unit = run.get("simulation", "saved_unit")
    frame = run.get("simulation", "saved_frame")
    what = f"run.h5 has no saved frame (saved_unit = {unit}, saved_frame = {frame})"
    try:
        t = run.truth()
        sel = (t.ints("unit") == int(unit)) & (t.ints("frame") == int(frame))
        frames = int(t.ints("frame")[t.ints("unit") == int(unit)].max()) + 1 if (t.ints("unit") == int(unit)).any() \
            else 0
    except (LeftOut, TypeError, ValueError):
        return what
    if frames == 0:
        return f"{what}: the run has no unit {unit}"
    if not sel.any():
        return f"{what}: the run has {frames} frames per unit"
    # What the engine did with the frame: run.h5 /frames records "skipped" for fast_simulation.
    frames_rec = run.h5().get("frames")
    if frames_rec is not None and "integration" in frames_rec:
        sel_f = (frames_rec["unit"][()].astype(np.int64) == int(unit)) & \
            (frames_rec["frame"][()].astype(np.int64) == int(frame))
        done = [text_attr(x) for x in frames_rec["integration"][()][sel_f]]
        if done == ["skipped"]:
            snr = float(t["snr_db"][sel][0])
            min_snr = float(run.get("radar", "min_SNR"))
            return f"{what}: skipped by fast_simulation (truth SNR {snr:.1f} dB < min_SNR {min_snr:g} dB)"
    return f"{what}: the frame was not processed"


class SavedFrame:
    """The frame run.h5 keeps (/frame), with its truth and measurements."""

    def __init__(self, run, need):
        f = run.h5()
        if "frame" not in f:
            raise LeftOut(missing_frame_reason(run))
        g = f["frame"]
        if not any(name in g for name in CUBE_DATASETS):
            why = "reduce_mat = true" if run.get("simulation", "reduce_mat", default=False) else "none were saved"
            raise LeftOut(f"run.h5 has no cubes ({why})")
        for name in need:
            if name not in g:
                raise LeftOut(f"run.h5 has no /frame/{name}")
        self.run = run
        self.group = g
        self.unit = int(g.attrs["unit"])
        self.frame = int(g.attrs["frame"])
        self.cpi = int(g.attrs.get("cpi", 0))
        self.integration = text_attr(g.attrs.get("integration", "?"))
        self.steer_deg = float(g.attrs.get("steer_angle_deg", float("nan")))
        axes = f["axes"]
        self.range_m = axes["range_m"][()]
        self.fast_time_s = axes["fast_time_s"][()]
        self.velocity_mps = axes["velocity_mps"][()]
        self.range_frequency_hz = axes["range_frequency_hz"][()]
        self.truth = None
        try:
            t = run.truth()
            sel = (t.ints("unit") == self.unit) & (t.ints("frame") == self.frame)
            if sel.any():
                self.truth = {k: float(v[sel][0]) for k, v in t.cols.items() if k != "target"}
        except LeftOut:
            pass
        self.measurements = None
        try:
            d = run.detections()
            self.measurements = d.where((d.ints("unit") == self.unit) & (d.ints("frame") == self.frame))
        except LeftOut:
            pass

    def data(self, name):
        a = self.group[name][()]
        if not np.all(np.isfinite(a)):
            raise LeftOut(f"run.h5 /frame/{name} holds NaN or inf")
        return a

    def power(self, name):
        p = self.data(name)
        p = np.abs(p) ** 2 if np.iscomplexobj(p) else np.asarray(p, float)
        if not np.any(p > 0):
            raise LeftOut(f"run.h5 /frame/{name} is all zero")
        return p

    @property
    def time_s(self):
        return self.truth["time_s"] if self.truth else float("nan")

    def label(self):
        t = f", t = {self.time_s:.3f} s" if self.truth else ""
        return f"unit {self.unit}, frame {self.frame}{t}, {self.integration} frame, beam {self.steer_deg:+.1f}°"

    def truth_range_m(self):
        return self.truth["range_m"] if self.truth else None

    def truth_velocity_mps(self):
        """Truth radial velocity folded into the Doppler axis' unambiguous interval."""
        if not self.truth:
            return None, False
        v = self.truth["radial_velocity_mps"]
        w = float(wrap_velocity(v, self.run.unambiguous_velocity_mps))
        return w, abs(w - v) > 1e-6

    def range_window(self, half_bins=40):
        """Range-bin slice about the truth (else the strongest cell)."""
        n = self.range_m.size
        dr = self.run.range_bin_m
        r = self.truth_range_m()
        if r is None:
            p = self.power("rd_power") if "rd_power" in self.group else self.power("range_cube")
            centre = int(np.unravel_index(np.argmax(p), p.shape)[1])
        else:
            centre = int(round((r - self.range_m[0]) / dr))
        centre = min(max(centre, 0), n - 1)
        lo = max(0, centre - half_bins)
        hi = min(n, lo + 2 * half_bins + 1)
        lo = max(0, hi - 2 * half_bins - 1)
        return slice(lo, hi)


def image_extent(x, y, nx_cols=None, pool=1):
    """imshow extent (cell edges) of an image with column centres x (before pooling) and row centres y."""
    dx = x[1] - x[0] if x.size > 1 else 1.0
    dy = y[1] - y[0] if y.size > 1 else 1.0
    ncols = nx_cols if nx_cols is not None else x.size
    left = x[0] - dx / 2
    right = left + ncols * pool * dx
    return [left, right, y[0] - dy / 2, y[-1] + dy / 2]


def rd_image(ax, fr, p_db, vlim, r_slice=None, v_rows=None, pooled=True):
    """Range-Doppler power image, range in km, velocity increasing upward. Returns the image."""
    v = fr.velocity_mps
    img = p_db
    order = np.argsort(v, kind="stable")  # rows are fftshifted Doppler; velocity falls with the row
    v = v[order]
    img = img[order]
    r = fr.range_m
    if r_slice is not None:
        r = r[r_slice]
        img = img[:, r_slice]
    if v_rows is not None:
        v = v[v_rows]
        img = img[v_rows]
    pool = 1
    if pooled:
        img, pool = peak_hold(img)
    ext = image_extent(r / 1e3, v, img.shape[1], pool)
    im = ax.imshow(img, origin="lower", aspect="auto", extent=ext, vmin=vlim[0], vmax=vlim[1],
                   interpolation="nearest")
    ax.set_xlim(r[0] / 1e3 - (r[1] - r[0]) / 2e3, r[-1] / 1e3 + (r[1] - r[0]) / 2e3)
    ax.set_ylim(ext[2], ext[3])
    ax.set_xlabel("range (km)")
    ax.set_ylabel("radial velocity (m/s, + receding)")
    ax.grid(False)
    return im, pool


def edge_ticks(ax, x=None, y=None, color=TRUTH_MARK):
    """Mark a coordinate with short ticks at the panel edges, leaving the data under it visible."""
    kw = dict(color=color, lw=3, solid_capstyle="butt", zorder=6)
    if x is not None:
        tr = ax.get_xaxis_transform()
        ax.plot([x, x], [0, 0.07], transform=tr, **kw)
        ax.plot([x, x], [0.93, 1], transform=tr, **kw)
    if y is not None:
        tr = ax.get_yaxis_transform()
        ax.plot([0, 0.05], [y, y], transform=tr, **kw)
        ax.plot([0.95, 1], [y, y], transform=tr, **kw)


def mark_frame(ax, fr, mask=None, zoom=False):
    """Declared cells, the frame's clustered measurements and the truth on a range-Doppler image.
    Returns legend handles."""
    handles = []
    v_axis = fr.velocity_mps
    dr_km = fr.run.range_bin_m / 1e3
    dv = fr.run.velocity_bin_mps
    if mask is not None and mask.any():
        rows, cols = np.nonzero(mask)
        rk = fr.range_m[cols] / 1e3
        vv = v_axis[rows]
        x0, x1 = ax.get_xlim()
        y0, y1 = ax.get_ylim()
        inside = (rk >= x0) & (rk <= x1) & (vv >= y0) & (vv <= y1)
        label = f"declared cells after {fr.integration} integration ({int(mask.sum())})"
        if zoom and inside.sum() <= 400:
            for a, b in zip(rk[inside], vv[inside]):
                ax.add_patch(Rectangle((a - dr_km / 2, b - dv / 2), dr_km, dv, fill=False, ec="white", lw=1.0,
                                       zorder=3))
        elif not zoom:
            ax.scatter(rk[inside], vv[inside], s=22, marker="s", facecolors="none", edgecolors="white", lw=0.9,
                       zorder=3)
        handles.append(Line2D([], [], ls="", marker="s", mfc="none", mec="white", mew=1.0, ms=8, label=label))
    m = fr.measurements
    if m is not None and m.n:
        ax.scatter(m["range_m"] / 1e3, wrap_velocity(m["radial_velocity_mps"], fr.run.unambiguous_velocity_mps),
                   s=70 if zoom else 110, marker="+", c=MEAS_MARK, lw=1.4, zorder=5)
        handles.append(Line2D([], [], ls="", marker="+", color=MEAS_MARK, mew=1.6, ms=9,
                              label=f"measurements of the frame ({m.n})"))
    r = fr.truth_range_m()
    if r is not None:
        v, aliased = fr.truth_velocity_mps()
        tag = " (velocity aliased)" if aliased else ""
        if zoom:
            edge_ticks(ax, r / 1e3, v)
            handles.append(Line2D([], [], color=TRUTH_MARK, lw=3,
                                  label="truth (○ on the full view, ticks at the edges of the zoom)" + tag))
        else:
            ax.scatter([r / 1e3], [v], s=260, marker="o", facecolors="none", edgecolors=TRUTH_MARK, lw=1.8, zorder=4)
            handles.append(Line2D([], [], ls="", marker="o", mfc="none", mec=TRUTH_MARK, mew=1.8, ms=11,
                                  label="truth" + tag))
    return handles


def shade_outside_limits(ax, run, fr):
    lim = run.get("radar", "rng_limits")
    if not lim:
        return
    r0 = fr.range_m[0] / 1e3
    r1 = fr.range_m[-1] / 1e3
    kw = dict(facecolor="black", alpha=0.45, lw=0, zorder=2)
    if lim[0] / 1e3 > r0:
        ax.axvspan(r0 - 1, lim[0] / 1e3, **kw)
    if lim[1] / 1e3 < r1:
        ax.axvspan(lim[1] / 1e3, r1 + 1, **kw)
    ax.text(0.01, 0.015, "shaded: outside rng_limits (not tested)", transform=ax.transAxes, color="white",
            fontsize=8, va="bottom", ha="left", zorder=6)


def doppler_rows_about_truth(fr, half=12):
    v = np.sort(fr.velocity_mps)
    tv, _ = fr.truth_velocity_mps()
    if tv is None:
        return None
    c = int(np.argmin(np.abs(v - tv)))
    lo = max(0, c - half)
    hi = min(v.size, lo + 2 * half + 1)
    lo = max(0, hi - 2 * half - 1)
    return slice(lo, hi)


def rd_figure(run, fr, p, what, cbar_label, mask):
    p_db = db10(p)
    vlim = color_limits(p_db)
    fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(13, 5.6), width_ratios=[1.5, 1], layout="constrained")
    im, pool = rd_image(ax0, fr, p_db, vlim)
    shade_outside_limits(ax0, run, fr)
    mark_frame(ax0, fr, mask)
    held = f" (each pixel: max over {pool} range bins)" if pool > 1 else ""
    ax0.set_title(f"all range bins{held}", fontsize=10)
    rs = fr.range_window(32)
    rd_image(ax1, fr, p_db, vlim, r_slice=rs, v_rows=doppler_rows_about_truth(fr), pooled=False)
    handles = mark_frame(ax1, fr, mask, zoom=True)
    ax1.set_title("about the truth (every cell)", fontsize=10)
    x0, x1 = ax1.get_xlim()
    y0, y1 = ax1.get_ylim()
    ax0.add_patch(Rectangle((x0, y0), x1 - x0, y1 - y0, fill=False, ec="white", lw=0.8, ls="--", zorder=4))
    cb = fig.colorbar(im, ax=[ax0, ax1], shrink=0.95, pad=0.01)
    cb.set_label(cbar_label)
    if handles:
        fig.legend(handles=handles, loc="outside lower center", ncols=len(handles), facecolor="#404040",
                   edgecolor="none", labelcolor="white", framealpha=0.9)
    fig.suptitle(f"{what}\n{fr.label()}")
    return fig


def shown_pulse(n_p):
    """The pulse drawn alone: the middle one, where the Doppler window (applied to the stored spectrum
    and range cube) is near 1."""
    return n_p // 2
