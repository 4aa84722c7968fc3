#!/usr/bin/env python3
"""Per-run overhead of semta.Session against the CLI campaign's per-trial
overhead, measured in the same run (bench/README.md, "Python Session").

The same trials both ways: the default scene with one unit and 0.4 s
simulated (BM_CampaignJobs's trial), trials 0..N-1. For each trial,
overhead = wall time of the whole trial as its caller sees it minus the
engine's own wall time (Result.wall_s; trials.csv wall_s), i.e. what the
caller's loop costs around the engine:
  - Python: Session.run from a Python loop (scene built with Scene.set each
    time, as a custom Monte Carlo would), plus reading result.detections;
  - baseline: `semta campaign` (jobs 1) of the same trials, whole command,
    (elapsed - sum of wall_s) / N: process start, scene loading, the record
    of each trial (fsync), the tables;
  - semta.campaign in this process, the same way.
wall_s includes the trial's setup (context, programs, FFT plans: paid by the
first trial on every side, 0 after), so it is not overhead; it is printed apart.
batch = 1: a batched campaign reports each trial the batch's wall time.

Usage: PYTHONPATH=build/release/python:python python3 bench/python_session_overhead.py \
         build/release/semta [N]
"""
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import semta
from semta import _toml
from semta._result import read_table

SET = ["multi.num_receivers=1", "multi.simulation_time=0.4"]


def python_loop(n):
    session = semta.Session()
    base = semta.Scene.default(set=SET)
    overheads, setups, engine = [], [], []
    for t in range(n):
        start = time.perf_counter()
        r = session.run(base.set("simulation.trial", t), progress=False)
        r.detections  # noqa: B018  (what a loop reads: the DataFrame is made here)
        wall = time.perf_counter() - start
        setups.append(r.setup_s)
        overheads.append(wall - r.wall_s)  # wall_s includes the run's setup_s
        engine.append(r.wall_s)
    return overheads, setups, engine


def cli_campaign(binary, n, folder):
    spec = Path(folder) / "bench.toml"
    spec.write_text(_toml.dumps({"campaign": {"name": "bench", "scene": "default", "trials": n, "seed": 1, "batch": 1,
                                               "set": SET}}))
    start = time.perf_counter()
    subprocess.run([binary, "campaign", str(spec), "--jobs", "1", "--out", str(Path(folder) / "cli")], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    elapsed = time.perf_counter() - start
    trials = read_table(Path(folder) / "cli" / "trials.csv")
    return elapsed, trials


def in_process_campaign(n, folder):
    start = time.perf_counter()
    c = semta.campaign({"campaign": {"name": "bench", "scene": "default", "trials": n, "seed": 1, "batch": 1,
                                     "set": SET}},
                       out=Path(folder) / "py", progress=False)
    return time.perf_counter() - start, c.trials


def main():
    binary = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 16
    with tempfile.TemporaryDirectory() as folder:
        cli_elapsed, cli_trials = cli_campaign(binary, n, folder)
        py_over, py_setup, py_engine = python_loop(n)
        camp_elapsed, camp_trials = in_process_campaign(n, folder)
    # wall_s (trials.csv, Result.wall_s) includes the trial's setup_s.
    cli_over = (cli_elapsed - cli_trials.wall_s.sum()) / n
    camp_over = (camp_elapsed - camp_trials.wall_s.sum()) / n
    print(f"trials: {n} x (default scene, 1 unit, 0.4 s, batch 1); engine wall per trial, median: "
          f"CLI campaign {cli_trials.wall_s.median():.3f} s, Python Session {statistics.median(py_engine):.3f} s")
    print(f"semta.Session.run from Python: overhead per run median {1e3 * statistics.median(py_over):.2f} ms, "
          f"mean {1e3 * statistics.mean(py_over):.2f} ms (first run's setup {py_setup[0]:.3f} s, later {max(py_setup[1:]):.4f} s)")
    print(f"baseline `semta campaign` (jobs 1), same run: overhead per trial {1e3 * cli_over:.2f} ms "
          f"(whole command {cli_elapsed:.2f} s: process start, loading, records, tables; first trial's setup "
          f"{cli_trials.time_setup_s.iloc[0]:.3f} s)")
    print(f"semta.campaign in this process: overhead per trial {1e3 * camp_over:.2f} ms (elapsed {camp_elapsed:.2f} s)")


if __name__ == "__main__":
    main()
