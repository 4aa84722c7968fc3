"""semta.campaign with forked workers (jobs > 1) in a process that has not
touched a device: the same trials as jobs = 1 (the runner's guarantee). Run
in a fresh interpreter: the rest of the suite runs on the device in its own."""
import subprocess
import sys
import textwrap


def test_jobs_give_the_trials_of_one_job(tmp_path):
    code = textwrap.dedent(f"""
        import semta
        spec = {{"campaign": {{"name": "j", "scene": "default", "trials": 4, "seed": 1,
                              "set": ["multi.simulation_time=0.3", "multi.num_receivers=1"]}}}}
        forked = semta.campaign(spec, out={str(tmp_path / "a")!r}, jobs=2, progress=False).trials
        serial = semta.campaign(spec, out={str(tmp_path / "b")!r}, jobs=1, progress=False).trials
        cols = [c for c in forked.columns if not c.startswith(("wall_", "time_"))]
        assert forked[cols].equals(serial[cols]), (forked[cols], serial[cols])
        print("same", len(forked))
    """)
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True, timeout=300)
    assert "same 4" in out.stdout
