"""The Python package's tests (ctest label `python`): pytest against the
extension of the build tree (CMake sets PYTHONPATH=<build>/python:python,
SEMTA_BINARY to the CLI of the same build and SEMTA_SOURCE_DIR).

Bit-identity with the CLI needs the same FFT plans: the in-process runs and
the CLI runs of one session read the same SEMTA_CACHE_DIR (inherited, or
~/.cache/semta), so FFTW's wisdom is the same on both sides."""
import os
import subprocess
from pathlib import Path

import pytest

import semta

# Short scenes keep the suite under a minute: 2 s of the default scene is
# 78 frames per unit, every stage and the multistatic track included.
SHORT = {"multi.simulation_time": 2.0}
SHORT_SET = ["multi.simulation_time=2.0"]


def cli():
    binary = os.environ.get("SEMTA_BINARY")
    if not binary:
        pytest.skip("SEMTA_BINARY (the semta program of this build) is not set")
    return binary


def source_dir():
    return Path(os.environ.get("SEMTA_SOURCE_DIR", Path(__file__).resolve().parents[2]))


def run_cli(args, out):
    """`semta ARGS --out OUT`; the run directory it made."""
    out.mkdir(parents=True, exist_ok=True)
    subprocess.run([cli(), *args, "--out", str(out)], check=True, stdout=subprocess.DEVNULL)
    (made,) = [p for p in out.iterdir() if p.is_dir()]
    return made


@pytest.fixture(scope="session")
def short_result():
    return semta.run(set=SHORT, progress=False)


@pytest.fixture(scope="session")
def short_cli_dir(tmp_path_factory, short_result):
    # After short_result: the in-process run made any FFTW wisdom the CLI then reads.
    return run_cli(["run", *sum((["--set", s] for s in SHORT_SET), [])], tmp_path_factory.mktemp("cli"))
