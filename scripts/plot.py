#!/usr/bin/env python3
"""Figures of a semta run directory: the seed's RadarScenario view* methods.

    python3 scripts/plot.py RUN_DIR [--only NAME ...] [--format png|svg|pdf ...]

One figure per view method, written to RUN_DIR/figures/<Name>.<fmt> for every
format (default: the scene's [simulation] save_format). A figure the run
cannot have (no run.h5, no cubes, a binary frame, no tracks.csv, ...) is left
out with one line on stdout saying why. Exit 0 when everything that could be
drawn was written, 1 when drawing a figure failed, 2 when RUN_DIR is not a run
directory, one of its files is truncated or corrupt (named in one line), or an
argument is unknown, 3 when numpy, h5py or matplotlib is missing, 130 on
SIGINT/SIGTERM (the figure being written is removed, no traceback).

The run directory is the one host/io/run_writer.cpp and host/io/run_h5.cpp
write (the design's "Run directory" contract); docs/figures.md describes each
figure and the reason lines. The figures only read: the derived radar
(metrics.json "radar"), the errors against truth and their on-target flags
(errors.csv), the target aspect (run.h5 /truth/aspect_deg) are the engine's;
nothing here derives them again from scenario.toml. The binary embeds this file (`semta plot`,
`semta run` with save_figs), so it uses only numpy, h5py, matplotlib and the
standard library.
"""
import os
import signal
import sys

# Temporary figure files being written (save_atomic).
_WRITING = set()


def _interrupted(signum, frame):
    # SIGINT (a Ctrl-C to the group) or SIGTERM (semta forwards it): remove
    # the half-written figure and leave at once. Raising KeyboardInterrupt
    # instead can land in a weakref callback or finaliser, where Python prints
    # "Exception ignored in ..." with a traceback and carries on.
    for tmp in list(_WRITING):
        try:
            os.unlink(tmp)
        except OSError:
            pass
    os._exit(130)


signal.signal(signal.SIGINT, _interrupted)
signal.signal(signal.SIGTERM, _interrupted)

MISSING_MODULES = 3  # exit status: numpy, h5py or matplotlib not installed

try:
    import argparse
    import csv
    import json
    import math
    import tempfile
    import tomllib
    from pathlib import Path

    import numpy as np

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: E402
    from matplotlib.lines import Line2D  # noqa: E402
    from matplotlib.patches import Rectangle  # noqa: E402
    from matplotlib.transforms import Bbox  # noqa: E402
except ImportError as e:
    print(f"plot.py: Python module {e.name or e} is not installed (scripts/setup.sh installs numpy, h5py and "
          "matplotlib)", file=sys.stderr)
    sys.exit(MISSING_MODULES)

FORMATS = ("png", "svg", "pdf")
DPI = 130
DYNAMIC_RANGE_DB = 80.0  # colour maps span at most this far below the peak
NOISE_MARGIN_DB = 5.0    # ... and start this far below the median (the noise floor)
MAX_IMAGE_COLUMNS = 800  # wider images are peak-held (max over neighbouring range bins)

TRUTH_COLOR = "black"
FALSE_COLOR = "#d62728"

MULTI_COLOR = "#e377c2"


class LeftOut(Exception):
    """A figure this run cannot have; the message says why."""


class UsageError(Exception):
    """Bad command line or not a run directory: exit 2 with one line."""


class CorruptFile(Exception):
    """A file of the run directory that semta cannot have written (truncated,
    not parseable): exit 2 naming it, and draw nothing more."""


def style():
    plt.rcParams.update({
        "font.size": 10,
        "axes.titlesize": 11,
        "axes.labelsize": 10,
        "legend.fontsize": 8.5,
        "xtick.labelsize": 9,
        "ytick.labelsize": 9,
        "figure.titlesize": 12,
        "figure.dpi": DPI,
        "savefig.dpi": DPI,
        "axes.grid": True,
        "grid.alpha": 0.3,
        "grid.linewidth": 0.6,
        "image.cmap": "viridis",
        "svg.hashsalt": "semta",  # deterministic SVG ids
        "legend.framealpha": 0.85,
        "path.simplify": False,  # simplification can drop one-sample peaks (the specular RCS spike)
    })


# ---------------------------------------------------------------- run data

class Table:
    """Columns of a CSV file (floats, or str where asked), all of one length."""

    def __init__(self, cols, n):
        self.cols = cols
        self.n = n

    def __getitem__(self, name):
        return self.cols[name]

    def __contains__(self, name):
        return name in self.cols

    def where(self, mask):
        mask = np.asarray(mask, bool)
        return Table({k: v[mask] for k, v in self.cols.items()}, int(mask.sum()))

    def sorted_by(self, name):
        order = np.argsort(self.cols[name], kind="stable")
        return Table({k: v[order] for k, v in self.cols.items()}, self.n)

    def ints(self, name):
        return self.cols[name].astype(np.int64)


def read_csv(path, text_cols=()):
    # semta writes a header, rows of the header's width, and a final newline:
    # anything else is a truncated or damaged file, never an empty result.
    try:
        with open(path, newline="") as f:
            text = f.read()
    except UnicodeDecodeError:
        raise CorruptFile(f"{path}: not a text CSV file (corrupt)") from None
    if not text.endswith("\n"):
        raise CorruptFile(f"{path}: truncated (no final newline)" if text else f"{path}: empty (no header)")
    rows = list(csv.reader(text.splitlines()))
    header, body = rows[0], rows[1:]
    for i, r in enumerate(body):
        if len(r) != len(header):
            raise CorruptFile(f"{path}: line {i + 2} has {len(r)} fields, the header {len(header)} (truncated or corrupt)")
    cols = {}
    for j, name in enumerate(header):
        values = [r[j] for r in body]
        if name in text_cols:
            cols[name] = np.array(values, dtype=object)
        else:
            try:
                cols[name] = np.array([float(v) for v in values], dtype=float)
            except ValueError as e:
                raise CorruptFile(f"{path}: column {name}: {e} (corrupt)") from None
    return Table(cols, len(body))


class Run:
    """Lazy access to the files of one run directory."""

    def __init__(self, path):
        self.dir = Path(path)
        with open(self.dir / "scenario.toml", "rb") as f:
            self.scene = tomllib.load(f)
        self._csv = {}
        self._h5 = None
        self._h5_tried = False
        self._metrics = None

    def get(self, *keys, default=None):
        node = self.scene
        for k in keys:
            if not isinstance(node, dict) or k not in node:
                return default
            node = node[k]
        return node

    def radar(self, name):
        """A quantity of the derived radar (sim::derive_radar), as metrics.json "radar" records it."""
        m = self.metrics()
        if not m or name not in m.get("radar", {}):
            raise LeftOut(f"no {name} in metrics.json \"radar\" (the derived radar of the run)")
        return float(m["radar"][name])

    @property
    def unambiguous_velocity_mps(self):
        """The Doppler axis spans +- this (lambda prf / 4)."""
        return self.radar("unambiguous_velocity_mps")

    def definition(self, name):
        """A criterion of the errors against truth (metrics.json units[].errors.definitions)."""
        m = self.metrics() or {}
        for u in m.get("units", []):
            d = u.get("errors", {}).get("definitions", {})
            if name in d:
                return float(d[name])
        raise LeftOut(f"no {name} in metrics.json error definitions")

    def csv(self, name, why_missing, text_cols=()):
        if name not in self._csv:
            path = self.dir / name
            if not path.is_file():
                raise LeftOut(f"no {name} ({why_missing})")
            self._csv[name] = read_csv(path, text_cols)
        return self._csv[name]

    def has(self, name):
        return (self.dir / name).is_file()

    def truth(self):
        t = self.csv("truth.csv", "the run wrote no truth")
        if t.n == 0:
            raise LeftOut("truth.csv has no rows")
        return t

    def units(self):
        return self.csv("units.csv", "the run wrote no units")

    def detections(self):
        return self.csv("detections.csv", "the run wrote no detections")

    def tracks(self):
        return self.csv("tracks.csv", "save_track_single = false", text_cols=("status",))

    def tracks_smoothed(self):
        """tracks_smoothed.csv, or None when the run has none (bi_single = false)."""
        if not self.has("tracks_smoothed.csv"):
            return None
        return self.csv("tracks_smoothed.csv", "bi_single = false", text_cols=("status",))

    def errors(self):
        """errors.csv: per unit and frame, each measurement and the nearest confirmed track against the truth."""
        return self.csv("errors.csv", "the run wrote no errors against truth", text_cols=("source",))
    def tracks_multi(self):
        """tracks_multi.csv: the multistatic track (one row per frame it exists)."""
        if not self.has("tracks_multi.csv"):
            n = self.get("multi", "num_receivers", default=1)
            if n is not None and int(n) < 2:
                raise LeftOut("num_receivers = 1: no multistatic fusion (no tracks_multi.csv)")
            raise LeftOut("no tracks_multi.csv (save_track = false)")
        t = self.csv("tracks_multi.csv", "no multistatic track", text_cols=("status",))
        if t.n == 0:
            raise LeftOut("tracks_multi.csv has no rows (no unit ever had a confirmed track)")
        return t

    def multistatic_errors(self):
        m = self.metrics()
        return (m or {}).get("multistatic") or {}

    def metrics(self):
        if self._metrics is None and self.has("metrics.json"):
            path = self.dir / "metrics.json"
            try:
                with open(path) as f:
                    self._metrics = json.load(f)
            except (json.JSONDecodeError, UnicodeDecodeError) as e:
                raise CorruptFile(f"{path}: not valid JSON ({e}; truncated or corrupt)") from None
        return self._metrics

    def unit_errors(self, unit):
        m = self.metrics()
        if not m:
            return None
        for u in m.get("units", []):
            if int(u.get("unit", -1)) == unit:
                return u.get("errors")
        return None

    def h5(self):
        if not self._h5_tried:
            self._h5_tried = True
            path = self.dir / "run.h5"
            if path.is_file():
                import h5py
                try:
                    self._h5 = h5py.File(path, "r")
                except OSError as e:
                    raise CorruptFile(f"{path}: not a readable HDF5 file ({e}; truncated or corrupt)") from None
        if self._h5 is None:
            raise LeftOut("no run.h5 (save_mat = false)")
        return self._h5

    def check_files(self):
        """Reads every CSV, metrics.json and the run.h5 header that the run has; raises CorruptFile."""
        text_cols = {"tracks.csv": ("status",), "tracks_smoothed.csv": ("status",), "errors.csv": ("source",)}
        for name in ("units.csv", "truth.csv", "detections.csv", "tracks.csv", "tracks_smoothed.csv", "errors.csv"):
            if self.has(name):
                self.csv(name, "", text_cols=text_cols.get(name, ()))
        self.metrics()
        if self.has("run.h5"):
            try:
                self.h5()
            except LeftOut:
                pass

    def close(self):
        if self._h5 is not None:
            self._h5.close()


def text_attr(v):
    if isinstance(v, bytes):
        return v.decode()
    if isinstance(v, np.ndarray) and v.dtype.kind in "SO":
        v = v.item()
        return v.decode() if isinstance(v, bytes) else str(v)
    return str(v)


def unit_ids(run):
    ids = set()
    for getter in (run.units, run.truth):
        try:
            ids.update(int(u) for u in getter()["unit"])
        except LeftOut:
            pass
    return sorted(ids)


def unit_color(unit):
    return f"C{unit % 10}"


def wrap_velocity(v, half):
    """v folded into the Doppler axis' unambiguous interval [-half, half)."""
    return (np.asarray(v, float) + half) % (2.0 * half) - half


def db10(p):
    p = np.asarray(p, float)
    positive = p[p > 0]
    floor = positive.max() * 1e-30 if positive.size else 1e-300
    return 10.0 * np.log10(np.maximum(p, floor))


def color_limits(img_db):
    finite = img_db[np.isfinite(img_db)]
    vmax = float(finite.max())
    vmin = max(vmax - DYNAMIC_RANGE_DB, float(np.median(finite)) - NOISE_MARGIN_DB)
    if vmax - vmin < 10.0:
        vmin = vmax - 10.0
    return vmin, vmax


def peak_hold(img, axis_len_limit=MAX_IMAGE_COLUMNS):
    """Max over groups of neighbouring columns so that a point target survives display."""
    n = img.shape[1]
    pool = max(1, math.ceil(n / axis_len_limit))
    if pool == 1:
        return img, 1
    pad = (-n) % pool
    if pad:
        img = np.pad(img, ((0, 0), (0, pad)), mode="edge")
    return img.reshape(img.shape[0], -1, pool).max(axis=2), pool


# ---------------------------------------------------------------- saved frame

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
                self.truth = {k: float(v[sel][0]) for k, v in t.cols.items()}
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
        dr = self.range_m[1] - self.range_m[0] if n > 1 else 1.0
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


TRUTH_MARK = "#ff9f1c"
MEAS_MARK = "#ff3030"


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
    dr_km = (fr.range_m[1] - fr.range_m[0]) / 1e3
    dv = abs(v_axis[1] - v_axis[0])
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


# ---------------------------------------------------------------- figures: target model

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


def trajectory_from_truth(truth):
    t = truth.sorted_by("time_s")
    _, first = np.unique(np.round(t["time_s"], 9), return_index=True)
    return t.where(np.isin(np.arange(t.n), first))


def view_traj(run):
    truth = run.truth()
    traj = trajectory_from_truth(truth)
    units = run.units()
    fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(13, 5.6), width_ratios=[1, 1.1], layout="constrained")
    ax0.plot(traj["x_m"] / 1e3, traj["y_m"] / 1e3, color=TRUTH_COLOR, lw=2, label="target trajectory (truth)")
    ax0.plot(traj["x_m"][:1] / 1e3, traj["y_m"][:1] / 1e3, "o", color=TRUTH_COLOR, ms=5, label="start")
    span = max(np.ptp(np.r_[units["x_m"], traj["x_m"]]), np.ptp(np.r_[units["y_m"], traj["y_m"]]), 1.0) / 1e3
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
    model = run.get("target", "trajectory", "model", default="?")
    fig.suptitle(f"viewTraj: top-down view of the target trajectory (model = {model}) and the radar units")
    return fig


# ---------------------------------------------------------------- figures: signal processing

def shown_pulse(n_p):
    """The pulse drawn alone: the middle one, where the Doppler window (applied to the stored spectrum
    and range cube) is near 1."""
    return n_p // 2


def view_rx_signal(run):
    fr = SavedFrame(run, ["rx_sum"])
    rx = fr.data("rx_sum")
    t_us = fr.fast_time_s * 1e6
    pulse = shown_pulse(rx.shape[0])
    r = fr.truth_range_m()
    t_p_us = float(run.get("radar", "t_p", default=0.0)) * 1e6
    # The truth's echo delay, read off the axes' pairing of range and fast time (range_m = c t / 2).
    tau_us = float(np.interp(r, fr.range_m, t_us)) if r is not None else None
    fig, (ax0, ax1, ax2) = plt.subplots(3, 1, figsize=(12, 9.5), height_ratios=[1, 1, 1.1], layout="constrained")
    s = rx[pulse]
    # whole PRI, then the echo window of the truth
    for ax, sl in ((ax0, slice(None)), (ax1, None)):
        if sl is None:
            if tau_us is None:
                centre = t_us[np.argmax(np.abs(s))]
                lo, hi = centre - 10, centre + 10
            else:
                lo, hi = tau_us - 0.5 * t_p_us, tau_us + 1.5 * t_p_us
            sl = (t_us >= lo) & (t_us <= hi)
        ax.plot(t_us[sl], s.real[sl], lw=0.6, color="C0", label="real")
        ax.plot(t_us[sl], s.imag[sl], lw=0.6, color="C1", alpha=0.85, label="imag")
        ax.plot(t_us[sl], np.abs(s[sl]), lw=0.8, color="black", label="magnitude")
        ax.set_xlim(t_us[sl][0], t_us[sl][-1])
        ax.set_ylabel("sum beam (√W)")
        ax.set_xlabel("fast time (µs)")
    ax0.set_title(f"sum beam, pulse {pulse} of CPI {fr.cpi} (before range processing), whole PRI", fontsize=10)
    ax1.set_title("about the echo window of the truth", fontsize=10)
    p_sum = np.mean(np.abs(rx) ** 2, axis=0)
    ax2.plot(t_us, 10 * np.log10(p_sum), lw=0.8, color="black", label=f"sum beam, mean over {rx.shape[0]} pulses")
    if "rx_signal" in fr.group:
        el = fr.data("rx_signal")
        p_el = np.mean(np.abs(el) ** 2, axis=(0, 1))
        ax2.plot(t_us, 10 * np.log10(p_el), lw=0.8, color="C2",
                 label=f"one element, mean over {el.shape[0]} elements x {el.shape[1]} pulses")
    noise = run.radar("noise_power_w")
    ax2.axhline(10 * np.log10(noise), color="C3", ls="--", lw=1.3, zorder=5,
                label=f"k·T0·f_s·F = {10 * np.log10(noise):.1f} dBW (thermal noise of one element)")
    ax2.set_ylabel("power (dBW)")
    ax2.set_xlabel("fast time (µs)")
    ax2.set_title("mean receive power vs fast time", fontsize=10)
    ax2.set_xlim(t_us[0], t_us[-1])
    lo, hi = np.percentile(10 * np.log10(p_sum), [0.5, 99.9])
    ax2.set_ylim(min(lo, 10 * np.log10(noise)) - 3, hi + 5)
    for ax in (ax0, ax1, ax2):
        if tau_us is not None:
            ax.axvspan(tau_us, tau_us + t_p_us, color=TRUTH_MARK, alpha=0.22, lw=0,
                       label=f"echo window of the truth (R = {r / 1e3:.3f} km, t_p = {t_p_us:g} µs)")
        ax.legend(loc="upper right", ncols=2)
    ax0.set_ylim(ax0.get_ylim()[0], ax0.get_ylim()[1] * 1.25)
    ax1.set_ylim(ax1.get_ylim()[0], ax1.get_ylim()[1] * 1.25)
    fig.suptitle(f"viewRxSignal: receive signal in the time domain\n{fr.label()}")
    return fig


def view_correlation_fft(run):
    fr = SavedFrame(run, ["correlation_spectrum"])
    c = fr.data("correlation_spectrum")
    f = np.fft.fftshift(fr.range_frequency_hz) / 1e6
    p = np.fft.fftshift(np.abs(c) ** 2, axes=1)
    pulse = shown_pulse(p.shape[0])
    fig, ax = plt.subplots(figsize=(11, 5.4), layout="constrained")
    p_one = db10(p[pulse])
    ax.plot(f, p_one, lw=0.5, color="C0", alpha=0.75, label=f"pulse {pulse}")
    ax.plot(f, db10(p.mean(axis=0)), lw=1.5, color="black", label=f"mean over {p.shape[0]} pulses")
    bw = float(run.get("radar", "bw", default=0.0))
    if bw > 0:
        for sgn in (-1, 1):
            ax.axvline(sgn * bw / 2e6, color="C3", ls="--", lw=1, label="±bw/2 (LFM sweep)" if sgn > 0 else None)
    top = float(max(p_one.max(), db10(p.mean(axis=0)).max()))
    ax.set_ylim(max(top - DYNAMIC_RANGE_DB, float(np.percentile(p_one, 1)) - 5), top + 5)
    ax.set_xlim(f[0], f[-1])
    ax.set_xlabel("baseband frequency (MHz)")
    ax.set_ylabel("|spectrum x matched filter|² (dB)")
    r_win = run.get("radar", "r_win", default="?")
    d_win = run.get("radar", "d_win", default="?")
    ax.set_title(f"viewCorrelationFFT: sum-beam spectrum x conjugate {r_win}-windowed transmit spectrum, before the "
                 f"IFFT\n(n_fft = {c.shape[1]}, bin {(f[1] - f[0]) * 1e3:.2f} kHz; {d_win} Doppler window weights "
                 f"applied per pulse)\n{fr.label()}", fontsize=10.5)
    ax.legend(loc="lower center")
    return fig


def view_range_time_domain(run):
    fr = SavedFrame(run, ["range_cube"])
    p = fr.power("range_cube")
    r = fr.range_m
    pulse = shown_pulse(p.shape[0])
    p0 = db10(p[pulse])
    pm = db10(p.mean(axis=0))
    tr = fr.truth_range_m()
    fig, (ax0, ax1) = plt.subplots(2, 1, figsize=(12, 7.5), layout="constrained")
    rs = fr.range_window(40)
    for ax, sl, zoom in ((ax0, slice(None), False), (ax1, rs, True)):
        ax.plot(r[sl] / 1e3, p0[sl], lw=1.0 if zoom else 0.6, color="C0", alpha=0.85,
                marker="." if zoom else None, ms=4, label=f"pulse {pulse}")
        ax.plot(r[sl] / 1e3, pm[sl], lw=1.3, color="black", marker="." if zoom else None, ms=4,
                label=f"mean power over the {p.shape[0]} pulses")
        if tr is not None:
            ax.axvline(tr / 1e3, color=TRUTH_MARK, lw=1.6, ls="--", label=f"truth range {tr / 1e3:.4f} km")
        ax.set_xlim(r[sl][0] / 1e3, r[sl][-1] / 1e3)
        ax.set_ylabel("|range cube|² (dB)")
        ax.legend(loc="upper right")
    top = float(max(p0.max(), pm.max()))
    ax0.set_ylim(max(top - DYNAMIC_RANGE_DB, float(np.percentile(p0, 0.5)) - 3), top + 5)
    ax1.set_ylim(max(top - DYNAMIC_RANGE_DB, float(np.percentile(p0[rs], 5)) - 3), top + 5)
    ax0.set_title("all range bins", fontsize=10)
    ax1.set_title(f"about the truth (range bin {r[1] - r[0]:.2f} m)", fontsize=10)
    ax0.set_xlabel("range (km)")
    ax1.set_xlabel("range (km)")
    d_win = run.get("radar", "d_win", default="?")
    fig.suptitle(f"viewRangeTimeDomain: one pulse after range processing (sum beam, {d_win} Doppler window "
                 f"weights applied)\n{fr.label()}")
    return fig


def view_range_cube(run):
    fr = SavedFrame(run, ["range_cube"])
    p_db = db10(fr.power("range_cube"))
    vlim = color_limits(p_db)
    r = fr.range_m
    pulses = np.arange(p_db.shape[0], dtype=float)
    fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(13, 5.4), width_ratios=[1.5, 1], layout="constrained")
    tr = fr.truth_range_m()
    for ax, sl in ((ax0, slice(None)), (ax1, fr.range_window(32))):
        zoom = sl != slice(None)
        img, pool = (p_db[:, sl], 1) if zoom else peak_hold(p_db)
        rr = r[sl]
        ext = image_extent(rr / 1e3, pulses, img.shape[1], pool)
        im = ax.imshow(img, origin="lower", aspect="auto", extent=ext, vmin=vlim[0], vmax=vlim[1],
                       interpolation="nearest")
        dr = (rr[1] - rr[0]) / 1e3
        ax.set_xlim(rr[0] / 1e3 - dr / 2, rr[-1] / 1e3 + dr / 2)
        ax.grid(False)
        ax.set_xlabel("range (km)")
        ax.set_ylabel("pulse (slow time = pulse / PRF)")
        if tr is not None:
            edge_ticks(ax, x=tr / 1e3)
        if zoom:
            ax.set_title("about the truth (every bin)", fontsize=10)
            x0, x1 = ax.get_xlim()
            ax0.add_patch(Rectangle((x0, ext[2]), x1 - x0, ext[3] - ext[2], fill=False, ec="white", lw=0.8, ls="--",
                                    zorder=4))
        else:
            ax.set_title("all range bins" + (f" (each pixel: max over {pool} range bins)" if pool > 1 else ""),
                         fontsize=10)
    fig.colorbar(im, ax=[ax0, ax1], shrink=0.95, pad=0.01, label="|range cube|² (dB)")
    if tr is not None:
        fig.legend(handles=[Line2D([], [], color=TRUTH_MARK, lw=3, label="truth range (ticks at the edges)")],
                   loc="outside lower center")
    d_win = run.get("radar", "d_win", default="?")
    fig.suptitle(f"viewRangeCube: range-processed sum beam, pulse vs range, CPI {fr.cpi} ({d_win} Doppler window "
                 f"weights applied along the pulses)\n{fr.label()}")
    return fig


def view_rd_cube(run):
    fr = SavedFrame(run, ["rd_power"])
    p = fr.power("rd_power")
    mask = fr.data("detection_map") > 0 if "detection_map" in fr.group else None
    d_win = run.get("radar", "d_win", default="?")
    return rd_figure(run, fr, p, f"viewRDCube: range-Doppler power of CPI {fr.cpi} ({d_win} Doppler window)",
                     "power (dB)", mask)


def view_incoherent_cube(run):
    fr = SavedFrame(run, [])
    if fr.integration != "incoherent" or "incoherent_power" not in fr.group:
        if fr.integration == "binary":
            raise LeftOut("the saved frame is binary (M-of-N)")
        raise LeftOut(f"run.h5 has no /frame/incoherent_power (integration = {fr.integration})")
    p = fr.power("incoherent_power")
    mask = fr.data("detection_map") > 0 if "detection_map" in fr.group else None
    n = run.get("radar", "cpi_per_frame", default="N")
    return rd_figure(run, fr, p, f"viewIncoherentCube: power integrated incoherently over {n} CPIs",
                     f"mean power over {n} CPIs (dB)", mask)


# ---------------------------------------------------------------- figures: detections, SNR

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
    handles += [Line2D([], [], color=TRUTH_COLOR, lw=0.9, label="truth"),
                Line2D([], [], color="0.3", ls="", marker="o", ms=4, label="measurement on target"),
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
    handles = [Line2D([], [], color="black", lw=1.4, label="truth SNR (radar equation at ave_rcs)"),
               Line2D([], [], ls="", marker="o", ms=4, color="0.4", label="measured SNR, on target (unit colour)"),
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
    pad = max(0.12 * max(xmax - xmin, ymax - ymin), 50.0)
    # Limits from the truth alone (a stray track must not shrink the view); equal aspect widens them to the box.
    ax1.dataLim = Bbox([[xmin - pad, ymin - pad], [xmax + pad, ymax + pad]])
    ax1.autoscale_view(tight=True)
    ax1.set_aspect("equal", adjustable="datalim")
    ax1.set_xlabel("x, east (m)")
    ax1.set_ylabel("y, north (m)")
    ax1.set_title("about the trajectory (tracks outside are clipped)", fontsize=10)
    handles = [Line2D([], [], color="0.55", lw=6, alpha=0.35, label="truth trajectory (● start)")]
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


def error_series(errors, unit, det, tracks, smoothed):
    """(metrics.json key, label, errors.csv rows, plot style) of one unit's on-target measurements (with a valid
    angle), track and smoothed track: the rows metrics.json's RMSEs are taken over."""
    e = errors.where((errors.ints("unit") == unit) & (errors["on_target"] > 0))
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
            series.append((source, label, rows, kw))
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
    per_unit = {u: error_series(errors, u, det, tracks, smoothed) for u in units}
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


VIEWS = {
    "viewRCSFreq": view_rcs_freq,
    "viewRCSAng": view_rcs_ang,
    "viewTraj": view_traj,
    "viewRxSignal": view_rx_signal,
    "viewCorrelationFFT": view_correlation_fft,
    "viewRangeTimeDomain": view_range_time_domain,
    "viewRangeCube": view_range_cube,
    "viewRDCube": view_rd_cube,
    "viewIncoherentCube": view_incoherent_cube,
    "viewDetections": view_detections,
    "viewSNR": view_snr,
    "viewTrackingSingle": view_tracking_single,
    "viewTrackingMulti": view_tracking_multi,
    "viewErrorsSingle": view_errors_single,
    "viewErrorsMulti": view_errors_multi,
}
DEFAULT_VIEWS = list(VIEWS)  # drawn without --only


# ---------------------------------------------------------------- output

UMASK = os.umask(0)
os.umask(UMASK)


def save_atomic(fig, figdir, name, fmt):
    final = figdir / f"{name}.{fmt}"
    fd, tmp = tempfile.mkstemp(dir=figdir, prefix=f".{name}.", suffix=f".{fmt}.tmp")
    _WRITING.add(tmp)  # a signal from here on removes it (semta removes it too, should we die first)
    os.close(fd)
    metadata = {"png": {"Software": "semta plot.py"}, "svg": {"Date": None, "Creator": "semta plot.py"},
                "pdf": {"CreationDate": None, "ModDate": None, "Creator": "semta plot.py"}}[fmt]
    try:
        fig.savefig(tmp, format=fmt, dpi=DPI, metadata=metadata)
        os.chmod(tmp, 0o666 & ~UMASK)  # mkstemp makes 0600; a figure is as readable as any other output
        os.replace(tmp, final)
    except BaseException:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        raise
    finally:
        _WRITING.discard(tmp)
    return final


class OneLineParser(argparse.ArgumentParser):
    def error(self, message):
        raise UsageError(message)


def parse_args(argv):
    p = OneLineParser(prog="plot.py", description="Figures of a semta run directory (the seed's view* methods).")
    p.add_argument("run_dir", metavar="RUN_DIR", help="a run directory written by `semta run`")
    p.add_argument("--only", action="append", default=[], metavar="NAME",
                   help="draw only this figure (repeatable): " + ", ".join(VIEWS))
    p.add_argument("--format", action="append", default=[], metavar="FMT", dest="formats",
                   help="output format (repeatable): png, svg, pdf; default: the scene's save_format")
    a = p.parse_args(argv)
    for name in a.only:
        if name not in VIEWS:
            raise UsageError(f"unknown figure '{name}' for --only (valid: {', '.join(VIEWS)})")
    for fmt in a.formats:
        if fmt not in FORMATS:
            raise UsageError(f"unknown format '{fmt}' for --format (valid: {', '.join(FORMATS)})")
    return a


def main(argv):
    if argv and not argv[0].startswith("-") and (Path(argv[0]) / "summary.json").is_file() \
            and not (Path(argv[0]) / "scenario.toml").is_file():
        return campaign_main(argv)  # a campaign directory (semta campaign)
    try:
        args = parse_args(argv)
        run_dir = Path(args.run_dir)
        if not run_dir.is_dir():
            raise UsageError(f"{run_dir}: not a directory (expected a run directory written by `semta run`)")
        if not (run_dir / "scenario.toml").is_file():
            raise UsageError(f"{run_dir}: no scenario.toml (not a run directory written by `semta run`)")
        try:
            run = Run(run_dir)
        except (tomllib.TOMLDecodeError, OSError) as e:
            raise UsageError(f"{run_dir / 'scenario.toml'}: cannot be read: {e}") from None
        formats = args.formats or list(run.get("simulation", "save_format", default=None) or ["png"])
        for fmt in formats:
            if fmt not in FORMATS:
                raise UsageError(f"{run_dir / 'scenario.toml'}: [simulation] save_format: unknown format '{fmt}' "
                                 f"(valid: {', '.join(FORMATS)})")
    except UsageError as e:
        print(f"plot.py: {e}", file=sys.stderr)
        return 2
    formats = list(dict.fromkeys(formats))
    names = list(dict.fromkeys(args.only)) if args.only else DEFAULT_VIEWS
    # Every file is checked before the first figure, so a truncated one stops
    # the script naming it, instead of some figures claiming it is absent.
    try:
        run.check_files()
    except CorruptFile as e:
        print(f"plot.py: {e}", file=sys.stderr)
        run.close()
        return 2
    except ImportError as e:
        print(f"plot.py: Python module {e.name or e} is not installed (scripts/setup.sh installs numpy, h5py and "
              "matplotlib)", file=sys.stderr)
        return MISSING_MODULES
    style()
    figdir = run_dir / "figures"
    status = 0
    try:
        for name in names:
            try:
                fig = VIEWS[name](run)
            except LeftOut as e:
                print(f"{name}: left out: {e}", flush=True)
                plt.close("all")
                continue
            except CorruptFile as e:
                print(f"plot.py: {e}", file=sys.stderr, flush=True)
                return 2
            except ImportError as e:
                print(f"plot.py: Python module {e.name or e} is not installed (scripts/setup.sh installs numpy, h5py "
                      "and matplotlib)", file=sys.stderr, flush=True)
                return MISSING_MODULES
            except Exception as e:  # a bug in a figure: report it, draw the others, exit 1
                print(f"{name}: failed: {type(e).__name__}: {e}", file=sys.stderr, flush=True)
                plt.close("all")
                status = 1
                continue
            try:
                figdir.mkdir(exist_ok=True)
                written = [save_atomic(fig, figdir, name, fmt) for fmt in formats]
            except OSError as e:
                print(f"{name}: failed to write: {e}", file=sys.stderr, flush=True)
                status = 1
                continue
            finally:
                plt.close(fig)
            print(f"{name}: wrote " + ", ".join(str(p.relative_to(run_dir)) for p in written), flush=True)
    finally:
        run.close()
    return status


# ---------------------------------------------------------------- campaigns
# The figures of a campaign directory (host/campaign/summary.hpp writes
# summary.json): error against run time per point (log time, CI bars, the
# Pareto front marked) and every error against every sweep axis.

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
    if len(pts) < 2:
        raise LeftOut("fewer than two points with truth_snr_db_mean and detection_rate (an SNR sweep makes them)")
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(10, 4.2))
    for fid in dict.fromkeys(p["fidelity"] for p in pts):
        group = sorted((p for p in pts if p["fidelity"] == fid), key=lambda p: metric(p, "truth_snr_db_mean")[0])
        snr = [metric(p, "truth_snr_db_mean")[0] for p in group]
        pd, pd_ci = zip(*(metric(p, "detection_rate") for p in group))
        a1.errorbar(snr, pd, yerr=pd_ci, marker="o", capsize=3, label=f"measured ({fid})")
        pred = [metric(p, "predicted_detection_rate_cpi")[0] for p in group]
        if all(v is not None for v in pred):
            a1.plot(snr, pred, "--", color="0.3", label="radar equation + Albersheim, one CPI")
        rm = [(x, *metric(p, "meas_rmse_range_m")) for x, p in zip(snr, group) if metric(p, "meas_rmse_range_m")[0] is not None]
        if rm:
            xs, ys, cs = zip(*rm)
            a2.errorbar(xs, ys, yerr=cs, marker="o", capsize=3, label=f"measured RMSE ({fid})")
        crb = [(x, metric(p, "predicted_crb_range_std_m")[0]) for x, p in zip(snr, group)
               if metric(p, "predicted_crb_range_std_m")[0] is not None]
        if crb:
            xs, ys = zip(*crb)
            a2.plot(xs, ys, "--", color="0.3", label="Cramer-Rao bound")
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


def campaign_main(argv):
    p = OneLineParser(prog="plot.py", description="Figures of a semta campaign directory.")
    p.add_argument("campaign_dir")
    p.add_argument("--only", action="append", default=[])
    p.add_argument("--format", action="append", default=[], dest="formats")
    try:
        a = p.parse_args(argv)
        for fmt in a.formats:
            if fmt not in FORMATS:
                raise UsageError(f"unknown format '{fmt}' for --format (valid: {', '.join(FORMATS)})")
        cdir = Path(a.campaign_dir)
        with open(cdir / "summary.json") as f:
            summary = json.load(f)
    except (UsageError, OSError, json.JSONDecodeError) as e:
        print(f"plot.py: {e}", file=sys.stderr)
        return 2
    style()
    keys = sorted({k for pt in summary["points"] for k in pt["sweep"]})
    views = {"campaignErrorVsRunTime": lambda: campaign_error_vs_runtime(summary),
             "campaignDetectionVsSnr": lambda: campaign_detection_vs_snr(summary)}
    for k in keys:
        views["campaignErrorsVs_" + k.replace(".", "_")] = (lambda k=k: campaign_errors_vs_axis(summary, k))
    figdir = cdir / "figures"
    figdir.mkdir(exist_ok=True)
    status = 0
    for name, make in views.items():
        if a.only and name not in a.only:
            continue
        try:
            fig = make()
        except LeftOut as e:
            print(f"{name}: left out: {e}", flush=True)
            continue
        except Exception as e:
            print(f"{name}: failed: {type(e).__name__}: {e}", file=sys.stderr, flush=True)
            status = 1
            continue
        written = [save_atomic(fig, figdir, name, fmt) for fmt in (a.formats or ["png"])]
        plt.close(fig)
        print(f"{name}: wrote " + ", ".join(str(w.relative_to(cdir)) for w in written), flush=True)
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
