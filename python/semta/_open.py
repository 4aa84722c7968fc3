"""semta.open: an existing run directory or campaign directory as the
objects semta.run and semta.campaign return."""
from pathlib import Path

from ._campaign import CampaignResult
from ._result import Result


def open(path):  # noqa: A001 (semta.open, in the manner of h5py.File / xarray.open_dataset)
    """A run directory -> semta.Result; a campaign directory -> semta.CampaignResult."""
    p = Path(path)
    if (p / "campaign.toml").is_file():
        return CampaignResult(p)
    if (p / "scenario.toml").is_file():
        return Result(_directory=p)
    raise FileNotFoundError(f"{p}: expected a run directory (scenario.toml) or a campaign directory (campaign.toml)")
