#!/usr/bin/env python3
"""A run's tracking_metrics.csv against Stone Soup, recomputed from the run's
own tracks.csv and truth.csv.

Runs the two-target crossing scene (scenarios/two_targets_crossing.toml,
shortened) from the CLI with a cut-off c other than the default, then, for
every unit and frame: the confirmed rows of tracks.csv (x_m, y_m) and the
truth of every target at that frame (truth.csv x_m, y_m, ground plane, as
metrics/tracking_metrics.hpp states) go to Stone Soup 1.9.1's
GOSPAMetric.compute_gospa_metric (p = 2, alpha = 2, c) and
OSPAMetric.compute_OSPA_distance (p = 2, c); its distance, localisation,
missed and false parts and OSPA must equal the CSV's to 1e-9 relative (the
CSV files hold shortest round-trip decimals, so both sides see the same
doubles; what is left is the order of summation). Also: the truths and
tracks counts, the per-unit run means of metrics.json equal the means of
the CSV's columns, and metrics.json names the cut-off the run was given.

Usage: tracking_metrics_vs_stonesoup.py SEMTA_CLI. Exit 77 (ctest SKIP) only
when stonesoup is not installed (scripts/requirements.txt lists it).
"""
import collections
import csv
import datetime
import json
import math
import os
import pathlib
import subprocess
import sys
import tempfile

try:
    import numpy as np
    from stonesoup.measures import Euclidean
    from stonesoup.metricgenerator.ospametric import GOSPAMetric, OSPAMetric
    from stonesoup.types.state import State
except ImportError as e:  # pragma: no cover
    print(f"SKIP: {e}: pip install -r scripts/requirements.txt installs stonesoup")
    sys.exit(77)

SEMTA = sys.argv[1]
SCENE = pathlib.Path(__file__).resolve().parents[2] / "scenarios" / "two_targets_crossing.toml"
CUTOFF_M = 60.0
SIMULATION_TIME_S = 2.0
REL_TOL = 1e-9
EPOCH = datetime.datetime(2026, 1, 1)


def run_scene(out: pathlib.Path) -> pathlib.Path:
    r = subprocess.run([SEMTA, "run", str(SCENE), "--out", str(out),
                        "--set", f"multi.simulation_time={SIMULATION_TIME_S}",
                        "--set", f"metrics.gospa_cutoff_m={CUTOFF_M}"],
                       capture_output=True, text=True)
    assert r.returncode == 0, f"semta run failed ({r.returncode}): {r.stderr}"
    dirs = list(out.iterdir())
    assert len(dirs) == 1, dirs
    return dirs[0]


def states(rows, stamp):
    return {State(np.array([[float(r["x_m"])], [float(r["y_m"])]]), timestamp=stamp) for r in rows}


def main():
    with tempfile.TemporaryDirectory() as work:
        run = run_scene(pathlib.Path(work) / "out")
        truth, tracks = collections.defaultdict(list), collections.defaultdict(list)
        for r in csv.DictReader(open(run / "truth.csv")):
            truth[(r["unit"], int(r["frame"]))].append(r)
        for r in csv.DictReader(open(run / "tracks.csv")):
            if r["status"] == "confirmed":
                tracks[(r["unit"], int(r["frame"]))].append(r)
        rows = list(csv.DictReader(open(run / "tracking_metrics.csv")))
        metrics = json.load(open(run / "metrics.json"))

    gospa = GOSPAMetric(c=CUTOFF_M, p=2, measure=Euclidean(mapping=(0, 1)))
    ospa = OSPAMetric(c=CUTOFF_M, p=2, measure=Euclidean(mapping=(0, 1)))
    failures, compared, worst = [], 0, 0.0

    def close(label, ours, theirs):
        nonlocal compared, worst
        compared += 1
        scale = max(abs(theirs), 1e-300)
        worst = max(worst, abs(ours - theirs) / scale if theirs != 0 else abs(ours))
        if not math.isclose(ours, theirs, rel_tol=REL_TOL, abs_tol=1e-9):
            failures.append(f"{label}: semta {ours!r}, Stone Soup {theirs!r}")

    unit_rows = [r for r in rows if r["unit"] != "multistatic"]
    assert len(unit_rows) == len(truth), f"{len(unit_rows)} unit rows for {len(truth)} truth frames"
    with_tracks = with_both_parts = 0
    for r in unit_rows:
        key = (r["unit"], int(r["frame"]))
        stamp = EPOCH + datetime.timedelta(seconds=int(r["frame"]))
        truth_states, track_states = states(truth[key], stamp), states(tracks.get(key, []), stamp)
        assert int(r["truths"]) == len(truth_states) and int(r["tracks"]) == len(track_states), (r, key)
        with_tracks += bool(track_states)
        g, _ = gospa.compute_gospa_metric(track_states, truth_states)
        o = ospa.compute_OSPA_distance(track_states, truth_states)
        label = f"unit {key[0]} frame {key[1]}"
        close(label + " gospa", float(r["gospa_m"]), g.value["distance"])
        close(label + " localisation", float(r["gospa_localisation_m2"]), g.value["localisation"])
        close(label + " missed", float(r["gospa_missed_m2"]), g.value["missed"])
        close(label + " false", float(r["gospa_false_m2"]), g.value["false"])
        close(label + " ospa", float(r["ospa_m"]), o.value)
        with_both_parts += g.value["localisation"] > 0 and g.value["missed"] > 0
    # The scene must exercise the metric: frames with tracks, frames with a target missed.
    assert with_tracks > 0, "no frame with a confirmed track: the comparison would be empty"
    assert any(float(r["gospa_missed_m2"]) > 0 for r in unit_rows), "no target ever missed"

    assert metrics["tracking_metrics_definitions"]["cutoff_m"] == CUTOFF_M, metrics["tracking_metrics_definitions"]
    for u in metrics["units"]:
        mine = [r for r in unit_rows if r["unit"] == str(u["unit"])]
        tm = u["tracking_metrics"]
        assert tm["frames"] == len(mine)
        for column, value in [("gospa_m", tm["gospa_mean"]["distance_m"]),
                              ("gospa_localisation_m2", tm["gospa_mean"]["localisation_m2"]),
                              ("gospa_missed_m2", tm["gospa_mean"]["missed_m2"]),
                              ("gospa_false_m2", tm["gospa_mean"]["false_m2"]), ("ospa_m", tm["ospa_mean_m"])]:
            close(f"unit {u['unit']} mean {column}", value, sum(float(r[column]) for r in mine) / len(mine))
        siap = tm["siap"]
        assert 0 <= siap["completeness"] <= 1 and 0 <= siap["spuriousness"] <= 1, siap

    if failures:
        print(f"{len(failures)} of {compared} values differ beyond {REL_TOL} relative:")
        for f in failures[:20]:
            print("  " + f)
        sys.exit(1)
    print(f"tracking_metrics.csv = Stone Soup GOSPA/OSPA (c = {CUTOFF_M} m): {compared} values over "
          f"{len(unit_rows)} frames ({with_tracks} with tracks, {with_both_parts} with a target found and one missed), "
          f"worst relative difference {worst:.2e}")


if __name__ == "__main__":
    main()
