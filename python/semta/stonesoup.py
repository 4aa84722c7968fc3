"""Stone Soup adapters: a semta run's measurements as Stone Soup Detections
(with a measurement model carrying each measurement's own error variances),
its truth as GroundTruthPaths and its tracks as Tracks, so that any Stone
Soup tracker or metric runs on semta's measurements.

States are Stone Soup's 2D constant-velocity order [x, vx, y, vy] (m, m/s),
in semta's global frame (x east, y north). A measurement is what semta's
tracker takes (host/track): slant range, radial velocity (positive
receding) and the cone angle from the unit's broadside (positive toward the
array axis), of a target at the tracker's known altitude
(metrics.json radar.target_altitude_m): SemtaRadarMeasurement is that
function of the state, its noise covariance diag(range_var, radial_velocity_var,
angle_var) the variances semta's estimator gave that measurement
(semta.Result.measurement_variances). Times are datetimes EPOCH + time_s.

    import semta, semta.stonesoup as sss
    result = semta.run(set={"multi.simulation_time": 2.0})
    feed = sss.detection_feed(result)        # [(time, {Detection, ...}), ...]
    truths = sss.ground_truth_paths(result)  # {GroundTruthPath}
    tracks = sss.tracks(result)              # {Track} of semta's own tracker

Needs the stonesoup package (pip install stonesoup).
"""
from datetime import datetime, timedelta

import numpy as np
from stonesoup.base import Property
from stonesoup.models.base import ReversibleModel
from stonesoup.models.measurement.nonlinear import NonLinearGaussianMeasurement
from stonesoup.types.array import StateVector, StateVectors
from stonesoup.types.detection import Detection
from stonesoup.types.groundtruth import GroundTruthPath, GroundTruthState
from stonesoup.types.state import State
from stonesoup.types.track import Track

EPOCH = datetime(2000, 1, 1)


def timestamp(time_s):
    """semta's time (s from the scene's start) as the datetime the adapters use."""
    return EPOCH + timedelta(seconds=float(time_s))


def seconds(ts):
    """The inverse of timestamp()."""
    return (ts - EPOCH).total_seconds()


class SemtaRadarMeasurement(NonLinearGaussianMeasurement, ReversibleModel):
    """One semta unit's measurement of a target at a known altitude:
    [range_m, radial_velocity_mps, angle_rad] of a state [x, vx, y, vy].

    range = |p - u| with p = (x, y, altitude); radial velocity = (p - u) . v / range
    with v = (vx, vy, 0); sin(angle) = (p - u) . axis / range, axis the
    unit's array axis (boresight turned +90 deg; host/sim/geometry.hpp)."""

    unit_position: StateVector = Property(doc="the unit's position (x, y, z), m")
    boresight_rad: float = Property(doc="the unit's boresight azimuth, counter-clockwise from +x")
    target_altitude_m: float = Property(doc="the altitude semta's tracker assumes for the target")
    ndim_state: int = Property(default=4, doc="[x, vx, y, vy]")
    mapping: tuple = Property(default=(0, 2), doc="position components of the state")
    velocity_mapping: tuple = Property(default=(1, 3), doc="velocity components of the state")

    @property
    def ndim_meas(self):
        return 3

    def _geometry(self, sv):
        u = np.asarray(self.unit_position, dtype=float).reshape(3)
        dx = np.asarray(sv[self.mapping[0], :], dtype=float) - u[0]
        dy = np.asarray(sv[self.mapping[1], :], dtype=float) - u[1]
        dz = np.full_like(dx, self.target_altitude_m - u[2])
        vx = np.asarray(sv[self.velocity_mapping[0], :], dtype=float)
        vy = np.asarray(sv[self.velocity_mapping[1], :], dtype=float)
        return dx, dy, dz, vx, vy

    def function(self, state, noise=False, **kwargs):
        sv = state.state_vector
        dx, dy, dz, vx, vy = self._geometry(sv)
        rng = np.sqrt(dx * dx + dy * dy + dz * dz)
        rv = (dx * vx + dy * vy) / rng
        axis = (-np.sin(self.boresight_rad), np.cos(self.boresight_rad))
        angle = np.arcsin(np.clip((dx * axis[0] + dy * axis[1]) / rng, -1.0, 1.0))
        out = StateVectors(np.vstack([rng, rv, angle]))
        if isinstance(noise, bool) or noise is None:
            noise = self.rvs(num_samples=out.shape[1], **kwargs) if noise else 0
        out = out + noise
        return StateVector(out[:, 0]) if out.shape[1] == 1 else out

    def inverse_function(self, detection, **kwargs):
        """The state on the target's altitude that gives this measurement
        (in front of the unit), its velocity the radial velocity along the
        horizontal line of sight."""
        rng, rv, angle = (float(v) for v in np.asarray(detection.state_vector).ravel()[:3])
        u = np.asarray(self.unit_position, dtype=float).reshape(3)
        dz = self.target_altitude_m - u[2]
        along_axis = rng * np.sin(angle)
        ground = max(rng * rng - dz * dz, 0.0)
        along_bore = np.sqrt(max(ground - along_axis * along_axis, 0.0))
        bore = np.array([np.cos(self.boresight_rad), np.sin(self.boresight_rad)])
        axis = np.array([-np.sin(self.boresight_rad), np.cos(self.boresight_rad)])
        d = along_bore * bore + along_axis * axis
        los = d / max(np.hypot(*d), 1e-12)
        v = rv * rng / max(np.hypot(*d), 1e-12) * los
        out = np.zeros((self.ndim_state, 1))
        out[self.mapping[0], 0], out[self.mapping[1], 0] = u[0] + d[0], u[1] + d[1]
        out[self.velocity_mapping[0], 0], out[self.velocity_mapping[1], 0] = v[0], v[1]
        return StateVector(out)


def _units(result):
    return {int(r.unit): (np.array([r.x_m, r.y_m, r.z_m]), np.radians(r.boresight_deg))
            for r in result.units.itertuples()}


def _target_altitude(result):
    return float(result.radar["target_altitude_m"])


def measurement_models(result, variances):
    """One SemtaRadarMeasurement per row of `variances` (the rows of result.detections)."""
    units = _units(result)
    altitude = _target_altitude(result)
    models = []
    for row, var in zip(result.detections.itertuples(), variances.itertuples()):
        position, boresight = units[int(row.unit)]
        models.append(SemtaRadarMeasurement(
            noise_covar=np.diag([var.range_var_m2, var.radial_velocity_var_m2ps2, var.angle_var_rad2]),
            unit_position=StateVector(position), boresight_rad=float(boresight),
            target_altitude_m=altitude))
    return models


def detections(result, units=None, variances=None):
    """The run's measurements as Stone Soup Detections, in the rows of
    result.detections (those of `units` only, when given). Measurements
    without a valid angle (angle_deg nan: no monopulse) are left out: Stone
    Soup cannot weigh a missing component. `variances`: a DataFrame like
    result.measurement_variances (which is the default; a run directory
    needs it given). Each Detection's metadata holds unit, frame, time_s,
    power_db, snr_db, cells and row (its row in result.detections)."""
    variances = result.measurement_variances if variances is None else variances
    table = result.detections
    if len(variances) != len(table):
        raise ValueError(f"variances: expected {len(table)} rows (one per detection), got {len(variances)}")
    models = measurement_models(result, variances)
    wanted = None if units is None else {int(u) for u in np.atleast_1d(units)}
    out = []
    for i, (row, model) in enumerate(zip(table.itertuples(), models)):
        if wanted is not None and int(row.unit) not in wanted:
            continue
        if not np.isfinite(row.angle_deg):
            continue
        out.append(Detection(
            StateVector([row.range_m, row.radial_velocity_mps, np.radians(row.angle_deg)]),
            timestamp=timestamp(row.time_s), measurement_model=model,
            metadata={"unit": int(row.unit), "frame": int(row.frame), "time_s": float(row.time_s),
                      "power_db": float(row.power_db), "snr_db": float(row.snr_db), "cells": int(row.cells),
                      "row": i}))
    return out


def detection_feed(result, units=None, variances=None):
    """What a Stone Soup tracker's `detector` yields: [(time, {Detection})]
    in time order, one entry per frame time (units whose frames fall at the
    same time share one). A frame without a measurement is an empty set, so
    trackers see every scan. Pass it as MultiTargetTracker(detector=feed, ...)."""
    dets = detections(result, units, variances)
    table = result.detections
    frames = result.truth if "truth" in _available(result) else table
    if units is not None:
        frames = frames[frames.unit.isin(list(np.atleast_1d(units)))]
    scans = {timestamp(t): set() for t in sorted(set(frames.time_s))}
    for d in dets:
        scans.setdefault(d.timestamp, set()).add(d)
    return sorted(scans.items(), key=lambda kv: kv[0])


def _available(result):
    try:
        result.truth
        return {"truth"}
    except FileNotFoundError:
        return set()


def ground_truth_paths(result):
    """The truth as GroundTruthPaths of [x, vx, y, vy], one per target
    (truth.csv's `target` column where it has one), at every frame time of
    every unit (each unit's rows sample the one trajectory)."""
    truth = result.truth
    groups = truth.groupby("target") if "target" in truth.columns else [(0, truth)]
    paths = set()
    for target, rows in groups:
        rows = rows.sort_values(["time_s", "unit"], kind="stable").drop_duplicates("time_s")
        path = GroundTruthPath(id=str(target))
        for r in rows.itertuples():
            path.append(GroundTruthState(StateVector([r.x_m, r.vx_mps, r.y_m, r.vy_mps]),
                                         timestamp=timestamp(r.time_s),
                                         metadata={"z_m": float(r.z_m), "target": target}))
        paths.add(path)
    return paths


def tracks(result, smoothed=False, multistatic=False):
    """semta's own tracks as Stone Soup Tracks of [x, vx, y, vy]: each unit's
    tracks (tracks.csv, or tracks_smoothed.csv with smoothed=True; one
    Track per (unit, track)), or the multistatic track (tracks_multi.csv).
    Each State's metadata holds the CSV's variances and status."""
    if multistatic:
        rows = result.tracks_multi
        track = Track(id="multistatic")
        for r in rows.itertuples():
            track.append(State(StateVector([r.x_m, r.vx_mps, r.y_m, r.vy_mps]), timestamp=timestamp(r.time_s)))
            track.states[-1].metadata = {"var_x": r.var_x, "var_y": r.var_y, "cov_xy": r.cov_xy,
                                         "units": int(r.units), "status": r.status}
        return {track} if len(track) else set()
    table = result.tracks_smoothed if smoothed else result.tracks
    out = set()
    for (unit, number), rows in table.groupby(["unit", "track"], sort=True):
        track = Track(id=f"unit{int(unit)}-track{int(number)}")
        for r in rows.sort_values("time_s", kind="stable").itertuples():
            s = State(StateVector([r.x_m, r.vx_mps, r.y_m, r.vy_mps]), timestamp=timestamp(r.time_s))
            s.metadata = {"unit": int(unit), "frame": int(r.frame), "var_x": r.var_x, "var_y": r.var_y,
                          "status": r.status}
            track.append(s)
        out.add(track)
    return out
