#!/usr/bin/env python3
"""semta's linear assignment solver (host/track/linear_assignment.cpp)
against scipy.optimize.linear_sum_assignment, through semta_track_oracle.

Matrices (fixed seed): random dense of every shape up to 40 x 40, both
orientations; ties (entries from {0, 1, 2, 3}, all equal); magnitudes from
1e-12 to 1e12 in one matrix; +inf entries (gated out) at several densities,
rows and columns of +inf; 1 x N, N x 1, empty. The GNN form (a "missed"
dummy column per row) against scipy on the same augmented matrix.

Checked: feasibility agrees (scipy raises "cost matrix is infeasible"
where semta answers feasible = false); semta's pairs are an assignment whose
cost is its total_cost; the optimal total agrees to 1e-12 relative. The
pairs themselves may differ on ties (several optima); the count that agree
is printed.

Usage: assignment_vs_scipy.py SEMTA_TRACK_ORACLE. Exit 77 (ctest SKIP)
only when scipy is not installed (scripts/requirements.txt lists it).
"""
import json
import math
import subprocess
import sys

try:
    import numpy as np
    from scipy.optimize import linear_sum_assignment
except ImportError as e:  # pragma: no cover
    print(f"SKIP: {e}: pip install -r scripts/requirements.txt installs scipy and numpy")
    sys.exit(77)

ORACLE = sys.argv[1]
REL_TOL = 1e-12


def encode(x):
    x = float(x)
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return x


def decode(x):
    return float(x) if isinstance(x, str) else x


def matrices(rng):
    """(name, cost matrix, non-assignment costs or None)."""
    for rows in range(1, 41, 3):
        for cols in range(1, 41, 5):
            yield "dense", rng.uniform(0, 100, (rows, cols)), None
    for shape in [(0, 0), (0, 4), (4, 0), (1, 1), (1, 30), (30, 1), (1, 0), (0, 1)]:
        yield "edge", rng.uniform(0, 1, shape), None
    for _ in range(60):
        shape = tuple(rng.integers(1, 25, 2))
        yield "ties", rng.integers(0, 4, shape).astype(float), None
    for shape in [(5, 5), (8, 12), (12, 8), (1, 7)]:
        yield "all_equal", np.full(shape, 3.25), None
    for _ in range(60):
        shape = tuple(rng.integers(1, 25, 2))
        yield "magnitudes", 10.0 ** rng.uniform(-12, 12, shape), None
    for density in [0.1, 0.3, 0.6, 0.9]:
        for _ in range(40):
            shape = tuple(rng.integers(1, 20, 2))
            c = rng.uniform(0, 10, shape)
            c[rng.uniform(0, 1, shape) < density] = np.inf
            yield f"inf{density}", c, None
    for _ in range(30):
        shape = tuple(rng.integers(2, 15, 2))
        c = rng.uniform(0, 10, shape)
        c[rng.integers(0, shape[0])] = np.inf
        if rng.uniform() < 0.5:
            c[:, rng.integers(0, shape[1])] = np.inf
        yield "inf_lines", c, None
    yield "all_inf", np.full((4, 6), np.inf), None
    yield "all_inf", np.full((6, 4), np.inf), None
    # The GNN form: Mahalanobis-like costs, a quarter gated out, a finite
    # non-assignment cost per track (some rows entirely gated out).
    for _ in range(80):
        tracks, measurements = rng.integers(0, 20), rng.integers(0, 25)
        c = rng.chisquare(2, (tracks, measurements))
        c[rng.uniform(0, 1, c.shape) < 0.25] = np.inf
        if tracks > 1:
            c[0] = np.inf
        yield "gated", c, rng.uniform(2, 12, tracks)


def scipy_answer(cost):
    """(feasible, optimal total) from scipy."""
    if cost.size == 0:
        return True, 0.0
    try:
        rows, cols = linear_sum_assignment(cost)
    except ValueError as e:
        if "infeasible" in str(e):
            return False, None
        raise
    return True, float(cost[rows, cols].sum()), dict(zip(rows.tolist(), cols.tolist()))


def augmented(cost, missed):
    """[cost | diag(missed), +inf off the diagonal]: the GNN matrix."""
    tracks, measurements = cost.shape
    dummy = np.full((tracks, tracks), np.inf)
    np.fill_diagonal(dummy, missed)
    return np.hstack([cost.reshape(tracks, measurements), dummy])


def main():
    rng = np.random.default_rng(20261224)
    cases = list(matrices(rng))
    problems = []
    for _, cost, missed in cases:
        p = {"kind": "assignment" if missed is None else "gated_assignment",
             "rows": int(cost.shape[0]), "cols": int(cost.shape[1]),
             "cost": [encode(x) for x in cost.ravel()]}
        if missed is not None:
            p["non_assignment_cost"] = [encode(x) for x in missed]
        problems.append(p)
    out = subprocess.run([ORACLE], input=json.dumps(problems), capture_output=True, text=True)
    if out.returncode != 0:
        print(out.stderr)
        return 1
    answers = json.loads(out.stdout)
    assert len(answers) == len(cases)

    failures, worst, same_pairs, compared, infeasible = [], 0.0, 0, 0, 0
    for k, ((name, cost, missed), ans) in enumerate(zip(cases, answers)):
        full = cost if missed is None else augmented(cost, missed)
        ref = scipy_answer(full)
        label = f"case {k} ({name}, {cost.shape[0]} x {cost.shape[1]})"
        if ans["feasible"] != ref[0]:
            failures.append(f"{label}: feasible {ans['feasible']}, scipy {ref[0]}")
            continue
        if not ref[0]:
            infeasible += 1
            continue
        col_of_row = ans["column_of_row"]
        # semta's pairs: an assignment of min(R, C) pairs of the full matrix
        # whose sum is total_cost (dummy columns come back as -1 and cost
        # the row's non-assignment cost).
        total, used = 0.0, set()
        for i, j in enumerate(col_of_row):
            if j < 0:
                if missed is not None:
                    total += missed[i]
                continue
            if j in used or not math.isfinite(cost[i, j]):
                failures.append(f"{label}: row {i} -> column {j} is not allowed or taken twice")
            used.add(j)
            total += cost[i, j]
        semta_total = decode(ans["total_cost"])
        expected_pairs = min(cost.shape) if missed is None else None
        if expected_pairs is not None and sum(j >= 0 for j in col_of_row) != expected_pairs:
            failures.append(f"{label}: {sum(j >= 0 for j in col_of_row)} pairs, expected {expected_pairs}")
        scale = max(abs(ref[1]), abs(semta_total))
        rel = abs(semta_total - ref[1]) / scale if scale > 0 else 0.0
        rel_own = abs(semta_total - total) / scale if scale > 0 else 0.0
        worst = max(worst, rel)
        if rel > REL_TOL or rel_own > REL_TOL:
            failures.append(f"{label}: total {semta_total!r} (own pairs sum {total!r}), scipy {ref[1]!r}")
        if len(ref) > 2:
            compared += 1
            ref_pairs = ref[2]
            if missed is not None:
                ref_pairs = {i: j for i, j in ref_pairs.items() if j < cost.shape[1]}
            ours = {i: j for i, j in enumerate(col_of_row) if j >= 0}
            same_pairs += ours == ref_pairs

    print(f"{len(cases)} matrices ({infeasible} infeasible in both); worst relative difference "
          f"of the optimal total {worst:.3g} (tolerance {REL_TOL:g}); "
          f"the same pairs as scipy in {same_pairs} of {compared}")
    for f in failures[:20]:
        print("FAIL", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
