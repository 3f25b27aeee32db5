#!/usr/bin/env python3
"""The real TI IWR6843 recording against a simulated sequence of the simulator's TI-like radar
profile (issue #20 item 3): per-scan distributions of points per scan, range, azimuth, elevation,
return strength, the Doppler ego-velocity fit's inlier share and its residual spread, each pair
with its two-sample Kolmogorov-Smirnov statistic, and a figure.

  build/bin/rslam sim small --out /tmp/ti_sim --seed 105 --set radar_profile=ti_iwr6843 --set duration_s=60
  /usr/bin/python3 scripts/compare_ti_profile.py ../shared/data/real/ti_mmwave_rospkg_demo.bag /tmp/ti_sim/small.bag \
      --figure docs/figures/ti_profile_vs_real.png

--detection-stats adds two rows that compare how detections come about (issue #20 item 2; the
rows above and the default figure are unchanged without it):
  - "return strength rel. scan median dB": each point's return strength minus its scan's median,
    unit-free on both sides if both are dB (the TI driver's intensity is the point's SNR in dB,
    the simulator's power is dB on its own scale);
  - "points seen again next scan (moving)": per scan moving faster than --min-speed-mps (the
    Doppler fit's speed), the share of its points that have a point of the next scan within
    --persistence-radius-m (sensor frame, so the sensor's own motion, ~0.13 m per scan at these
    speeds, is inside the radius).

  build/bin/rslam sim small --out /tmp/ti_like --seed 105 --set radar_profile=ti_iwr6843 \
      --set radar_detection_model=radar_like --set duration_s=60
  /usr/bin/python3 scripts/compare_ti_profile.py ../shared/data/real/ti_mmwave_rospkg_demo.bag /tmp/ti_like/small.bag \
      --detection-stats --figure docs/figures/ti_profile_vs_real_radar_like.png

--second-sim BAG adds a second simulated sequence as two more columns (its median [p10, p90] and
its KS statistic against the real bag) and a third histogram, to compare two simulated worlds
against the real bag in one table (the default table and figure are unchanged without it), e.g.
the small world above against the indoor world walked with a hand-carried rig (docs/simulator.md,
"The indoor world and the hand-carried route"):

  build/bin/rslam sim small --out /tmp/ti_indoor --seed 105 --set world=indoor --set radar_profile=ti_iwr6843 \
      --set radar_mount_xyz_m=[0.05,0,0] --set imu_mount_xyz_m=[0,0,0] --set duration_s=60
  /usr/bin/python3 scripts/compare_ti_profile.py ../shared/data/real/ti_mmwave_rospkg_demo.bag /tmp/ti_sim/small.bag \
      --second-sim /tmp/ti_indoor/small.bag --second-label "indoor, hand-carried"

--imu-gait adds a table of the walking gait in the two bags' IMUs (sensor_msgs/Imu, any topic):
over 1 s windows whose |specific force| varies by more than --walk-threshold-mps2 (a standing
rig: ~0.03 m/s^2, walking: ~1), the step frequency (the peak of |specific force| between 0.5 and
6 Hz), the specific force's std per axis (horizontal sorted, vertical) and the gyro RMS (tilt
axes sorted, vertical axis), and the share of windows standing. Which IMU axis is up is taken as
the one with the largest mean specific force.

The tables in docs/simulator.md that these commands made were measured with the TI profile before
its fit to the real bag; with a later build they need that profile's values set explicitly
($TI_BEFORE, docs/simulator.md "Fitted to the real recording indoors", which also has the fit:
scripts/fit_ti_profile.py).

Both bags are read with Debian's python3-rosbag. The real radar's frame has x along its boresight;
the simulator writes the Hugin's frame (y forward: x_std = y, y_std = -x). Statistics of the data
only: nothing here runs a pipeline.
"""
import argparse
import math
import sys

import numpy as np
import rosbag
from scipy.stats import ks_2samp


def read_scans(path, topic, fields, forward_y):
    """Per scan: an (N, 5) array of x (boresight), y (left), z, doppler, power."""
    scans = []
    with rosbag.Bag(path) as bag:
        for _, msg, _ in bag.read_messages(topics=[topic]):
            offsets = {f.name: f.offset for f in msg.fields}
            missing = [f for f in fields if f not in offsets]
            if missing:
                sys.exit(f"{path}: topic {topic} has no field {missing}; it has {sorted(offsets)}")
            n = msg.width * msg.height
            raw = np.frombuffer(msg.data, dtype=np.uint8).reshape(n, msg.point_step)

            def col(name):
                o = offsets[name]
                return raw[:, o:o + 4].copy().view(np.float32).ravel().astype(float)

            x, y, z = col(fields[0]), col(fields[1]), col(fields[2])
            if forward_y:  # Hugin frame: boresight along +y, +x to the right
                x, y = y, -x
            pts = np.column_stack([x, y, z, col(fields[3]), col(fields[4])])
            scans.append(pts[np.all(np.isfinite(pts), axis=1)])
    return scans


def ego_fit(pts, rng, threshold_mps=0.15, iterations=60):
    """RANSAC on v_d = -u . v (static points, positive Doppler = moving away): the inlier share and
    the RMS residual of the inliers' least-squares fit; None with fewer than 5 points."""
    if len(pts) < 5:
        return None
    r = np.linalg.norm(pts[:, :3], axis=1)
    keep = r > 0.05
    u = pts[keep, :3] / r[keep, None]
    d = pts[keep, 3]
    if len(d) < 5:
        return None
    best = None
    for _ in range(iterations):
        idx = rng.choice(len(d), 3, replace=False)
        try:
            v = np.linalg.solve(-u[idx], d[idx])
        except np.linalg.LinAlgError:
            continue
        inl = np.abs(-u @ v - d) < threshold_mps
        if best is None or inl.sum() > best.sum():
            best = inl
    if best is None or best.sum() < 3:
        return None
    v, *_ = np.linalg.lstsq(-u[best], d[best], rcond=None)
    res = -u[best] @ v - d[best]
    return best.mean(), math.sqrt(float(np.mean(res ** 2))), float(np.linalg.norm(v))


def detection_stats(scans, radius_m, seed, min_speed_mps):
    """Power relative to each scan's median, and the share of a moving scan's points seen again (a
    point of the next scan within radius_m; a standing sensor sees the same points again whatever
    its detection process)."""
    from scipy.spatial import cKDTree
    rng = np.random.default_rng(seed)
    rel = [s[:, 4] - np.median(s[:, 4]) for s in scans if len(s)]
    again = []
    for a, b in zip(scans[:-1], scans[1:]):
        fit = ego_fit(a, rng)
        if len(a) and len(b) and fit is not None and fit[2] > min_speed_mps:
            d, _ = cKDTree(b[:, :3]).query(a[:, :3], k=1)
            again.append(float(np.mean(d < radius_m)))
    return {
        "return strength rel. scan median dB": np.concatenate(rel) if rel else np.zeros(0),
        "points seen again next scan (moving)": np.array(again),
    }


def distributions(scans, seed, min_speed_mps):
    rng = np.random.default_rng(seed)
    allp = np.vstack([s for s in scans if len(s)]) if scans else np.zeros((0, 5))
    rng_m = np.linalg.norm(allp[:, :3], axis=1)
    # A standing sensor fits any Doppler-free cloud exactly: the fit's statistics say something about
    # the radar only while it moves.
    fits = [f for f in (ego_fit(s, rng) for s in scans) if f is not None and f[2] > min_speed_mps]
    return {
        "points per scan": np.array([len(s) for s in scans], dtype=float),
        "range m": rng_m,
        "azimuth deg": np.degrees(np.arctan2(allp[:, 1], allp[:, 0])),
        "elevation deg": np.degrees(np.arcsin(np.clip(allp[:, 2] / np.maximum(rng_m, 1e-9), -1, 1))),
        "return strength (as stored)": allp[:, 4],
        "Doppler fit inlier share": np.array([f[0] for f in fits]),
        "Doppler fit residual m/s": np.array([f[1] for f in fits]),
        "fitted speed m/s": np.array([f[2] for f in fits]),
    }


def imu_gait(path, threshold_mps2):
    """The walking gait in a bag's IMU: see --imu-gait."""
    t, a, w = [], [], []
    with rosbag.Bag(path) as bag:
        topics = [k for k, v in bag.get_type_and_topic_info()[1].items() if v.msg_type == "sensor_msgs/Imu"]
        for _, m, _ in bag.read_messages(topics=topics):
            t.append(m.header.stamp.to_sec())
            a.append([m.linear_acceleration.x, m.linear_acceleration.y, m.linear_acceleration.z])
            w.append([m.angular_velocity.x, m.angular_velocity.y, m.angular_velocity.z])
    t, a, w = np.array(t), np.array(a), np.array(w)
    rate = 1.0 / np.median(np.diff(t))
    n, win = np.linalg.norm(a, axis=1), int(round(rate))
    walking = np.zeros(len(n), dtype=bool)
    windows = range(0, len(n) - win + 1, win)
    for i in windows:
        walking[i:i + win] = n[i:i + win].std() > threshold_mps2
    keys = ["step frequency Hz", "specific force std m/s² (horizontal, vertical)",
            "gyro RMS rad/s (tilt axes, vertical)", "windows standing"]
    if not walking.any():  # a wheeled vehicle: no window moves like a walk
        return dict(zip(keys, ["—", "—", "—", "100 %"]))
    up = int(np.argmax(np.abs(a.mean(axis=0))))
    side = [k for k in range(3) if k != up]
    x = n[walking] - n[walking].mean()
    f = np.fft.rfftfreq(len(x), 1.0 / rate)
    mag = np.abs(np.fft.rfft(x))
    band = (f > 0.5) & (f < 6.0)
    sd, rms = a[walking].std(axis=0), np.sqrt((w[walking] ** 2).mean(axis=0))
    return dict(zip(keys, [
        f"{f[band][np.argmax(mag[band])]:.2f}",
        "%.2f / %.2f, %.2f" % (*sorted(sd[side]), sd[up]),
        "%.2f / %.2f, %.2f" % (*sorted(rms[side]), rms[up]),
        f"{100.0 * (1.0 - walking[:len(windows) * win].mean()):.0f} %",
    ]))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("real_bag")
    ap.add_argument("sim_bag")
    ap.add_argument("--real-topic", default="/ti_mmwave/radar_scan_pcl")
    ap.add_argument("--sim-topic", default="/hugin_raf_1/radar_data")
    ap.add_argument("--figure", default="")
    ap.add_argument("--min-speed-mps", type=float, default=0.3,
                    help="Doppler fit statistics over scans whose fitted speed exceeds this")
    ap.add_argument("--detection-stats", action="store_true",
                    help="also compare power relative to the scan median and scan-to-scan persistence")
    ap.add_argument("--persistence-radius-m", type=float, default=0.3)
    ap.add_argument("--second-sim", default="",
                    help="a second simulated bag: two more columns (median [p10, p90], KS) and a third histogram")
    ap.add_argument("--second-label", default="second simulated",
                    help="the second simulated bag's name in the table header and the figure's legend")
    ap.add_argument("--imu-gait", action="store_true", help="also compare the walking gait in the IMUs")
    ap.add_argument("--walk-threshold-mps2", type=float, default=0.2,
                    help="--imu-gait: a 1 s window is walking when its |specific force| std exceeds this")
    a = ap.parse_args()
    real = read_scans(a.real_bag, a.real_topic, ["x", "y", "z", "velocity", "intensity"], forward_y=False)
    sim = read_scans(a.sim_bag, a.sim_topic, ["x", "y", "z", "doppler", "power"], forward_y=True)
    dr, ds = distributions(real, 1, a.min_speed_mps), distributions(sim, 2, a.min_speed_mps)
    if a.detection_stats:
        dr.update(detection_stats(real, a.persistence_radius_m, 3, a.min_speed_mps))
        ds.update(detection_stats(sim, a.persistence_radius_m, 4, a.min_speed_mps))
    d2 = None
    if a.second_sim:
        sim2 = read_scans(a.second_sim, a.sim_topic, ["x", "y", "z", "doppler", "power"], forward_y=True)
        d2 = distributions(sim2, 5, a.min_speed_mps)
        if a.detection_stats:
            d2.update(detection_stats(sim2, a.persistence_radius_m, 6, a.min_speed_mps))
    print(f"real: {len(real)} scans ({a.real_bag}); simulated: {len(sim)} scans ({a.sim_bag})"
          + (f"; {a.second_label}: {len(sim2)} scans ({a.second_sim})" if d2 else "") + "\n")
    q = lambda v: f"{np.median(v):.3g} [{np.percentile(v, 10):.3g}, {np.percentile(v, 90):.3g}]"
    if d2 is None:
        print("| quantity | real median [p10, p90] | simulated median [p10, p90] | KS statistic |")
        print("| --- | --- | --- | --- |")
    else:
        print(f"| quantity | real median [p10, p90] | simulated median [p10, p90] | KS statistic "
              f"| {a.second_label} median [p10, p90] | KS statistic |")
        print("| --- | --- | --- | --- | --- | --- |")
    for k in dr:
        r, s = dr[k], ds[k]
        if len(r) == 0 or len(s) == 0:
            print(f"| {k} | n = {len(r)} | n = {len(s)} | — |" + (" — | — |" if d2 else ""))
            continue
        row = f"| {k} | {q(r)} | {q(s)} | {ks_2samp(r, s).statistic:.3f} |"
        if d2 is not None:
            s2 = d2[k]
            row += f" {q(s2)} | {ks_2samp(r, s2).statistic:.3f} |" if len(s2) else f" n = {len(s2)} | — |"
        print(row)
    if a.imu_gait:
        bags = [("real", a.real_bag), ("simulated", a.sim_bag)] + ([(a.second_label, a.second_sim)] if d2 else [])
        gaits = [imu_gait(path, a.walk_threshold_mps2) for _, path in bags]
        print("\n| IMU while walking | " + " | ".join(name for name, _ in bags) + " |")
        print("| --- |" + " --- |" * len(bags))
        for k in gaits[0]:
            print(f"| {k} | " + " | ".join(g[k] for g in gaits) + " |")
    if a.figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        rows = (len(dr) + 3) // 4
        fig, axes = plt.subplots(rows, 4, figsize=(16, 3.5 * rows))
        for ax in axes.ravel()[len(dr):]:
            ax.axis("off")
        for ax, k in zip(axes.ravel(), dr):
            r, s = dr[k], ds[k]
            lo = min(np.percentile(r, 0.5), np.percentile(s, 0.5))
            hi = max(np.percentile(r, 99.5), np.percentile(s, 99.5))
            bins = np.linspace(lo, hi if hi > lo else lo + 1, 40)
            if d2 is not None:
                lo = min(lo, np.percentile(d2[k], 0.5))
                hi = max(hi, np.percentile(d2[k], 99.5))
                bins = np.linspace(lo, hi if hi > lo else lo + 1, 40)
            ax.hist(r, bins=bins, density=True, alpha=0.55, label="real TI bag")
            ax.hist(s, bins=bins, density=True, alpha=0.55, label="simulated ti_iwr6843")
            title = f"{k}\nKS {ks_2samp(r, s).statistic:.2f}"
            if d2 is not None:
                ax.hist(d2[k], bins=bins, density=True, histtype="step", lw=1.5, color="k", label=a.second_label)
                title += f" | {a.second_label} {ks_2samp(r, d2[k]).statistic:.2f}"
            ax.set_title(title, fontsize=9)
        axes.ravel()[0].legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(a.figure, dpi=90)
        print(f"\nfigure: {a.figure}")


if __name__ == "__main__":
    main()
