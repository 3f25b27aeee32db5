#!/usr/bin/python3
"""Draws the trajectory figure of an rslam run folder (as the paper's Fig. 4/5): ground truth,
odometry and SLAM (each aligned to ground truth with Umeyama SE(3), as the metrics are), and every
loop candidate drawn between its two ground-truth positions, coloured by outcome class.
Writes trajectory.png and trajectory.pdf into the run folder.

Usage: plot_run.py RUN_DIR
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

OUTCOME_STYLE = {
    "success": ("tab:green", "success (true, accepted)", 1.2),
    "dangerous_failure": ("tab:red", "dangerous failure (false, accepted)", 1.6),
    "safe_failure_true_rejected": ("tab:orange", "safe failure (true, rejected)", 0.6),
    "safe_failure_false_rejected": ("0.6", "safe failure (false, rejected)", 0.4),
}


def read_tum(path):
    if not os.path.exists(path):
        return None
    rows = []
    with open(path) as f:
        for line in f:
            if not line.strip() or line.startswith("#"):
                continue
            v = line.split()
            rows.append([float(x) for x in v[:4]])
    return np.array(rows) if rows else None


def umeyama_se3(src, dst):
    """R, t minimising |dst - (R src + t)| (no scale)."""
    mu_s, mu_d = src.mean(0), dst.mean(0)
    cov = (dst - mu_d).T @ (src - mu_s) / len(src)
    u, _, vt = np.linalg.svd(cov)
    s = np.eye(3)
    if np.linalg.det(u) * np.linalg.det(vt) < 0:
        s[2, 2] = -1
    r = u @ s @ vt
    return r, mu_d - r @ mu_s


def aligned(est, gt):
    if est is None or gt is None or len(est) < 3:
        return est
    idx = np.clip(np.searchsorted(gt[:, 0], est[:, 0]), 0, len(gt) - 1)
    r, t = umeyama_se3(est[:, 1:4], gt[idx, 1:4])
    out = est.copy()
    out[:, 1:4] = est[:, 1:4] @ r.T + t
    return out


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    run = sys.argv[1]
    gt = read_tum(os.path.join(run, "ground_truth.tum"))
    odom = aligned(read_tum(os.path.join(run, "trajectory_odom.tum")), gt)
    slam = aligned(read_tum(os.path.join(run, "trajectory_slam.tum")), gt)
    fig, ax = plt.subplots(figsize=(8, 8))
    if gt is not None:
        ax.plot(gt[:, 1], gt[:, 2], color="black", lw=1.0, label="ground truth")
    if odom is not None:
        ax.plot(odom[:, 1], odom[:, 2], color="tab:purple", lw=0.8, ls="--", label="odometry")
    if slam is not None:
        ax.plot(slam[:, 1], slam[:, 2], color="tab:blue", lw=1.0, label="SLAM")
    loops = os.path.join(run, "loops.csv")
    ref = gt if gt is not None else odom
    counts = {}
    if os.path.exists(loops) and ref is not None:
        with open(loops) as f:
            for row in csv.DictReader(f):
                outcome = row.get("outcome") or ""
                style = OUTCOME_STYLE.get(outcome)
                if style is None:
                    continue
                qi = min(np.searchsorted(ref[:, 0], float(row["query_stamp_s"])), len(ref) - 1)
                ci = min(np.searchsorted(ref[:, 0], float(row["candidate_stamp_s"])), len(ref) - 1)
                color, label, lw = style
                ax.plot([ref[qi, 1], ref[ci, 1]], [ref[qi, 2], ref[ci, 2]], color=color, lw=lw,
                        label=None if outcome in counts else label)
                counts[outcome] = counts.get(outcome, 0) + 1
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    title = os.path.basename(os.path.normpath(run))
    if counts:
        title += "  (" + ", ".join(f"{k.replace('_', ' ')}: {v}" for k, v in sorted(counts.items())) + ")"
    ax.set_title(title, fontsize=9)
    ax.legend(loc="best", fontsize=8)
    ax.grid(True, lw=0.3)
    for ext in ("png", "pdf"):
        fig.savefig(os.path.join(run, "trajectory." + ext), dpi=150, bbox_inches="tight")
    print(os.path.join(run, "trajectory.png"))


if __name__ == "__main__":
    main()
