"""semta.campaign: a Monte Carlo campaign (scenarios/campaigns/README.md) in
this process, from a campaign file or the same content as a dict, into a
campaign directory; its trials and summary as DataFrames."""
import json
import os
import tempfile
from pathlib import Path

from . import _progress, _toml
from ._native import device_used, mark_device_used, native
from ._result import read_table
from ._run import _main_thread


class CampaignResult:
    """A campaign directory: trials (trials.csv), summary (summary.csv) as
    DataFrames, summary_json (summary.json), campaign (campaign.toml as a dict)."""

    def __init__(self, directory):
        self.directory = Path(directory)
        self._cache = {}

    def _csv(self, name):
        if name not in self._cache:
            self._cache[name] = read_table(self.directory / name)
        return self._cache[name]

    trials = property(lambda self: self._csv("trials.csv"))
    summary = property(lambda self: self._csv("summary.csv"))

    @property
    def summary_json(self):
        return json.loads((self.directory / "summary.json").read_text())

    @property
    def campaign(self):
        from ._scene import tomllib

        return tomllib.loads((self.directory / "campaign.toml").read_text())

    def __repr__(self):
        return f"<semta.CampaignResult in {self.directory}>"


def campaign(campaign, *, out=None, jobs=1, batch=0, progress=None):
    """Runs a campaign as `semta campaign` does and returns its CampaignResult.

    campaign: a campaign file (path), or its content as a dict
    ({"campaign": {"name": ..., "scene": "default", "trials": 4, "set": [...]},
    "fidelity": [{"name": ..., "set": [...]}, ...], "sweep": ...}; a relative
    scene path is taken from the working directory). out: the campaign
    directory (default: a new temporary folder, kept). jobs: worker processes
    (forked; refused once this process has run anything on a device,
    since a fork cannot use that device state); batch: trials per device batch (0: the file's).
    """
    if isinstance(campaign, dict):
        text, source, base = _toml.dumps(campaign), "<campaign dict>", os.getcwd()
    else:
        path = Path(campaign)
        text, source, base = path.read_text(), str(path), str(path.parent)
    if int(jobs) > 1 and device_used():
        raise ValueError(f"jobs={jobs}: the workers are forked from this process, which has already run on an "
                         "OpenCL device (semta.run, Session, process or campaign) and a fork cannot use that "
                         "device state; run the campaign with jobs=1, or first in a fresh process")
    if out is None:
        out = Path(tempfile.mkdtemp(prefix="semta-campaign-")) / "campaign"
    if int(jobs) == 1:
        mark_device_used()
    want = _progress.wanted(progress)
    bar = _progress.Bar("semta campaign", "trial") if want else None
    try:
        directory = native().run_campaign(text, source, base, str(out), int(jobs), int(batch),
                                          bar.update if bar else None, _main_thread())
    finally:
        if bar:
            bar.close()
    return CampaignResult(directory)
