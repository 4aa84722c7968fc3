#!/usr/bin/env python3
"""semta's JPDA marginal association probabilities (host/track/jpda.cpp)
against Stone Soup's JPDA with its PDAHypothesiser, through
semta_track_oracle.

Frames (fixed seed): clusters of 1 to 5 tracks in the plane whose gates
overlap, 0 to 8 measurements around them (some in several gates, some in
none), a given clutter density, P_D and P_G; a few fixed frames: two tracks
contending for one measurement, a track with an empty gate, a measurement
exactly on a track. Stone Soup's tracks are Gaussian states with a
random-walk motion predicted over zero time and a linear Gaussian
measurement of the position, so its measurement prediction is (x, P + R);
semta gets that prediction and gates with Stone Soup's chi-square gate.

Checked: each track's missed-detection probability and every (track,
measurement) probability to 1e-9 relative (absolute below 1e-300: tiny
probabilities compare as zero).

Usage: jpda_vs_stonesoup.py SEMTA_TRACK_ORACLE. Exit 77 (ctest SKIP) only
when stonesoup or scipy is not installed (scripts/requirements.txt lists them).
"""
import datetime
import json
import subprocess
import sys

try:
    import numpy as np
    from scipy.stats import chi2
    from stonesoup.dataassociator.probability import JPDA
    from stonesoup.hypothesiser.probability import PDAHypothesiser
    from stonesoup.models.measurement.linear import LinearGaussian
    from stonesoup.models.transition.linear import CombinedLinearGaussianTransitionModel, RandomWalk
    from stonesoup.predictor.kalman import KalmanPredictor
    from stonesoup.types.detection import Detection
    from stonesoup.types.state import GaussianState
    from stonesoup.types.track import Track
    from stonesoup.updater.kalman import KalmanUpdater
except ImportError as e:  # pragma: no cover
    print(f"SKIP: {e}: pip install -r scripts/requirements.txt installs stonesoup and scipy")
    sys.exit(77)

ORACLE = sys.argv[1]
REL_TOL = 1e-9
T0 = datetime.datetime(2026, 1, 1)


def random_frame(rng):
    tracks = []
    centre = rng.uniform(-100, 100, 2)
    for _ in range(int(rng.integers(1, 6))):
        x = centre + rng.uniform(-30, 30, 2)
        a = rng.uniform(-1, 1, (2, 2))
        P = a @ a.T * rng.uniform(20, 200) + np.eye(2) * 5
        tracks.append((x, P))
    measurements = [centre + rng.uniform(-45, 45, 2) for _ in range(int(rng.integers(0, 9)))]
    sigma = rng.uniform(2, 10)
    R = np.diag([sigma ** 2, (sigma * rng.uniform(0.5, 2)) ** 2])
    return tracks, measurements, R, float(rng.uniform(0.6, 0.99)), float(rng.choice([0.95, 0.99, 0.999])), \
        float(10.0 ** rng.uniform(-6, -2))


def fixed_frames():
    I = np.eye(2)
    yield [(np.array([0.0, 0.0]), 25 * I), (np.array([6.0, 0.0]), 25 * I)], [np.array([3.0, 0.0])], I, 0.9, 0.99, 1e-4
    yield [(np.array([0.0, 0.0]), 25 * I)], [], I, 0.9, 0.99, 1e-4
    yield [(np.array([0.0, 0.0]), 25 * I), (np.array([500.0, 0.0]), 25 * I)], \
        [np.array([0.0, 0.0]), np.array([1.0, 1.0])], I, 0.8, 0.95, 1e-3


def stonesoup_probabilities(tracks, measurements, R, pd, pg, clutter):
    model = LinearGaussian(ndim_state=2, mapping=(0, 1), noise_covar=R)
    predictor = KalmanPredictor(CombinedLinearGaussianTransitionModel([RandomWalk(1.0), RandomWalk(1.0)]))
    hypothesiser = PDAHypothesiser(predictor=predictor, updater=KalmanUpdater(model),
                                   clutter_spatial_density=clutter, prob_detect=pd, prob_gate=pg)
    ss_tracks = [Track([GaussianState(x.reshape(-1, 1), P, timestamp=T0)]) for x, P in tracks]
    detections = [Detection(z.reshape(-1, 1), timestamp=T0, measurement_model=model) for z in measurements]
    index = {d: j for j, d in enumerate(detections)}
    result = JPDA(hypothesiser=hypothesiser).associate(set(ss_tracks), set(detections), T0)
    missed, pairs = [], {}
    for t, track in enumerate(ss_tracks):
        for h in result[track]:
            if not h:
                missed.append(float(h.probability))
            else:
                pairs[(t, index[h.measurement])] = float(h.probability)
    return missed, pairs


def main():
    rng = np.random.default_rng(20261224)
    frames = list(fixed_frames()) + [random_frame(rng) for _ in range(60)]
    problems = []
    for tracks, measurements, R, pd, pg, clutter in frames:
        problems.append({
            "kind": "jpda", "detection_probability": pd, "gate_probability": pg, "clutter_density": clutter,
            "gate_threshold": float(chi2.ppf(pg, 2)),
            "tracks": [{"z_hat": x.tolist(), "S": (P + R).tolist()} for x, P in tracks],
            "measurements": [z.tolist() for z in measurements]})
    out = subprocess.run([ORACLE], input=json.dumps(problems), capture_output=True, text=True)
    if out.returncode != 0:
        print(out.stderr)
        return 1
    answers = json.loads(out.stdout)

    failures, worst, values, shared = [], 0.0, 0, 0
    for n, (frame, ans) in enumerate(zip(frames, answers)):
        missed, pairs = stonesoup_probabilities(*frame)
        ours = {(t, m): p for t, m, p in ans["pairs"]}
        if set(ours) != set(pairs):
            failures.append(f"frame {n}: gated pairs {sorted(ours)} != Stone Soup {sorted(pairs)}")
            continue
        counts = {}
        for _, m in pairs:
            counts[m] = counts.get(m, 0) + 1
        shared += sum(1 for c in counts.values() if c > 1)
        for label, a, b in [(f"frame {n} track {t} missed", ans["missed"][t], missed[t]) for t in range(len(missed))] + \
                [(f"frame {n} pair {k}", ours[k], pairs[k]) for k in pairs]:
            scale = max(abs(a), abs(b))
            rel = abs(a - b) / scale if scale > 1e-300 else 0.0
            worst = max(worst, rel)
            values += 1
            if rel > REL_TOL:
                failures.append(f"{label}: semta {a!r}, Stone Soup {b!r}")
    print(f"{len(frames)} frames, {shared} measurements in more than one gate; {values} probabilities compared, "
          f"worst relative difference {worst:.3g} (tolerance {REL_TOL:g})")
    for f in failures[:20]:
        print("FAIL", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
