"""The run directory as the figures read it: its CSV files (checked for
truncation), metrics.json, scenario.toml and run.h5, opened lazily by Run.

The layout is the run-directory contract (host/io/run_writer.cpp and
host/io/run_h5.cpp write it). What the engine derived is read, never derived
again here: the radar (metrics.json "radar": bin sizes, the unambiguous
velocity, the noise power), the errors against truth with their on-target flags
(errors.csv) and their criteria (metrics.json "definitions"), the target aspect
(run.h5 /truth/aspect_deg).
"""
import csv
import json
import tomllib
from pathlib import Path

import numpy as np


class LeftOut(Exception):
    """A figure this run cannot have; the message says why."""


class UsageError(Exception):
    """Bad command line or not a run directory: exit 2 with one line."""


class CorruptFile(Exception):
    """A file of the run directory that semta cannot have written (truncated,
    not parseable): exit 2 naming it, and draw nothing more."""


class Table:
    """Columns of a CSV file (floats, or str where asked), all of one length."""

    def __init__(self, cols, n):
        self.cols = cols
        self.n = n

    def __getitem__(self, name):
        return self.cols[name]

    def __contains__(self, name):
        return name in self.cols

    def where(self, mask):
        mask = np.asarray(mask, bool)
        return Table({k: v[mask] for k, v in self.cols.items()}, int(mask.sum()))

    def sorted_by(self, name):
        order = np.argsort(self.cols[name], kind="stable")
        return Table({k: v[order] for k, v in self.cols.items()}, self.n)

    def ints(self, name):
        return self.cols[name].astype(np.int64)


def read_csv(path, text_cols=()):
    # semta writes a header, rows of the header's width, and a final newline:
    # anything else is a truncated or damaged file, never an empty result.
    try:
        with open(path, newline="") as f:
            text = f.read()
    except UnicodeDecodeError:
        raise CorruptFile(f"{path}: not a text CSV file (corrupt)") from None
    if not text.endswith("\n"):
        raise CorruptFile(f"{path}: truncated (no final newline)" if text else f"{path}: empty (no header)")
    rows = list(csv.reader(text.splitlines()))
    header, body = rows[0], rows[1:]
    for i, r in enumerate(body):
        if len(r) != len(header):
            raise CorruptFile(f"{path}: line {i + 2} has {len(r)} fields, the header {len(header)} (truncated or corrupt)")
    cols = {}
    for j, name in enumerate(header):
        values = [r[j] for r in body]
        if name in text_cols:
            cols[name] = np.array(values, dtype=object)
        else:
            try:
                cols[name] = np.array([float(v) for v in values], dtype=float)
            except ValueError as e:
                raise CorruptFile(f"{path}: column {name}: {e} (corrupt)") from None
    return Table(cols, len(body))


class Run:
    """Lazy access to the files of one run directory."""

    def __init__(self, path):
        self.dir = Path(path)
        with open(self.dir / "scenario.toml", "rb") as f:
            self.scene = tomllib.load(f)
        self._csv = {}
        self._h5 = None
        self._h5_tried = False
        self._metrics = None

    def get(self, *keys, default=None):
        node = self.scene
        for k in keys:
            if not isinstance(node, dict) or k not in node:
                return default
            node = node[k]
        return node

    def radar(self, name):
        """A quantity of the derived radar (sim::derive_radar), as metrics.json "radar" records it."""
        m = self.metrics()
        if not m or name not in m.get("radar", {}):
            raise LeftOut(f"no {name} in metrics.json \"radar\" (the derived radar of the run)")
        return float(m["radar"][name])

    @property
    def unambiguous_velocity_mps(self):
        """The Doppler axis spans +- this (lambda prf / 4)."""
        return self.radar("unambiguous_velocity_mps")

    @property
    def range_bin_m(self):
        """One range cell, c / (2 f_s)."""
        return self.radar("range_bin_m")

    @property
    def velocity_bin_mps(self):
        """One Doppler cell in radial velocity, lambda prf / (2 n_p)."""
        return self.radar("velocity_bin_mps")

    def definition(self, name):
        """A criterion of the errors against truth (metrics.json units[].errors.definitions)."""
        m = self.metrics() or {}
        for u in m.get("units", []):
            d = u.get("errors", {}).get("definitions", {})
            if name in d:
                return float(d[name])
        raise LeftOut(f"no {name} in metrics.json error definitions")

    def csv(self, name, why_missing, text_cols=()):
        if name not in self._csv:
            path = self.dir / name
            if not path.is_file():
                raise LeftOut(f"no {name} ({why_missing})")
            self._csv[name] = read_csv(path, text_cols)
        return self._csv[name]

    def has(self, name):
        return (self.dir / name).is_file()

    def truth_all(self):
        """truth.csv: one row per unit, frame and target (`target` its name)."""
        t = self.csv("truth.csv", "the run wrote no truth", text_cols=("target",))
        if t.n == 0:
            raise LeftOut("truth.csv has no rows")
        return t

    def target_names(self):
        """The scene's targets in scene order (truth.csv lists them in that order per frame)."""
        names = []
        for name in self.truth_all()["target"]:
            if name not in names:
                names.append(name)
        return names

    def truth(self):
        """The first target's truth (the only one of a one-target scene): one row per unit and frame."""
        t = self.truth_all()
        first = self.target_names()[0]
        return t if len(self.target_names()) == 1 else t.where(t["target"] == first)

    def truth_of(self, name):
        t = self.truth_all()
        return t.where(t["target"] == name)

    def units(self):
        return self.csv("units.csv", "the run wrote no units")

    def detections(self):
        return self.csv("detections.csv", "the run wrote no detections")

    def tracks(self):
        return self.csv("tracks.csv", "save_track_single = false", text_cols=("status",))

    def tracks_smoothed(self):
        """tracks_smoothed.csv, or None when the run has none (bi_single = false)."""
        if not self.has("tracks_smoothed.csv"):
            return None
        return self.csv("tracks_smoothed.csv", "bi_single = false", text_cols=("status",))

    def errors(self):
        """errors.csv: per unit and frame, each measurement and the nearest confirmed track against the truth."""
        return self.csv("errors.csv", "the run wrote no errors against truth", text_cols=("source", "target"))

    def tracks_multi(self):
        """tracks_multi.csv: the multistatic track (one row per frame it exists)."""
        if not self.has("tracks_multi.csv"):
            n = self.get("multi", "num_receivers", default=1)
            if n is not None and int(n) < 2:
                raise LeftOut("num_receivers = 1: no multistatic fusion (no tracks_multi.csv)")
            raise LeftOut("no tracks_multi.csv (save_track = false)")
        t = self.csv("tracks_multi.csv", "no multistatic track", text_cols=("status",))
        if t.n == 0:
            raise LeftOut("tracks_multi.csv has no rows (no unit ever had a confirmed track)")
        return t

    def multistatic_errors(self):
        m = self.metrics()
        return (m or {}).get("multistatic") or {}

    def metrics(self):
        if self._metrics is None and self.has("metrics.json"):
            path = self.dir / "metrics.json"
            try:
                with open(path) as f:
                    self._metrics = json.load(f)
            except (json.JSONDecodeError, UnicodeDecodeError) as e:
                raise CorruptFile(f"{path}: not valid JSON ({e}; truncated or corrupt)") from None
        return self._metrics

    def unit_errors(self, unit):
        m = self.metrics()
        if not m:
            return None
        for u in m.get("units", []):
            if int(u.get("unit", -1)) == unit:
                return u.get("errors")
        return None

    def h5(self):
        if not self._h5_tried:
            self._h5_tried = True
            path = self.dir / "run.h5"
            if path.is_file():
                import h5py
                try:
                    self._h5 = h5py.File(path, "r")
                except OSError as e:
                    raise CorruptFile(f"{path}: not a readable HDF5 file ({e}; truncated or corrupt)") from None
        if self._h5 is None:
            raise LeftOut("no run.h5 (save_mat = false)")
        return self._h5

    def check_files(self):
        """Reads every CSV, metrics.json and the run.h5 header that the run has; raises CorruptFile."""
        text_cols = {"tracks.csv": ("status",), "tracks_smoothed.csv": ("status",), "errors.csv": ("source", "target"),
                     "truth.csv": ("target",)}
        for name in ("units.csv", "truth.csv", "detections.csv", "tracks.csv", "tracks_smoothed.csv", "errors.csv"):
            if self.has(name):
                self.csv(name, "", text_cols=text_cols.get(name, ()))
        self.metrics()
        if self.has("run.h5"):
            try:
                self.h5()
            except LeftOut:
                pass

    def close(self):
        if self._h5 is not None:
            self._h5.close()


def text_attr(v):
    if isinstance(v, bytes):
        return v.decode()
    if isinstance(v, np.ndarray) and v.dtype.kind in "SO":
        v = v.item()
        return v.decode() if isinstance(v, bytes) else str(v)
    return str(v)


def unit_ids(run):
    ids = set()
    for getter in (run.units, run.truth):
        try:
            ids.update(int(u) for u in getter()["unit"])
        except LeftOut:
            pass
    return sorted(ids)


def wrap_velocity(v, half):
    """v folded into the Doppler axis' unambiguous interval [-half, half)."""
    return (np.asarray(v, float) + half) % (2.0 * half) - half


def trajectory_from_truth(truth):
    t = truth.sorted_by("time_s")
    _, first = np.unique(np.round(t["time_s"], 9), return_index=True)
    return t.where(np.isin(np.arange(t.n), first))
