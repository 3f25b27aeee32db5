#!/usr/bin/python3
"""The indoor world and its hand-carried route (docs/simulator.md, "The indoor world and the
hand-carried route"), from the files `rslam sim` writes: a top-down map of the radar points put in
the world frame with the ground truth, the walked route coloured by time, and the walker's gait in
the ground truth (the rig's height over 8 s of walking and its spectrum, roll and pitch).

`rslam sim` names its positional world among forest | mine | small; the indoor world is set with
--set (the bag is then DIR/small.bag). The dense default radar draws the walls best:

  build/bin/rslam sim small --out /tmp/worlds/indoor --seed 1 --set world=indoor \
      --set radar_mount_xyz_m=[0.05,0,0] --set imu_mount_xyz_m=[0,0,0]
  /usr/bin/python3 scripts/plot_indoor_world.py /tmp/worlds/indoor/small.bag /tmp/worlds/indoor/ground_truth.tum \
      --mount 0.05 0 0 --out docs/figures/world_indoor.png

The bag's clouds are in the Hugin axes (y forward, x right, z up; x_std = y_hugin, y_std =
-x_hugin); --mount is radar_mount_xyz_m (no rotation). Hand-carried, the base frame is the rig.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import rosbag  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_worlds import read_tum_ns  # noqa: E402  (one TUM reader for both figures)

RADAR_TOPIC = "/hugin_raf_1/radar_data"


def quat_matrix(q):
    x, y, z, w = q
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def world_points(bag_path, gt_ns, gt_pose, mount, every):
    out = []
    with rosbag.Bag(bag_path) as bag:
        for k, (_, msg, _) in enumerate(bag.read_messages(topics=[RADAR_TOPIC])):
            if k % every:
                continue
            stamp = msg.header.stamp.secs * 1000000000 + msg.header.stamp.nsecs
            i = int(np.clip(np.searchsorted(gt_ns, stamp), 0, len(gt_ns) - 1))
            off = {f.name: f.offset for f in msg.fields}
            n = msg.width * msg.height
            raw = np.frombuffer(msg.data, dtype=np.uint8).reshape(n, msg.point_step)
            col = lambda name: raw[:, off[name]:off[name] + 4].copy().view(np.float32).ravel().astype(float)
            xh, yh, z = col("x"), col("y"), col("z")
            p = np.column_stack([yh, -xh, z]) + mount
            R, t = quat_matrix(gt_pose[i, 3:7]), gt_pose[i, :3]
            out.append(p @ R.T + t)
    return np.vstack(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("bag")
    ap.add_argument("ground_truth")
    ap.add_argument("--mount", type=float, nargs=3, default=[0.05, 0.0, 0.0])
    ap.add_argument("--every", type=int, default=5, help="every Nth scan on the map")
    ap.add_argument("--out", default="world_indoor.png")
    a = ap.parse_args()
    gt_ns, gt = read_tum_ns(a.ground_truth)
    t = (gt_ns - gt_ns[0]) * 1e-9
    pts = world_points(a.bag, gt_ns, gt, np.array(a.mount), a.every)

    fig = plt.figure(figsize=(15, 10))
    grid = fig.add_gridspec(2, 3, height_ratios=[1.8, 1])
    ax = fig.add_subplot(grid[0, :])
    # Points between knee and head height draw the walls, furniture and door openings.
    mid = (pts[:, 2] > 0.3) & (pts[:, 2] < 2.5)
    ax.scatter(pts[mid, 0], pts[mid, 1], s=0.2, c=pts[mid, 2], cmap="viridis", vmin=0.3, vmax=2.5, alpha=0.3,
               linewidths=0)
    sc = ax.scatter(gt[::20, 0], gt[::20, 1], s=1.5, c=t[::20], cmap="autumn")
    fig.colorbar(sc, ax=ax, label="time s (route)", fraction=0.03, pad=0.01)
    ax.set_aspect("equal")
    # The building and a margin: clutter (uniform out to the radar's range) and multipath ghosts
    # (behind the walls) lie beyond it.
    lo, hi = gt[:, :2].min(axis=0) - 2.5, gt[:, :2].max(axis=0) + 2.5
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_xlabel("x m")
    ax.set_ylabel("y m")
    ax.set_title("indoor world: radar points 0.3-2.5 m above the floor (every %dth scan, by height; the faint walls "
                 "are multipath ghosts,\nthe haze clutter) and the walked route (by time)" % a.every, fontsize=10)

    # The gait: 8 s of uninterrupted walking from the middle of the run.
    dt = np.diff(t)
    v = np.r_[0.0, np.linalg.norm(np.diff(gt[:, :2], axis=0), axis=1) / np.maximum(dt, 1e-6)]
    uniform = np.arange(t[0], t[-1], 0.01)
    z = np.interp(uniform, t, gt[:, 2])
    vu = np.interp(uniform, t, v)
    walking = vu > 0.9
    best, start = (0, 0), None
    for i, w in enumerate(walking):
        start = i if (w and start is None) else (None if not w else start)
        if start is not None and i - start > best[1] - best[0]:
            best = (start, i)
    i0 = best[0] + max(0, (best[1] - best[0] - 800) // 2)
    seg = slice(i0, min(best[1], i0 + 800))
    ax2 = fig.add_subplot(grid[1, 0])
    ax2.plot(uniform[seg] - uniform[seg][0], 100 * (z[seg] - 1.3))
    ax2.set_xlabel("s")
    ax2.set_ylabel("rig height - 1.3 m, cm")
    ax2.set_title("vertical bob while walking (std %.1f cm over all walking)" % (100 * np.std(z[walking])), fontsize=10)
    ax3 = fig.add_subplot(grid[1, 1])
    zz = z[best[0]:best[1]] - np.mean(z[best[0]:best[1]])
    f = np.fft.rfftfreq(len(zz), 0.01)
    mag = np.abs(np.fft.rfft(zz * np.hanning(len(zz))))
    keep = f < 6
    ax3.plot(f[keep], mag[keep] / mag[keep].max())
    peak = f[keep][np.argmax(mag[keep])]
    ax3.axvline(peak, color="r", lw=0.8)
    ax3.set_xlabel("Hz")
    ax3.set_title("spectrum of the height over %.0f s of walking: peak %.2f Hz" % ((best[1] - best[0]) * 0.01, peak),
                  fontsize=10)
    ax4 = fig.add_subplot(grid[1, 2])
    R = [quat_matrix(q) for q in gt[:, 3:7]]
    roll = np.degrees([np.arctan2(r[2, 1], r[2, 2]) for r in R])
    pitch = np.degrees([-np.arcsin(np.clip(r[2, 0], -1, 1)) for r in R])
    tu = uniform[seg]
    ax4.plot(tu - tu[0], np.interp(tu, t, roll), label="roll")
    ax4.plot(tu - tu[0], np.interp(tu, t, pitch), label="pitch")
    ax4.set_xlabel("s")
    ax4.set_ylabel("deg")
    ax4.legend(fontsize=8)
    ax4.set_title("rig roll (once per stride) and pitch (per step, plus the hand's wander)", fontsize=10)
    fig.tight_layout()
    fig.savefig(a.out, dpi=80)
    print("figure: %s (%d map points, route %.0f s)" % (a.out, mid.sum(), t[-1]))


if __name__ == "__main__":
    main()
