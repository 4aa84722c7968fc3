#!/usr/bin/env python3
"""semta's multi-target metrics (host/metrics: gospa, ospa, track_to_truth,
siap) against Stone Soup's generators, through semta_track_oracle:
GOSPAMetric (p = 2, alpha = 2, cut-off c), OSPAMetric (p = 1, 2, c),
the TrackToTruth associator and SIAPMetrics over its associations.

Scenes (fixed seed): truths on constant-velocity paths in 3-D with random
lifetimes; tracks that follow a truth with noise for part of its life,
truths handed from one track number to another (track-number changes),
tracks that jump from one truth to another, tracks that hop between
truths and nowhere in short runs (every branch of TrackToTruth), false tracks, time steps with
no truth or no track, a scene with no truth at all, one with no track at
all, one whose tracks are all far beyond c, one of a single time step.

Checked, per time step: GOSPA distance and its localisation, missed and
false parts, OSPA; the associations (pairs and intervals, exactly); the SIAP
measures over the run (C, A, S, PA, VA, R, LS) and at every time (C, A, S,
PA, VA); each to 1e-9 relative. The OSPA of Schuhmacher et al. as written
(semta's `sum_of_powers` assignment) against scipy on d^p, too.

Stone Soup's order among associations of a truth that end at the same time
is that of a Python set (min_num_tracks_needed_to_track sorts a set by end
time); semta takes the lowest track id first, and the test hands Stone Soup
the associations in that order so the two are compared on the same rule.

Usage: metrics_vs_stonesoup.py SEMTA_TRACK_ORACLE. Exit 77 (ctest SKIP) only
when stonesoup or scipy is not installed (scripts/requirements.txt lists them).
"""
import datetime
import json
import subprocess
import sys

try:
    import numpy as np
    from scipy.optimize import linear_sum_assignment
    from stonesoup.dataassociator.tracktotrack import TrackToTruth
    from stonesoup.measures import Euclidean
    from stonesoup.metricgenerator.manager import MultiManager
    from stonesoup.metricgenerator.ospametric import GOSPAMetric, OSPAMetric
    from stonesoup.metricgenerator.tracktotruthmetrics import SIAPMetrics
    from stonesoup.types.groundtruth import GroundTruthPath, GroundTruthState
    from stonesoup.types.state import State
    from stonesoup.types.time import CompoundTimeRange
    from stonesoup.types.track import Track
except ImportError as e:  # pragma: no cover
    print(f"SKIP: {e}: pip install -r scripts/requirements.txt installs stonesoup and scipy")
    sys.exit(77)

ORACLE = sys.argv[1]
REL_TOL = 1e-9
EPOCH = datetime.datetime(2026, 1, 1)
DT = 0.5  # s: every time k * DT is exact in binary and in datetime's microseconds
POSITION, VELOCITY = (0, 1, 2), (3, 4, 5)  # state vector [x, y, z, vx, vy, vz]


def path(rng, steps):
    """A constant-velocity truth alive over [k0, k1]: {k: state}."""
    k0 = int(rng.integers(0, steps))
    k1 = int(rng.integers(k0, steps))
    p0, v = rng.uniform(-2000, 2000, 3), rng.uniform(-60, 60, 3)
    return {k: np.concatenate([p0 + v * k * DT, v]) for k in range(k0, k1 + 1)}


def follow(rng, truth, ks, sigma):
    """A track's states following `truth` at steps ks with noise sigma."""
    return {k: truth[k] + np.concatenate([rng.normal(0, sigma, 3), rng.normal(0, sigma / 5, 3)])
            for k in ks if k in truth}


def scene(rng, kind):
    steps = 1 if kind == "single_step" else int(rng.integers(6, 16)) if kind != "wander" else 30
    truths = {} if kind == "no_truth" else {
        10 + j: path(rng, steps) for j in range(int(rng.integers(1, 5)))}
    tracks, next_id = {}, 100
    if kind != "no_track":
        for tid, truth in truths.items():
            ks = sorted(truth)
            roll = rng.uniform()
            if roll < 0.3 and len(ks) > 3:
                # Track-number change: one track, then another, from a random step.
                cut = int(rng.integers(1, len(ks) - 1))
                tracks[next_id] = follow(rng, truth, ks[:cut], 8)
                tracks[next_id + 1] = follow(rng, truth, ks[cut:], 8)
                next_id += 2
            elif roll < 0.5 and len(truths) > 1 and len(ks) > 3:
                # A track that jumps to another truth half-way.
                other = truths[rng.choice([t for t in truths if t != tid])]
                cut = int(rng.integers(1, len(ks) - 1))
                states = follow(rng, truth, ks[:cut], 8)
                states.update(follow(rng, other, [k for k in ks[cut:] if k in other], 8))
                if states:
                    tracks[next_id] = states
                    next_id += 1
            elif roll < 0.9:
                start = int(rng.integers(0, len(ks)))
                tracks[next_id] = follow(rng, truth, ks[start:], float(rng.uniform(2, 40)))
                next_id += 1
            if rng.uniform() < 0.25:  # a second, noisier track on the same truth (ambiguity)
                tracks[next_id] = follow(rng, truth, ks, 30)
                next_id += 1
        for _ in range(int(rng.integers(0, 3))):  # false tracks
            k0 = int(rng.integers(0, steps))
            k1 = int(rng.integers(k0, steps))
            p0, v = rng.uniform(-2000, 2000, 3), rng.uniform(-60, 60, 3)
            tracks[next_id] = {k: np.concatenate([p0 + v * k * DT, v]) for k in range(k0, k1 + 1)}
            next_id += 1
    if kind == "wander":
        # Tracks that hop between truths and nowhere in runs of 1 to 4 steps:
        # every branch of TrackToTruth's counting (confirmations, misses, a
        # candidate taking over, counts carried across an association's end).
        for _ in range(int(rng.integers(1, 4))):
            states, k = {}, 0
            while k < steps:
                run = int(rng.integers(1, 5))
                target = rng.integers(-1, len(truths)) if truths else -1
                for kk in range(k, min(k + run, steps)):
                    truth = truths[list(truths)[target]] if target >= 0 else None
                    if truth is not None and kk in truth:
                        states[kk] = truth[kk] + np.concatenate([rng.normal(0, 5, 3), rng.normal(0, 1, 3)])
                    else:
                        states[kk] = np.array([5e4, 5e4, 0, 0, 0, 0]) + rng.normal(0, 10, 6)
                k += run
            tracks[next_id] = states
            next_id += 1
    if kind == "far":
        for states in tracks.values():
            for k in states:
                states[k] = states[k] + np.array([1e5, 0, 0, 0, 0, 0])
    tracks = {i: s for i, s in tracks.items() if s}
    return steps, truths, tracks


def oracle_problem(steps, truths, tracks, c, threshold, confirm, misses, ospa_p):
    def rows(objects, k):
        return [[oid, *map(float, s[k])] for oid, s in sorted(objects.items()) if k in s]
    present = [k for k in range(steps)
               if any(k in s for s in truths.values()) or any(k in s for s in tracks.values())]
    return present, {
        "kind": "metrics",
        "steps": [{"time": k * DT, "truths": rows(truths, k), "tracks": rows(tracks, k)} for k in present],
        "gospa": {"p": 2.0, "c": c},
        "ospa": {"p": ospa_p, "c": c},
        "siap": {"threshold": threshold, "consec_pairs_confirm": confirm, "consec_misses_end": misses},
    }


def stamp(k):
    return EPOCH + datetime.timedelta(seconds=k * DT)


def seconds(t):
    return (t - EPOCH).total_seconds()


def stonesoup_objects(truths, tracks):
    ss_truths, ss_tracks, ids = [], [], {}
    for oid, states in sorted(truths.items()):
        p = GroundTruthPath([GroundTruthState(s.reshape(-1, 1), timestamp=stamp(k)) for k, s in sorted(states.items())])
        ss_truths.append(p)
        ids[p] = oid
    for oid, states in sorted(tracks.items()):
        t = Track([State(s.reshape(-1, 1), timestamp=stamp(k)) for k, s in sorted(states.items())])
        ss_tracks.append(t)
        ids[t] = oid
    return ss_truths, ss_tracks, ids


def per_time(metric):
    """{seconds: value} from a SingleTimeMetric or a TimeRangeMetric of them."""
    values = metric.value if isinstance(metric.value, list) else [metric]
    return {seconds(m.timestamp): m.value for m in values}


def stonesoup_answer(truths, tracks, c, threshold, confirm, misses, ospa_p):
    ss_truths, ss_tracks, ids = stonesoup_objects(truths, tracks)
    out = {}
    gospa = GOSPAMetric(c=c, p=2, measure=Euclidean(mapping=POSITION))
    ospa = OSPAMetric(c=c, p=ospa_p, measure=Euclidean(mapping=POSITION))
    if ss_tracks or ss_truths:
        out["gospa"] = per_time(gospa.compute_over_time(
            *gospa.extract_states(ss_tracks, True), *gospa.extract_states(ss_truths, True)))
        meas = ospa.extract_states(ss_tracks)
        truth_states = ospa.extract_states(ss_truths)
        out["ospa"] = per_time(ospa.compute_over_time(meas, None, truth_states, None))
    siap = SIAPMetrics(position_measure=Euclidean(mapping=POSITION), velocity_measure=Euclidean(mapping=VELOCITY))
    manager = MultiManager(generators=[siap], associator=TrackToTruth(
        association_threshold=threshold, consec_pairs_confirm=confirm, consec_misses_end=misses,
        measure=Euclidean(mapping=POSITION)))
    manager.add_data({"tracks": ss_tracks, "groundtruth_paths": ss_truths})
    manager.associate_tracks(siap)
    associations = manager.association_set
    including = associations.associations_including_objects

    def including_in_track_order(objects):  # the tie rule semta documents
        return sorted(including(objects), key=lambda a: ids[siap.truth_track_from_association(a)[1]])
    associations.associations_including_objects = including_in_track_order
    out["associations"] = sorted(
        (ids[track], ids[truth], intervals(a.time_range))
        for a in associations for truth, track in [siap.truth_track_from_association(a)])
    times = {k for states in list(truths.values()) + list(tracks.values()) for k in states}
    if len(times) > 1:  # Stone Soup's SIAP needs a time range of nonzero length
        m = {metric.title: metric for metric in siap.compute_metric(manager)}
        out["siap"] = {
            "completeness": m["SIAP Completeness"].value,
            "ambiguity": m["SIAP Ambiguity"].value,
            "spuriousness": m["SIAP Spuriousness"].value,
            "position_accuracy": m["SIAP Position Accuracy"].value,
            "velocity_accuracy": m["SIAP Velocity Accuracy"].value,
            "rate_of_track_number_change": m["SIAP Rate of Track Number Change"].value,
            "longest_track_segment": m["SIAP Longest Track Segment"].value,
            "at_times": {name: per_time(m[title]) for name, title in [
                ("completeness", "SIAP Completeness at times"), ("ambiguity", "SIAP Ambiguity at times"),
                ("spuriousness", "SIAP Spuriousness at times"),
                ("position_accuracy", "SIAP Position Accuracy at times"),
                ("velocity_accuracy", "SIAP Velocity Accuracy at times")]},
        }
    return out


def intervals(time_range):
    parts = time_range.time_ranges if isinstance(time_range, CompoundTimeRange) else [time_range]
    return sorted((seconds(r.start), seconds(r.end)) for r in parts)


class Comparison:
    def __init__(self):
        self.failures, self.worst, self.values = [], 0.0, 0

    def close(self, label, ours, theirs):
        ours, theirs = float(ours), float(theirs)
        scale = max(abs(ours), abs(theirs))
        rel = abs(ours - theirs) / scale if scale > 0 else 0.0
        self.worst = max(self.worst, rel)
        self.values += 1
        if rel > REL_TOL:
            self.failures.append(f"{label}: semta {ours!r}, reference {theirs!r}")


def ospa_as_written(step, c, p):
    """Schuhmacher et al. 2008 eq. 3 with the assignment minimising sum d^p."""
    tracks = np.array([r[1:4] for r in step["tracks"]]).reshape(-1, 3)
    truths = np.array([r[1:4] for r in step["truths"]]).reshape(-1, 3)
    n = max(len(tracks), len(truths))
    if n == 0:
        return 0.0
    d = np.full((n, n), c)
    for i, a in enumerate(tracks):
        for j, b in enumerate(truths):
            dist = float(np.linalg.norm(a - b))
            if dist < c:
                d[i, j] = dist
    rows, cols = linear_sum_assignment(d ** p)
    return float((np.sum(d[rows, cols] ** p) / n) ** (1 / p))


def main():
    rng = np.random.default_rng(20261224)
    kinds = ["mixed"] * 40 + ["wander"] * 30 + ["no_truth", "no_track", "far", "single_step"] * 3
    cases, problems = [], []
    for n, kind in enumerate(kinds):
        steps, truths, tracks = scene(rng, kind)
        c = float(rng.choice([20.0, 50.0, 150.0]))
        threshold = float(rng.choice([25.0, 60.0]))
        confirm, misses = [(3, 2), (2, 1), (3, 3), (2, 2)][n % 4]
        ospa_p = [1.0, 2.0][n % 2]
        present, problem = oracle_problem(steps, truths, tracks, c, threshold, confirm, misses, ospa_p)
        cases.append((kind, truths, tracks, c, threshold, confirm, misses, ospa_p, present))
        problems.append(problem)
        q = dict(problem)
        q["ospa"] = {"p": 2.0, "c": c, "assignment": "sum_of_powers"}
        problems.append(q)
    out = subprocess.run([ORACLE], input=json.dumps(problems), capture_output=True, text=True)
    if out.returncode != 0:
        print(out.stderr)
        return 1
    answers = json.loads(out.stdout)

    cmp, switches, steps_total = Comparison(), 0, 0
    for n, (kind, truths, tracks, c, threshold, confirm, misses, ospa_p, present) in enumerate(cases):
        ours, ours_powers = answers[2 * n], answers[2 * n + 1]
        ref = stonesoup_answer(truths, tracks, c, threshold, confirm, misses, ospa_p)
        label = f"scene {n} ({kind})"
        times = [k * DT for k in present]
        steps_total += len(times)
        for k, t in enumerate(times):
            g, rg = ours["gospa"][k], ref["gospa"][t]
            for part in ["distance", "localisation", "missed", "false"]:
                cmp.close(f"{label} t={t} GOSPA {part}", g[part], rg[part])
            cmp.close(f"{label} t={t} OSPA", ours["ospa"][k], ref["ospa"][t])
            cmp.close(f"{label} t={t} OSPA as written", ours_powers["ospa"][k],
                      ospa_as_written(problems[2 * n]["steps"][k], c, 2.0))
        assoc = sorted((a["track"], a["truth"], [tuple(i) for i in a["intervals"]]) for a in ours["associations"])
        if assoc != ref["associations"]:
            cmp.failures.append(f"{label}: associations {assoc} != Stone Soup {ref['associations']}")
        per_track = {}
        for track, truth, _ in assoc:
            per_track.setdefault(truth, set()).add(track)
        switches += sum(len(v) - 1 for v in per_track.values())
        if "siap" in ref:
            s, rs = ours["siap"], ref["siap"]
            for name in ["completeness", "ambiguity", "spuriousness", "position_accuracy", "velocity_accuracy",
                         "rate_of_track_number_change", "longest_track_segment"]:
                cmp.close(f"{label} SIAP {name}", s[name], rs[name])
            for k, t in enumerate(times):
                for name, values in rs["at_times"].items():
                    cmp.close(f"{label} t={t} SIAP {name}", s["at_times"][k][name], values[t])

    print(f"{len(cases)} scenes, {steps_total} time steps, {switches} truths handed to another track; "
          f"{cmp.values} values compared, worst relative difference {cmp.worst:.3g} (tolerance {REL_TOL:g})")
    for f in cmp.failures[:20]:
        print("FAIL", f)
    return 1 if cmp.failures else 0


if __name__ == "__main__":
    sys.exit(main())
