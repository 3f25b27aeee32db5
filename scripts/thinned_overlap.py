#!/usr/bin/env python3
"""The overlap loop-truth rule as it was before session 22, on the accepted loops of run folders.

Until session 22 the rule matched the query keyframe's thinned cloud (every max(1, N // 400)-th
point) against the candidate's thinned cloud; since then against its whole cloud
(docs/architecture.md, "The overlap rule"). keyframe_clouds.bin holds exactly the thinned clouds,
so the old rule can be evaluated again on any run folder: for every accepted candidate of
loops.csv, the fraction of the query's thinned points within 1 m of the candidate's thinned points
under the ground-truth relative pose (ground_truth.tum at the two stamps), true at >= 30 %.
Prints, per pipeline row of a bench folder (or for one run folder) and per direction, the accepted
loops true under the whole-cloud rule (loops.csv label_overlap) and how many of them the thinned
rule calls false, plus the accepted loops false under either.

  /usr/bin/python3 scripts/thinned_overlap.py BENCH_OUT|RUN_DIR [ROW ...]

Needs numpy and scipy (scripts/install-deps.sh installs them).
"""
import glob
import math
import os
import struct
import sys

import numpy as np
from scipy.spatial import cKDTree

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from report_run import interpolate_pose, loop_keyframe_stamps, read_clouds, read_ground_truth, read_loops  # noqa: E402

RADIUS_M = 1.0  # kOverlapRadiusM, framework/src/run_metrics.hpp
THRESHOLD = 0.3  # kOverlapThreshold


def matrix(pose):
    """4 x 4 T_world_base from [tx, ty, tz, qx, qy, qz, qw]."""
    x, y, z, w = pose[3:7]
    n = math.sqrt(x * x + y * y + z * z + w * w) or 1.0
    x, y, z, w = x / n, y / n, z / n, w / n
    T = np.eye(4)
    T[:3, :3] = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                 [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                 [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    T[:3, 3] = pose[:3]
    return T


def points(data):
    return np.array(struct.unpack(f"<{len(data) // 4}f", data), dtype=float).reshape(-1, 3)


def run_counts(run):
    """{direction: [accepted true (whole), of them false thinned, accepted false (whole)]}, or None."""
    notes = []
    loops, gt = read_loops(run, notes), read_ground_truth(run, notes)
    if loops is None or gt is None:
        print(f"thinned_overlap.py: {run}: " + " ".join(notes), file=sys.stderr)
        return None
    columns, rows = loops
    col = {c: i for i, c in enumerate(columns)}
    stamps = loop_keyframe_stamps(columns, rows)
    clouds = read_clouds(run, set(stamps), notes)
    counts = {"same": [0, 0, 0], "opposite": [0, 0, 0]}
    trees = {}
    for r in rows:
        if r[col["accepted"]] != 1 or r[col["direction"]] not in counts or r[col["label_overlap"]] not in (0, 1):
            continue
        c = counts[r[col["direction"]]]
        if r[col["label_overlap"]] == 0:
            c[2] += 1
            continue
        q, k = r[col["query_id"]], r[col["candidate_id"]]
        pq, pk = interpolate_pose(gt, stamps.get(q, 0)), interpolate_pose(gt, stamps.get(k, 0))
        if q not in clouds or k not in clouds or pq is None or pk is None:
            continue
        if k not in trees:
            trees[k] = cKDTree(points(clouds[k][1]))
        T = np.linalg.inv(matrix(pk)) @ matrix(pq)  # query frame -> candidate frame
        qp = points(clouds[q][1]) @ T[:3, :3].T + T[:3, 3]
        d, _ = trees[k].query(qp, distance_upper_bound=RADIUS_M)
        c[0] += 1
        if len(qp) == 0 or np.mean(d <= RADIUS_M) < THRESHOLD:
            c[1] += 1
    return counts


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    if os.path.exists(os.path.join(out, "loops.csv")):
        groups = {os.path.basename(os.path.normpath(out)): [out]}
    else:
        jobs = sorted(glob.glob(os.path.join(out, "jobs", "*")))
        names = sys.argv[2:] or sorted({os.path.basename(j).split("__")[0] for j in jobs})
        groups = {n: sorted(glob.glob(os.path.join(out, "jobs", n + "__*"))) for n in names}
    for name, runs in groups.items():
        total = {"same": [0, 0, 0], "opposite": [0, 0, 0]}
        for run in runs:
            c = run_counts(run)
            for d in total:
                if c:
                    total[d] = [a + b for a, b in zip(total[d], c[d])]
        print(name, " ".join(f"{d}: {t[0]} true (whole cloud), {t[1]} of them false thinned, {t[2]} false"
                             for d, t in total.items()))


if __name__ == "__main__":
    main()
