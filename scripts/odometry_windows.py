#!/usr/bin/env python3
"""Where an odometry's speed went wrong: for each run folder, the worst window of the odometry's
distance travelled against the ground truth's (trajectory_odom.tum vs ground_truth.tum, both
written by `rslam run`), with the run's drift and the Doppler odometry's motion-prior overrides.

A Doppler odometry that locks onto a wrong consensus shows as a window whose distance ratio is far
from 1 + the Doppler scale error (e.g. +0.52 for 10 s) while the rest of the run sits at ~+0.006.

  /usr/bin/python3 scripts/odometry_windows.py RUN [RUN ...] [--window-s 10] [--profile T0 T1]

--profile prints the per-scan speeds (odometry and truth) between T0 and T1 seconds after the start
of the first run, for every run side by side.

--heading prints, per run, where the heading went wrong: the heading error every 50 s, and per
band of the true turn rate the angle the truth turned and the share of it the odometry turned
(a spinning CFEAR odometry in the simulated mine turned ~1 % short in the junctions' 5-28 deg/s
turns; docs/results.md, session 17).
"""
import argparse
import json
import os
import sys

import numpy as np


def load(run):
    odom = np.loadtxt(os.path.join(run, "trajectory_odom.tum"), ndmin=2)
    truth = np.loadtxt(os.path.join(run, "ground_truth.tum"), ndmin=2)
    # Ground truth at the odometry's stamps (nearest later sample; the simulator's truth is dense).
    idx = np.clip(np.searchsorted(truth[:, 0], odom[:, 0]), 0, len(truth) - 1)
    return odom, truth[idx]


def yaw(poses):
    """Unwrapped yaw [rad] of TUM rows (tx ty tz qx qy qz qw)."""
    qx, qy, qz, qw = poses[:, 4], poses[:, 5], poses[:, 6], poses[:, 7]
    return np.unwrap(np.arctan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz)))


def heading_report(run, odom, truth):
    t = odom[:, 0] - odom[0, 0]
    yo, yg = yaw(odom), yaw(truth)
    err = (yo - yg) - (yo[0] - yg[0])
    marks = np.arange(0.0, t[-1], 50.0)
    print(f"{os.path.basename(os.path.normpath(run))}: heading error every 50 s (deg): " +
          " ".join(f"{np.degrees(err[np.searchsorted(t, m)]):.1f}" for m in marks) +
          f"; at the end {np.degrees(err[-1]):.2f}")
    do, dg = np.diff(yo), np.diff(yg)
    rate = np.degrees(np.abs(dg)) / np.maximum(np.diff(t), 1e-9)
    for lo, hi in ((0.0, 0.5), (0.5, 2.0), (2.0, 5.0), (5.0, 1e9)):
        m = (rate >= lo) & (rate < hi)
        turned = np.abs(dg[m]).sum()
        share = (do[m] * np.sign(dg[m])).sum() / turned if turned > 0 else float("nan")
        band = f"{lo:g}-{hi:g}" if hi < 1e9 else f">= {lo:g}"
        print(f"  true turn rate {band} deg/s: {m.sum()} scans, truth turned {np.degrees(turned):.1f} deg, "
              f"odometry/truth {share:.4f}, heading error gained {np.degrees((do[m] - dg[m]).sum()):+.2f} deg")


def steps(poses):
    return np.linalg.norm(np.diff(poses[:, 1:4], axis=0), axis=1)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--window-s", type=float, default=10.0)
    ap.add_argument("--profile", nargs=2, type=float, metavar=("T0", "T1"))
    ap.add_argument("--heading", action="store_true", help="where the heading went wrong (see above)")
    a = ap.parse_args()
    print("run | odometry t_rel % | motion-prior overrides | worst window distance ratio - 1 | at s | excess distance m")
    data = []
    for run in a.runs:
        odom, truth = load(run)
        do, dg = steps(odom), steps(truth)
        dt = np.median(np.diff(odom[:, 0]))
        w = max(1, int(round(a.window_s / dt)))
        co, cg = np.concatenate([[0], np.cumsum(do)]), np.concatenate([[0], np.cumsum(dg)])
        if len(co) <= w:
            sys.exit(f"{run}: shorter than one window")
        ratio = (co[w:] - co[:-w]) / np.maximum(cg[w:] - cg[:-w], 1e-9) - 1.0
        k = int(np.argmax(np.abs(ratio)))
        with open(os.path.join(run, "metrics.json")) as f:
            m = json.load(f)
        overrides = m.get("counters", {}).get("odom", {}).get("motion_prior_overrides", 0)
        print(f"{os.path.basename(os.path.normpath(run))} | {m['odometry']['t_rel_pct']:.3f} | {int(overrides)} | "
              f"{ratio[k]:+.3f} | {odom[k, 0] - odom[0, 0]:.0f} | {co[-1] - cg[-1]:.1f}")
        data.append((odom, do, dg))
        if a.heading:
            heading_report(run, odom, truth)
    if a.profile:
        t00 = data[0][0][0, 0]
        odom0, _, dg0 = data[0]
        print("t s | truth m/s | " + " | ".join(os.path.basename(os.path.normpath(r)) + " m/s" for r in a.runs))
        for i in range(len(dg0)):
            t = odom0[i + 1, 0] - t00
            if a.profile[0] <= t <= a.profile[1]:
                dt = odom0[i + 1, 0] - odom0[i, 0]
                vals = [d[1][i] / dt if i < len(d[1]) else float("nan") for d in data]
                print(f"{t:.1f} | {dg0[i] / dt:.3f} | " + " | ".join(f"{v:.3f}" for v in vals))


if __name__ == "__main__":
    main()
