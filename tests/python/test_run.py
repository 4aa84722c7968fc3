"""semta.run against `semta run`: the same tables, bit for bit (given the
same FFT plans: conftest.py), the metrics, the saved frame's cubes without
a copy, Session reuse, the GIL and Ctrl-C."""
import os
import signal
import threading

import numpy as np
import pandas as pd
import pytest

import semta
from semta._result import TABLES, read_table

from conftest import SHORT


def assert_same_table(a, b):
    pd.testing.assert_frame_equal(a, b, check_exact=True)


@pytest.mark.parametrize("name", ["detections", "tracks", "tracks_smoothed", "tracks_multi", "truth", "errors",
                                  "tracking_metrics", "units"])
def test_tables_are_the_cli_csv_files_bit_for_bit(short_result, short_cli_dir, name):
    table = short_result.table(name)
    assert len(table) > 0
    assert_same_table(table, read_table(short_cli_dir / TABLES[name]))


def test_metrics_and_radar(short_result, short_cli_dir):
    m = short_result.metrics
    assert set(m) >= {"units", "multistatic", "radar"}
    assert short_result.radar["n_fft"] > 0
    cli_units = semta.open(short_cli_dir).metrics["units"]
    for a, b in zip(m["units"], cli_units):  # the errors; the measured times differ
        assert a["errors"] == b["errors"]
    assert m["multistatic"] == semta.open(short_cli_dir).metrics["multistatic"]


def test_open_a_run_directory_gives_the_same_tables(short_result, short_cli_dir):
    opened = semta.open(short_cli_dir)
    assert isinstance(opened, semta.Result)
    assert_same_table(opened.detections, short_result.detections)
    assert opened.scene["multi.simulation_time"] == 2.0


def test_save_writes_the_files_semta_run_writes(short_result, short_cli_dir, tmp_path):
    made = short_result.save(tmp_path)
    for name in ("detections.csv", "tracks.csv", "tracks_multi.csv", "truth.csv", "errors.csv", "units.csv"):
        assert (made / name).read_bytes() == (short_cli_dir / name).read_bytes(), name


def test_saved_frame_cubes_are_views_of_the_report():
    r = semta.run(set={**SHORT, "multi.simulation_time": 0.3, "simulation.save_mat": True}, progress=False)
    cubes = r.cubes
    n_p, n_s = r.scene["radar.n_p"], r.radar["samples_per_pri"]
    assert cubes["rd_power"].shape == (n_p, n_s)
    assert cubes["rx_sum"].dtype == np.complex128
    assert not cubes["rd_power"].flags.writeable and not cubes["rd_power"].flags.owndata
    again = r.cubes["rd_power"]
    assert np.shares_memory(cubes["rd_power"], again)  # the report's memory, not a copy
    del r
    assert np.isfinite(again).all()  # the array keeps the report alive


def test_session_reuses_its_chain_and_gives_the_same_runs(short_result):
    quick = {"multi.simulation_time": 0.5}
    with semta.Session() as s:
        first = s.run(set=quick, progress=False)
        second = s.run(set=quick, progress=False)
        assert s.chains_built == 1  # the second run of the shape built nothing
        third = s.run(set=SHORT, progress=False)  # another simulation_time: the same shape
        assert s.chains_built == 1
    assert_same_table(first.detections, second.detections)
    assert_same_table(third.tracks_multi, short_result.tracks_multi)


def test_gil_is_released_while_a_run_computes():
    ticks = 0
    done = threading.Event()

    def work():
        semta.run(set={"multi.simulation_time": 0.5}, progress=False)
        done.set()

    t = threading.Thread(target=work)
    t.start()
    while not done.is_set():
        ticks += 1
        done.wait(0.001)
    t.join()
    assert ticks > 10  # this thread kept running Python while the run computed


def test_ctrl_c_stops_the_run_and_raises_keyboard_interrupt():
    frames = []

    def progress(unit, units, frame, frames_total):
        frames.append(frame)
        if len(frames) == 5:
            os.kill(os.getpid(), signal.SIGINT)

    with pytest.raises(KeyboardInterrupt):
        semta.run(set=SHORT, progress=progress)
    assert len(frames) < 3 * 78  # stopped between frames, long before the end


def test_an_exception_in_the_progress_callback_stops_the_run():
    def progress(*_):
        raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        semta.run(set=SHORT, progress=progress)


def test_bad_key_in_run_raises_scene_error():
    with pytest.raises(semta.SceneError) as e:
        semta.run(set={"radar.prff": 1})
    assert e.value.key == "radar.prff"
