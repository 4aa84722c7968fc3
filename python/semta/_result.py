"""semta.Result: one run's outputs as pandas DataFrames (the columns of the
run directory's CSV files, docs/run-directory.md), metrics.json as a dict,
the derived radar, and the saved frame's cubes as numpy arrays.

A result of semta.run holds the library's report: each table is made when
first read, from the same rows the CSV writer writes (so a DataFrame holds
what the CSV file holds, bit for bit), and the cubes are views of the
report's memory (no copy; each array keeps the report alive). A result of
semta.open reads the same things from a run directory.
"""
import io
import json
from pathlib import Path

# Table name -> file name in a run directory.
TABLES = {
    "units": "units.csv",
    "truth": "truth.csv",
    "detections": "detections.csv",
    "tracks": "tracks.csv",
    "tracks_smoothed": "tracks_smoothed.csv",
    "tracks_multi": "tracks_multi.csv",
    "errors": "errors.csv",
    "tracking_metrics": "tracking_metrics.csv",
}
CUBES = ("rx_signal", "rx_sum", "correlation_spectrum", "range_cube", "rd_power", "incoherent_power", "hit_mask")


def read_table(source):
    """A CSV file (path or text) as semta writes it: numbers round-trip exactly
    (semta writes the shortest text that does; pandas 3 parses it exactly by
    default, earlier versions with float_precision="round_trip")."""
    import pandas as pd

    exact = {} if int(pd.__version__.split(".")[0]) >= 3 else {"float_precision": "round_trip"}
    return pd.read_csv(io.StringIO(source) if isinstance(source, str) else source, **exact)


class Result:
    """One run: truth, detections, tracks, tracks_smoothed, tracks_multi,
    errors, tracking_metrics (GOSPA, OSPA per unit and frame) and units as DataFrames; metrics (dict), radar (dict: metrics.json's
    `radar` block), frame (the saved frame's attributes and cubes), scene,
    directory (None unless written or opened)."""

    def __init__(self, _report=None, _directory=None, _processed=False):
        self._report = _report
        self.directory = Path(_directory) if _directory else None
        self._processed = _processed
        self._cache = {}

    # -- tables -------------------------------------------------------------
    def table(self, name):
        """The table `name` (a key of semta._result.TABLES) as a DataFrame."""
        if name not in TABLES:
            raise KeyError(f"no table {name!r}; expected one of {', '.join(TABLES)}")
        if name not in self._cache:
            if self._report is not None:
                self._cache[name] = read_table(self._report.table(name))
            else:
                path = self.directory / TABLES[name]
                if not path.exists():
                    raise FileNotFoundError(f"{path}: not in this run directory (docs/run-directory.md says when it is written)")
                self._cache[name] = read_table(path)
        return self._cache[name]

    truth = property(lambda self: self.table("truth"))
    detections = property(lambda self: self.table("detections"))
    tracks = property(lambda self: self.table("tracks"))
    tracks_smoothed = property(lambda self: self.table("tracks_smoothed"))
    tracks_multi = property(lambda self: self.table("tracks_multi"))
    errors = property(lambda self: self.table("errors"))
    tracking_metrics = property(lambda self: self.table("tracking_metrics"))
    units = property(lambda self: self.table("units"))

    @property
    def measurement_variances(self):
        """Each measurement's error variances (the tracker's R), one row per
        row of `detections`: range_var_m2, range_glint_var_m2,
        radial_velocity_var_m2ps2, angle_var_rad2. Only for a run in this
        process: the run directory's files do not hold them."""
        if self._report is None:
            raise ValueError(f"{self.directory}: a run directory holds no measurement variances "
                             "(run the scene with semta.run, or pass the variances yourself)")
        if "variances" not in self._cache:
            import pandas as pd

            self._cache["variances"] = pd.DataFrame(dict(self._report.measurement_variances()))
        return self._cache["variances"]

    # -- metrics, radar, scene ----------------------------------------------
    @property
    def metrics(self):
        if "metrics" not in self._cache:
            if self._report is not None:
                self._cache["metrics"] = json.loads(self._report.metrics_json())
            else:
                self._cache["metrics"] = json.loads((self.directory / "metrics.json").read_text())
        return self._cache["metrics"]

    @property
    def radar(self):
        """The derived radar (wavelength, bins, n_fft, ...): metrics.json's `radar`."""
        return self.metrics.get("radar", {})

    @property
    def scene(self):
        from ._scene import Scene

        if "scene" not in self._cache:
            if self._report is not None:
                self._cache["scene"] = Scene.resolved(self._report.scene)
            else:
                self._cache["scene"] = Scene.from_file(self.directory / "scenario.toml")
        return self._cache["scene"]

    # -- the saved frame ----------------------------------------------------
    @property
    def frame(self):
        """The saved frame (save_mat; [simulation] saved_unit, saved_frame): its
        `unit`, `frame`, `steer_angle_rad`, `integration` and the cubes named as
        in run.h5's /frame (rx_signal, rx_sum, correlation_spectrum,
        range_cube, rd_power, incoherent_power, hit_mask). Empty without save_mat."""
        if "frame" not in self._cache:
            if self._report is not None:
                d = dict(self._report.saved_frame())
            else:
                d = _frame_from_h5(self.directory / "run.h5")
            self._cache["frame"] = {k: v for k, v in d.items() if v is not None}
        return self._cache["frame"]

    @property
    def cubes(self):
        """The saved frame's cubes alone: name -> numpy array."""
        return {k: v for k, v in self.frame.items() if k in CUBES}

    # -- the rest -----------------------------------------------------------
    @property
    def device(self):
        return self._report.device if self._report is not None else self.metrics.get("device")

    @property
    def wall_s(self):
        return self._report.wall_s if self._report is not None else self.metrics.get("wall_s")

    @property
    def setup_s(self):
        """Seconds this run spent before its first frame (0 when a Session reused everything)."""
        return self._report.setup_s if self._report is not None else self.metrics.get("setup_s")

    def save(self, out="results"):
        """Writes the run directory `semta run --out OUT` writes (figures aside); its path."""
        if self._report is None:
            raise ValueError(f"{self.directory}: this result is a run directory already")
        self.directory = Path(self._report.write(str(out), self._processed))
        return self.directory

    def __repr__(self):
        where = f" in {self.directory}" if self.directory else ""
        return f"<semta.Result{where}>"


def _frame_from_h5(path):
    if not path.exists():
        return {}
    import h5py

    out = {}
    with h5py.File(path, "r") as f:
        if "frame" not in f:
            return {}
        g = f["frame"]
        for k, v in g.attrs.items():
            out[k] = v.decode() if isinstance(v, bytes) else (v.item() if hasattr(v, "item") else v)
        if "steer_angle_deg" in out:
            import math

            out["steer_angle_rad"] = math.radians(out.pop("steer_angle_deg"))
        for name in CUBES:
            if name in g:
                out[name] = g[name][()]
    return out
