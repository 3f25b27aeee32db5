#!/usr/bin/python3
"""Registration and edge errors of a loop node's candidates against ground truth, from run folders
(loops.csv, keyframes.csv, ground_truth.tum). Two views (session 25):

--anchors: the candidates that could anchor the anchored prior by their conditioning alone — every
  translation observed (reg_unobservable_axis_* all 0) and the weakest translation direction holding
  at least --min-fraction of the information (reg_translation_min_fraction; tbv_mine.yaml's
  anchor_min_translation_fraction, 0.2) — binned by the verifier's probability (0.1 wide): n, the
  largest planar translation error of the registered pose, and how many are more than 1 m or 3 deg
  off. It says how far below the verifier's threshold an anchor could be taken (run it on training
  runs only).
--edges: the accepted loops, split by how their edge was placed along the axis — by the graph's
  estimate (loops.csv fallback_prior 1, loop.tbv anchor_fallback_after_m) or otherwise — with the
  median, 95th percentile and largest of the edge's planar translation error along the query's x (the
  travel direction: along a tunnel) and y (across), and of its yaw error.

The registered pose of a candidate is the record's T_query_candidate (tx_m, ty_m, yaw_deg); for a
candidate whose translation is observed it is the registration's own (no prior replaced anything).

Usage: opposite_edge_errors.py (--anchors | --edges) [--node NAME] [--min-fraction F] RUN [RUN ...]
"""
import argparse
import csv
import math
import os

import numpy as np


def load_tum(path):
    stamps, poses = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            v = [float(x) for x in line.split()]
            stamps.append(v[0])
            poses.append(v[1:8])
    return np.array(stamps), np.array(poses)


def quat_to_matrix(q):
    x, y, z, w = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def pose_at(stamps, poses, t):
    i = int(np.clip(np.searchsorted(stamps, t), 0, len(stamps) - 1))
    if i > 0 and abs(stamps[i - 1] - t) < abs(stamps[i] - t):
        i -= 1
    T = np.eye(4)
    T[:3, :3] = quat_to_matrix(poses[i, 3:7])
    T[:3, 3] = poses[i, :3]
    return T


def errors(run, node):
    """(record, planar translation error vector in the query frame, yaw error deg) per record."""
    stamps, poses = load_tum(os.path.join(run, "ground_truth.tum"))
    kf = {}
    with open(os.path.join(run, "keyframes.csv")) as f:
        for r in csv.DictReader(f):
            kf[r["keyframe_id"]] = int(r["stamp_ns"]) * 1e-9
    with open(os.path.join(run, "loops.csv")) as f:
        for r in csv.DictReader(f):
            if r["node"] != node:
                continue
            G = np.linalg.inv(pose_at(stamps, poses, kf[r["query_id"]])) @ pose_at(stamps, poses, kf[r["candidate_id"]])
            e = np.array([float(r["tx_m"]), float(r["ty_m"])]) - G[:2, 3]
            yaw = math.degrees(math.atan2(G[1, 0], G[0, 0]))
            yield r, e, (float(r["yaw_deg"]) - yaw + 180.0) % 360.0 - 180.0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    mode = ap.add_mutually_exclusive_group(required=True)
    mode.add_argument("--anchors", action="store_true")
    mode.add_argument("--edges", action="store_true")
    ap.add_argument("--node", default="loops_opposite")
    ap.add_argument("--min-fraction", type=float, default=0.2)
    ap.add_argument("runs", nargs="+")
    a = ap.parse_args()
    if a.anchors:
        bins = {}
        for run in a.runs:
            for r, e, yaw in errors(run, a.node):
                if any(float(r["reg_unobservable_axis_" + k] or 0) != 0 for k in "xyz"):
                    continue
                if float(r["reg_translation_min_fraction"]) < a.min_fraction:
                    continue
                b = min(int(float(r["probability"]) * 10), 9) / 10
                n = bins.setdefault(b, [0, 0.0, 0])
                n[0] += 1
                n[1] = max(n[1], float(np.linalg.norm(e)))
                n[2] += int(np.linalg.norm(e) > 1.0 or abs(yaw) > 3.0)
        print("| probability | candidates | largest error m | > 1 m or > 3 deg |")
        print("| --- | --- | --- | --- |")
        for b in sorted(bins):
            n = bins[b]
            print(f"| {b:.1f}-{b + 0.1:.1f} | {n[0]} | {n[1]:.2f} | {n[2]} |")
        return
    groups = {"estimate (fallback_prior)": [], "other": []}
    for run in a.runs:
        for r, e, yaw in errors(run, a.node):
            if r["accepted"] != "1":
                continue
            key = "estimate (fallback_prior)" if r.get("fallback_prior") == "1" else "other"
            groups[key].append([abs(e[0]), abs(e[1]), abs(yaw)])
    print("| placed along the axis by | edges | along x m: median / p95 / max | across y m: median / p95 / max | "
          "yaw deg: median / p95 / max |")
    print("| --- | --- | --- | --- | --- |")
    for k, v in groups.items():
        if not v:
            continue
        v = np.array(v)
        cells = " | ".join(
            f"{np.median(v[:, i]):.2f} / {np.percentile(v[:, i], 95):.2f} / {v[:, i].max():.2f}" for i in range(3))
        print(f"| {k} | {len(v)} | {cells} |")


if __name__ == "__main__":
    main()
