#!/usr/bin/python3
"""Draws how an odometry's online calibration converged (issue #16): the Doppler scale and the
radar's mounting yaw of calibration.csv against distance travelled, with their formal ±1σ band,
and the simulator's true values (metrics.json counters truth_radar_* of the source, when the
data were simulated). Writes calibration.png into the run folder.

Usage: plot_calibration.py RUN_DIR
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    run = sys.argv[1]
    path = os.path.join(run, "calibration.csv")
    if not os.path.exists(path):
        sys.exit(f"{path}: no such file (the odometry did not calibrate itself)")
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no rows")
    d = [float(r["distance_m"]) for r in rows]
    truth = {}
    metrics = os.path.join(run, "metrics.json")
    if os.path.exists(metrics):
        with open(metrics) as f:
            for counters in json.load(f).get("counters", {}).values():
                for k in ("truth_radar_doppler_scale", "truth_radar_mount_yaw_error_deg"):
                    if k in counters:
                        truth[k] = counters[k]
    fig, axes = plt.subplots(2, 1, figsize=(7, 5.5), sharex=True)
    for ax, key, sigma, true_key, label in (
        (axes[0], "scale", "scale_sigma", "truth_radar_doppler_scale", "Doppler scale"),
        (axes[1], "mount_yaw_deg", "mount_yaw_sigma_deg", "truth_radar_mount_yaw_error_deg", "mount yaw error [deg]"),
    ):
        v = [float(r[key]) for r in rows]
        s = [float(r[sigma]) for r in rows]
        ax.plot(d, v, color="tab:blue", lw=1.2, label="estimate")
        ax.fill_between(d, [a - b for a, b in zip(v, s)], [a + b for a, b in zip(v, s)], color="tab:blue",
                        alpha=0.2, lw=0, label="±1σ (formal)")
        if true_key in truth:
            ax.axhline(truth[true_key], color="k", ls="--", lw=1, label="simulator's truth")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend(loc="best", fontsize=8)
    axes[1].set_xlabel("distance travelled [m]")
    fig.suptitle(os.path.basename(os.path.normpath(run)) + ": online calibration")
    fig.tight_layout()
    out = os.path.join(run, "calibration.png")
    fig.savefig(out, dpi=110)
    print(out)


if __name__ == "__main__":
    main()
