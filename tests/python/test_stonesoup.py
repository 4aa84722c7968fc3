"""Stone Soup peer test: a Stone Soup tracker (EKF, GNN, constant velocity)
run on semta's measurements of the short default scene, fed once from the
CLI's detections.csv by hand and once through semta.stonesoup, gives the
same figures, and they are those of a working tracker on this scene."""
import math

import numpy as np
import pytest

stonesoup = pytest.importorskip("stonesoup")

from stonesoup.dataassociator.neighbour import GNNWith2DAssignment  # noqa: E402
from stonesoup.deleter.time import UpdateTimeStepsDeleter  # noqa: E402
from stonesoup.hypothesiser.distance import DistanceHypothesiser  # noqa: E402
from stonesoup.initiator.simple import MultiMeasurementInitiator  # noqa: E402
from stonesoup.measures import Mahalanobis  # noqa: E402
from stonesoup.models.transition.linear import CombinedLinearGaussianTransitionModel, ConstantVelocity  # noqa: E402
from stonesoup.predictor.kalman import ExtendedKalmanPredictor  # noqa: E402
from stonesoup.tracker.simple import MultiTargetTracker  # noqa: E402
from stonesoup.types.array import StateVector  # noqa: E402
from stonesoup.types.detection import Detection  # noqa: E402
from stonesoup.types.state import GaussianState  # noqa: E402
from stonesoup.updater.kalman import ExtendedKalmanUpdater  # noqa: E402

import semta  # noqa: E402
import semta.stonesoup as sss  # noqa: E402
from semta._result import read_table  # noqa: E402


def stone_soup_tracks(feed):
    """Every unit's measurements into one Stone Soup tracker; its tracks."""
    transition = CombinedLinearGaussianTransitionModel([ConstantVelocity(1.0), ConstantVelocity(1.0)])
    predictor = ExtendedKalmanPredictor(transition)
    updater = ExtendedKalmanUpdater(measurement_model=None)  # each detection carries its own
    hypothesiser = DistanceHypothesiser(predictor, updater, Mahalanobis(), missed_distance=4)
    associator = GNNWith2DAssignment(hypothesiser)
    deleter = UpdateTimeStepsDeleter(time_steps_since_update=12)
    prior = GaussianState(StateVector([0, 0, 0, 0]), np.diag([1e2, 30.0**2, 1e2, 30.0**2]))
    initiator = MultiMeasurementInitiator(prior, deleter=deleter, data_associator=associator, updater=updater,
                                          measurement_model=None, min_points=3)
    tracker = MultiTargetTracker(initiator=initiator, deleter=deleter, detector=feed,
                                 data_associator=associator, updater=updater)
    tracks = set()
    for _, current in tracker:
        tracks |= current
    return tracks


def figures(tracks, truths):
    """Tracks, the longest one's length and its position RMSE against the truth."""
    (truth,) = truths
    at = {s.timestamp: s.state_vector for s in truth}
    longest = max(tracks, key=len)
    err = [float(np.hypot(s.state_vector[0] - at[s.timestamp][0], s.state_vector[2] - at[s.timestamp][2]))
           for s in longest if s.timestamp in at]
    return {"tracks": len(tracks), "longest": len(longest), "rmse_m": math.sqrt(np.mean(np.square(err)))}


def feed_from_csv(run_dir, result):
    """Detections built from detections.csv and units.csv alone, with the
    variances of the same run (they are not in the run directory)."""
    det = read_table(run_dir / "detections.csv")
    units = read_table(run_dir / "units.csv").set_index("unit")
    var = result.measurement_variances
    altitude = result.radar["target_altitude_m"]
    scans = {}
    for t in sorted(set(read_table(run_dir / "truth.csv").time_s)):
        scans[sss.timestamp(t)] = set()
    for i, r in det.iterrows():
        if not np.isfinite(r.angle_deg):
            continue
        u = units.loc[int(r.unit)]
        model = sss.SemtaRadarMeasurement(
            noise_covar=np.diag([var.range_var_m2[i], var.radial_velocity_var_m2ps2[i], var.angle_var_rad2[i]]),
            unit_position=StateVector([u.x_m, u.y_m, u.z_m]), boresight_rad=math.radians(u.boresight_deg),
            target_altitude_m=altitude)
        scans[sss.timestamp(r.time_s)].add(Detection(StateVector([r.range_m, r.radial_velocity_mps,
                                                                  math.radians(r.angle_deg)]),
                                                      timestamp=sss.timestamp(r.time_s), measurement_model=model))
    return sorted(scans.items(), key=lambda kv: kv[0])


def test_the_measurement_model_is_semtas_geometry(short_result):
    # At the truth, the model gives the truth's range, radial velocity and angle (truth.csv).
    truth = short_result.truth
    units = short_result.units.set_index("unit")
    for r in truth.iloc[::40].itertuples():
        u = units.loc[int(r.unit)]
        model = sss.SemtaRadarMeasurement(noise_covar=np.eye(3), unit_position=StateVector([u.x_m, u.y_m, u.z_m]),
                                          boresight_rad=math.radians(u.boresight_deg), target_altitude_m=r.z_m)
        z = model.function(GaussianState(StateVector([r.x_m, r.vx_mps, r.y_m, r.vy_mps]), np.eye(4)))
        assert float(z[0]) == pytest.approx(r.range_m, rel=1e-12)
        assert float(z[1]) == pytest.approx(r.radial_velocity_mps, abs=1e-9)
        assert math.degrees(float(z[2])) == pytest.approx(r.angle_deg, abs=1e-9)
        back = model.inverse_function(Detection(z, measurement_model=model))
        assert float(back[0]) == pytest.approx(r.x_m, abs=1e-6) and float(back[2]) == pytest.approx(r.y_m, abs=1e-6)


def test_adapters_cover_the_run(short_result):
    dets = sss.detections(short_result)
    valid = short_result.detections.angle_deg.notna().sum()
    assert len(dets) == valid > 100
    assert {d.metadata["unit"] for d in dets} == {0, 1, 2}
    (truth,) = sss.ground_truth_paths(short_result)
    assert len(truth) == short_result.truth.time_s.nunique()
    own = sss.tracks(short_result)
    assert len(own) == short_result.tracks.groupby(["unit", "track"]).ngroups
    (multi,) = sss.tracks(short_result, multistatic=True)
    assert len(multi) == len(short_result.tracks_multi)


def test_stone_soup_tracker_on_adapter_detections_reproduces_the_csv_figures(short_result, short_cli_dir):
    truths = sss.ground_truth_paths(short_result)
    from_csv = figures(stone_soup_tracks(feed_from_csv(short_cli_dir, short_result)), truths)
    from_adapter = figures(stone_soup_tracks(sss.detection_feed(short_result)), truths)
    assert from_adapter == from_csv
    # A working tracker: one track holds the target through most of the scans;
    # its position error is that of a measurement-level fusion of three units
    # (semta's own multistatic track: ~1-3 m on this scene).
    assert from_adapter["longest"] > 0.6 * len(sss.detection_feed(short_result))
    assert from_adapter["rmse_m"] < 15.0
