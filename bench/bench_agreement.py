#!/usr/bin/env python3
"""semta bench against semta_bench for the same kernels, from one sitting:
each family's device ms per frame (bench.json families, mean over its frames)
against BM_KernelFamiliesPerFrame/0's <family>_ms (the same frame, chain and
default work-group sizes), the FMA peak against BM_EchoSynthesisKernel's
device_fma_peak_GFLOP_per_s, and the copy ceiling against BM_DeviceCopyCube's
device_rw_GB_per_s (4 MiB: /256/4096).

    bench/bench_agreement.py BENCH_DIR_OR_JSON... -- GBENCH.json...

Several reports and several Google Benchmark JSON files (taken alternately)
are reduced to medians before the ratio is taken."""
import json
import statistics
import sys
from pathlib import Path


def load(p):
    p = Path(p)
    return json.load(open(p / "bench.json" if p.is_dir() else p))


def main(argv):
    split = argv.index("--")
    reports = [load(p) for p in argv[:split]]
    gbench = [b for p in argv[split + 1:] for b in load(p)["benchmarks"] if b.get("run_type") != "aggregate"]
    rows = []
    fam = {}
    for r in reports:
        per = {}
        for k in r["kernels"]:
            per[k["family"].removesuffix(".cl")] = per.get(k["family"].removesuffix(".cl"), 0) + k["seconds_per_frame_mean"]
        for f, s in per.items():
            fam.setdefault(f, []).append(s * 1e3)
    families = [b for b in gbench if b["name"].startswith("BM_KernelFamiliesPerFrame/0")]
    for f, ours in sorted(fam.items()):
        theirs = [b[f + "_ms"] for b in families if f + "_ms" in b]
        if theirs:
            rows.append((f + " ms/frame", statistics.median(ours), statistics.median(theirs)))
    fma = [b["device_fma_peak_GFLOP_per_s"] for b in gbench if "device_fma_peak_GFLOP_per_s" in b]
    if fma:
        rows.append(("FMA peak GFLOP/s", statistics.median(r["ceilings"]["fma_flops"] * 1e-9 for r in reports),
                     statistics.median(fma)))
    copy = [b["device_rw_GB_per_s"] for b in gbench if b["name"].startswith("BM_DeviceCopyCube/256/4096")]
    ours_copy = [c["bytes_per_s"] * 1e-9 for r in reports for c in r["ceilings"]["copy"] if c["bytes"] == 4 << 20]
    if copy and ours_copy:
        rows.append(("copy 4 MiB GB/s (r+w)", statistics.median(ours_copy), statistics.median(copy)))
    print(f"{'':28s} {'semta bench':>12s} {'semta_bench':>12s} {'ratio':>7s}")
    for name, a, b in rows:
        print(f"{name:28s} {a:12.3f} {b:12.3f} {a / b:7.3f}")


if __name__ == "__main__":
    main(sys.argv[1:])
