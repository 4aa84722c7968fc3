"""The look every semta figure shares: sizes, colours, the colour-map range, and
the image helpers that keep a one-cell target visible when an image is scaled
down (docs/figures.md, "Conventions")."""
import math

import matplotlib.pyplot as plt
import numpy as np

FORMATS = ("png", "svg", "pdf")
DPI = 130
DYNAMIC_RANGE_DB = 80.0  # colour maps span at most this far below the peak
NOISE_MARGIN_DB = 5.0    # ... and start this far below the median (the noise floor)
MAX_IMAGE_COLUMNS = 800  # wider images are peak-held (max over neighbouring range bins)

TRUTH_COLOR = "black"
FALSE_COLOR = "#d62728"
MULTI_COLOR = "#e377c2"
TRUTH_MARK = "#ff9f1c"
MEAS_MARK = "#ff3030"


def apply_style():
    """Sets matplotlib's rcParams for the figures (the command line calls it once, before the first one)."""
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


def unit_color(unit):
    return f"C{unit % 10}"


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
