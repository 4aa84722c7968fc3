"""semta.campaign (file or dict) and semta.process (recordings)."""
import pandas as pd
import pytest

import semta
from semta._result import read_table

from conftest import run_cli

TINY = {
    "campaign": {"name": "tiny", "scene": "default", "trials": 2, "seed": 1, "set": ["multi.simulation_time=0.5"]},
    "fidelity": [{"name": "fp32", "set": ["simulation.precision=single"]},
                 {"name": "no_simulation", "set": ["simulation.no_simulation=true"]}],
}


def test_campaign_from_a_dict(tmp_path):
    c = semta.campaign(TINY, out=tmp_path / "c", progress=False)
    assert list(c.trials.fidelity) == ["fp32", "fp32", "no_simulation", "no_simulation"]
    assert len(c.summary) == 2 and "wall_s" in c.trials.columns
    opened = semta.open(c.directory)
    pd.testing.assert_frame_equal(opened.trials, c.trials, check_exact=True)
    assert c.campaign["campaign"]["trials"] == 2


def test_campaign_from_a_file_needs_a_new_directory(tmp_path):
    f = tmp_path / "tiny.toml"
    from semta import _toml

    f.write_text(_toml.dumps({**TINY, "fidelity": TINY["fidelity"][1:]}))
    c = semta.campaign(f, out=tmp_path / "c", progress=False)
    assert len(c.trials) == 2
    with pytest.raises(ValueError, match="already holds a campaign"):
        semta.campaign(f, out=tmp_path / "c", progress=False)


def test_campaign_bad_key_names_it(tmp_path):
    bad = {**TINY, "campaign": {**TINY["campaign"], "set": ["radar.prff=1"]}}
    with pytest.raises(semta.SceneError) as e:
        semta.campaign(bad, out=tmp_path / "c", progress=False)
    assert "prff" in str(e.value)


def test_process_of_a_recording_gives_the_runs_detections(tmp_path):
    run_dir = run_cli(["run", "--set", "multi.simulation_time=0.5", "--set", "simulation.save_sigmf=true",
                       "--set", "multi.num_receivers=1"], tmp_path / "run")
    recordings = sorted(run_dir.rglob("*.sigmf-meta"))
    assert recordings
    r = semta.process(recordings)
    pd.testing.assert_frame_equal(r.detections, read_table(run_dir / "detections.csv"), check_exact=True)


def test_jobs_after_a_device_run_are_refused(short_result, tmp_path):
    # short_result ran on the device in this process: forked workers would hang on its PoCL state.
    with pytest.raises(ValueError, match="fork cannot use that device state"):
        semta.campaign(TINY, out=tmp_path / "c", jobs=2, progress=False)
