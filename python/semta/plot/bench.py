"""The roofline of `semta bench` reports (bench.json, docs/bench-report.md):
each kernel a point at (operations per byte, operations per second) under the
device's two measured ceilings, copy bandwidth x intensity and the fp32 FMA
peak. Several reports (devices, drivers) are drawn side by side on the same
axes. Every number is read from the reports; none is derived here but the
ceiling lines themselves."""
import json
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from .readers import UsageError


def read_report(path):
    """A bench.json, given as the file or its directory."""
    p = Path(path)
    if p.is_dir():
        p = p / "bench.json"
    try:
        with open(p) as f:
            report = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        raise UsageError(f"{p}: cannot be read as a semta bench report: {e}") from None
    if report.get("report") != "semta bench" or "kernels" not in report or "ceilings" not in report:
        raise UsageError(f"{p}: not a semta bench report (no 'report': 'semta bench', kernels and ceilings)")
    return report


def _title(report):
    d = report["device"]
    tuned = "tuned" if report.get("tuned") else "default"
    return f"{d['name']}\n{d['platform']} {d['driver']}, {tuned} work-groups"


def view_bench_roofline(reports):
    """One panel per report: its kernels against its own ceilings."""
    modelled = [[k for k in r["kernels"] if "ops_per_byte" in k and k["ops_per_byte"] > 0] for r in reports]
    xs = [k["ops_per_byte"] for ks in modelled for k in ks] or [1.0]
    lo, hi = min(xs) / 4, max(xs) * 4
    for r in reports:
        c = r["ceilings"]
        if c["copy_bytes_per_s"] > 0:
            ridge = c["fma_flops"] / c["copy_bytes_per_s"]
            lo, hi = min(lo, ridge / 4), max(hi, ridge * 4)
    intensity = np.geomspace(lo, hi, 200)
    fig, axes = plt.subplots(1, len(reports), figsize=(6.4 * len(reports), 5.2), sharey=True, squeeze=False)
    families = sorted({k["family"] for ks in modelled for k in ks})
    colours = {f: plt.get_cmap("tab10")(i % 10) for i, f in enumerate(families)}
    for ax, r, ks in zip(axes[0], reports, modelled):
        c = r["ceilings"]
        bw, peak = c["copy_bytes_per_s"], c["fma_flops"]
        ax.loglog(intensity, np.minimum(bw * intensity, peak), color="black", lw=1.5)
        ax.text(intensity[0], bw * intensity[0] * 1.3, f"copy {bw * 1e-9:.1f} GB/s", fontsize=8, va="bottom")
        ax.text(intensity[-1], peak * 1.15, f"FMA peak {peak * 1e-9:.0f} GFLOP/s", fontsize=8, ha="right",
                va="bottom")
        for k in ks:
            ax.scatter(k["ops_per_byte"], k["ops_per_s"], color=colours[k["family"]], s=36, zorder=3,
                       label=k["family"])
            ax.annotate(k["kernel"], (k["ops_per_byte"], k["ops_per_s"]), fontsize=7, xytext=(4, 3),
                        textcoords="offset points")
        left_out = [k["kernel"] for k in r["kernels"] if k not in ks]
        if left_out:
            ax.text(0.02, 0.02, "no cost model: " + ", ".join(left_out), transform=ax.transAxes, fontsize=7)
        ax.set_title(_title(r), fontsize=9)
        ax.set_xlabel("operations per byte moved")
        ax.grid(True, which="both", alpha=0.25)
        handles, labels = ax.get_legend_handles_labels()
        unique = dict(zip(labels, handles))
        ax.legend(unique.values(), unique.keys(), loc="lower right", fontsize=7)
    axes[0][0].set_ylabel("operations per second (device time)")
    fig.suptitle(f"semta bench: {reports[0]['scene']}, per kernel of one frame", fontsize=10)
    fig.tight_layout()
    return fig


def bench_views(reports):
    return {"benchRoofline": lambda: view_bench_roofline(reports)}
