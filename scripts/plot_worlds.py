#!/usr/bin/python3
"""Pictures of the simulator's worlds and sensors, from what `rslam sim` writes.

Each input is a folder written by `rslam sim WORLD --out DIR` (DIR/WORLD.bag in the
Mine-and-Forest layout, DIR/ground_truth.tum, DIR/sim.yaml and, with --spinning, DIR/oxford).
Nothing here calls the simulator: the pictures show the files a user gets.

  world_<world>.png        top-down map: radar points of every Nth scan put in the world frame
                           with the ground truth, the route coloured by time, a height map of the
                           low near points, a zoom where the first and second half of the run pass
                           (red / cyan, white where they agree) and the route height
  scan_<world>_4d.png      one 4D radar scan (--scan DIR): bird's-eye and side views coloured by
                           Doppler and by power, the field of view, Doppler against azimuth with
                           the static-world prediction from the ground truth
  scan_<world>_polar.png   one spinning-radar image (--polar DIR): the PNG as azimuth x range, in
                           Cartesian, and its bins > 60 on the 4D radar map of the run (frame check)

Frames. The bag's clouds are in the Hugin axes (y forward, x right, z up): x_std = y_hugin,
y_std = -x_hugin. The nominal radar mount (radar_mount_xyz_m, radar_mount_rpy_deg, defaults
[0.35, 0, 0.75] m and [0, 0, 0] deg, or the values in sim.yaml) puts them in the base frame;
ground_truth.tum gives T_world_base at every radar and IMU stamp. The spinning radar sits at
spinning_mount_xyz_m ([0, 0, 1.2] m, unrotated); a row's encoder angle a (out of 5600) is
clockwise, so its direction in the base frame is the counter-clockwise angle -a.

Usage (with /usr/bin/python3, which has rosbag, numpy, matplotlib, PIL and yaml):
  for w in forest mine; do build/bin/rslam sim $w --out /tmp/worlds/$w --seed 1; done
  build/bin/rslam sim small --out /tmp/worlds/small --seed 1 --spinning
  scripts/plot_worlds.py --out docs/figures /tmp/worlds/forest /tmp/worlds/mine /tmp/worlds/small \
      --scan /tmp/worlds/forest --polar /tmp/worlds/small
(about 1.5 min; the forest and mine bags are 2 GB each, /tmp is fine.)
"""
import argparse
import io
import math
import os
import sys

import matplotlib
import matplotlib.patches

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

RADAR_TOPIC = "/hugin_raf_1/radar_data"
DEFAULTS = {  # source.sim schema defaults used here (rslam plugins describe source.sim)
    "radar_mount_xyz_m": [0.35, 0.0, 0.75],
    "radar_mount_rpy_deg": [0.0, 0.0, 0.0],
    "radar_azimuth_fov_deg": 100.0,
    "radar_elevation_fov_deg": 30.0,
    "radar_max_range_m": 50.0,
    "radar_min_range_m": 0.5,
    "spinning_mount_xyz_m": [0.0, 0.0, 1.2],
    "spinning_range_resolution_m": 0.0438,
    "laps": 2,
    "hugin_frame": True,
}
R_STD_HUGIN = np.array([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])  # p_std = R p_hugin
DPI = 110


# ----------------------------------------------------------------------------------------- input
def rpy_matrix(rpy):
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return rz @ ry @ rx


def quat_matrices(q):
    """(N, 4) quaternions x y z w -> (N, 3, 3) rotation matrices."""
    q = q / np.linalg.norm(q, axis=1, keepdims=True)
    x, y, z, w = q.T
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
        np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
        np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1),
    ], -2)


def read_tum_ns(path):
    """A TUM trajectory file: int64 nanosecond stamps (parsed from the decimal text, no float
    rounding) and an (n, 7) array of tx ty tz qx qy qz qw."""
    stamps, poses = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            v = line.split()
            s, frac = v[0].split(".") if "." in v[0] else (v[0], "0")
            stamps.append(int(s) * 1000000000 + int((frac + "000000000")[:9]))
            poses.append([float(x) for x in v[1:8]])
    return np.array(stamps, dtype=np.int64), np.array(poses)


class Sequence:
    """One `rslam sim` output folder."""

    def __init__(self, folder):
        self.folder = folder
        with open(os.path.join(folder, "sim.yaml")) as f:
            cfg = yaml.safe_load(f)
        node = next(n for n in cfg["nodes"] if n["plugin"] == "source.sim")
        self.params = dict(DEFAULTS)
        self.params.update(node.get("params") or {})
        self.world = self.params["world"]
        self.bag_path = os.path.join(folder, self.world + ".bag")
        # ground truth (world <- base), int ns stamps
        self.gt_ns, p = read_tum_ns(os.path.join(folder, "ground_truth.tum"))
        self.gt_t = p[:, :3]
        self.gt_R = quat_matrices(p[:, 3:7])
        self.t0_ns = int(self.gt_ns[0])
        seg = np.linalg.norm(np.diff(self.gt_t[:, :2], axis=0), axis=1)
        self.gt_s = np.concatenate([[0.0], np.cumsum(seg)])  # driven distance (2D)
        # radar extrinsic (nominal: what a user is told)
        T = np.eye(4)
        T[:3, :3] = rpy_matrix(np.radians(self.params["radar_mount_rpy_deg"]))  # decode_cloud undoes the Hugin axes
        T[:3, 3] = self.params["radar_mount_xyz_m"]
        self.T_base_radar = T

    def pose_index(self, stamp_ns):
        i = int(np.searchsorted(self.gt_ns, stamp_ns))
        i = min(max(i, 0), len(self.gt_ns) - 1)
        if self.gt_ns[i] != stamp_ns and i > 0 and abs(self.gt_ns[i - 1] - stamp_ns) < abs(self.gt_ns[i] - stamp_ns):
            i -= 1
        return i

    def pose(self, stamp_ns):
        """T_world_base at a stamp (exact when the stamp is a ground-truth stamp, else nearest)."""
        i = self.pose_index(stamp_ns)
        if abs(int(self.gt_ns[i]) - stamp_ns) > 3000000:
            raise RuntimeError("%s: no ground truth within 3 ms of %d" % (self.folder, stamp_ns))
        T = np.eye(4)
        T[:3, :3] = self.gt_R[i]
        T[:3, 3] = self.gt_t[i]
        return T

    def velocity(self, stamp_ns, T_base_frame):
        """Velocity (world) of a frame fixed on the base, by central differences of the ground truth."""
        i = self.pose_index(stamp_ns)
        a, b = max(i - 1, 0), min(i + 1, len(self.gt_ns) - 1)
        dt = (self.gt_ns[b] - self.gt_ns[a]) * 1e-9
        pa = self.gt_t[a] + self.gt_R[a] @ T_base_frame[:3, 3]
        pb = self.gt_t[b] + self.gt_R[b] @ T_base_frame[:3, 3]
        return (pb - pa) / dt

    def radar_scans(self, every=1, indices=None):
        """Yields (index, stamp_ns, points N x 6: x y z doppler power range in the radar's std axes)."""
        import rosbag

        want = None if indices is None else set(indices)
        hugin = bool(self.params.get("hugin_frame", True))
        with rosbag.Bag(self.bag_path) as bag:
            k = -1
            for _, msg, _ in bag.read_messages(topics=[RADAR_TOPIC]):
                k += 1
                if want is not None:
                    if k not in want:
                        continue
                elif k % every:
                    continue
                yield k, msg.header.stamp.secs * 1000000000 + msg.header.stamp.nsecs, decode_cloud(msg, hugin)
                if want is not None and k >= max(want):
                    return


def decode_cloud(msg, hugin=True):
    names = [f.name for f in msg.fields]
    offsets = {f.name: f.offset for f in msg.fields}
    for f in msg.fields:
        if f.datatype != 7:
            raise RuntimeError("field %s is not float32" % f.name)
    dt = np.dtype({"names": names, "formats": ["<f4"] * len(names), "offsets": [offsets[n] for n in names],
                   "itemsize": msg.point_step})
    a = np.frombuffer(msg.data, dtype=dt, count=msg.width * msg.height)
    xyz_h = np.stack([a["x"], a["y"], a["z"]], 1).astype(np.float64)
    xyz = xyz_h @ R_STD_HUGIN.T if hugin else xyz_h  # Hugin -> x forward, y left, z up
    return np.column_stack([xyz, a["doppler"], a["power"], a["range"]])


# --------------------------------------------------------------------------------------- helpers
def save(fig, path):
    """PNG through a 256-colour palette, to keep the files small."""
    buf = io.BytesIO()
    fig.savefig(buf, dpi=DPI, format="png")
    plt.close(fig)
    try:
        from PIL import Image

        buf.seek(0)
        im = Image.open(buf).convert("RGB")
        im.quantize(colors=256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE).save(path, optimize=True)
    except ImportError:  # pragma: no cover
        with open(path, "wb") as f:
            f.write(buf.getvalue())
    print("wrote %s (%.0f kB)" % (path, os.path.getsize(path) / 1024.0))


def every_scan(n):
    if n == 1:
        return "every scan"
    return "every %d%s scan" % (n, "th" if 10 <= n % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(n % 10, "th"))


def route_line(ax, xy, c, cmap, lw=1.4, norm=None):
    seg = np.stack([xy[:-1], xy[1:]], 1)
    lc = LineCollection(seg, cmap=cmap, norm=norm if norm is not None else plt.Normalize(c.min(), c.max()),
                        linewidths=lw)
    lc.set_array(c[:-1])
    ax.add_collection(lc)
    return lc


# ------------------------------------------------------------------------------------ world maps
def world_map(seq, out_dir, every, cell, zoom_size):
    name = seq.world
    t_s = (seq.gt_ns - seq.t0_ns) * 1e-9
    xy = seq.gt_t[:, :2]
    margin = 45.0 if name == "mine" else 60.0  # mine dead ends reach 40 m past the route; forest 55 m
    lo = xy.min(0) - margin
    hi = xy.max(0) + margin
    nx, ny = int(np.ceil((hi[0] - lo[0]) / cell)), int(np.ceil((hi[1] - lo[1]) / cell))
    count = np.zeros((ny, nx))
    hcell = 1.0
    hnx, hny = int(np.ceil((hi[0] - lo[0]) / hcell)), int(np.ceil((hi[1] - lo[1]) / hcell))
    hcells, hz = [], []  # low, near points for the height map

    # the zoom: a place passed in both halves of the run (opposite directions if the world has them)
    half = len(seq.gt_ns) // 2
    zoom_c = pick_zoom(seq, half)
    zpts, zpass = [], []
    n_scans = 0
    n_points = 0
    for k, stamp, p in seq.radar_scans(every=every):
        T = seq.pose(stamp) @ seq.T_base_radar
        w = p[:, :3] @ T[:3, :3].T + T[:3, 3]
        ix = ((w[:, 0] - lo[0]) / cell).astype(int)
        iy = ((w[:, 1] - lo[1]) / cell).astype(int)
        ok = (ix >= 0) & (ix < nx) & (iy >= 0) & (iy < ny)
        np.add.at(count, (iy[ok], ix[ok]), 1.0)
        # height map: points within 12 m (elevation noise 2 deg) and below 0.5 m over the base: the ground
        # or the tunnel floor and the foot of the walls, not tree crowns or the roof
        zb = w[:, 2] - seq.gt_t[seq.pose_index(stamp), 2]
        near = (p[:, 5] < 12.0) & (zb < 0.5)
        hx = ((w[near, 0] - lo[0]) / hcell).astype(int)
        hy = ((w[near, 1] - lo[1]) / hcell).astype(int)
        okh = (hx >= 0) & (hx < hnx) & (hy >= 0) & (hy < hny)
        hcells.append(hy[okh] * hnx + hx[okh])
        hz.append(w[near, 2][okh])
        inz = (np.abs(w[:, 0] - zoom_c[0]) < zoom_size / 2) & (np.abs(w[:, 1] - zoom_c[1]) < zoom_size / 2)
        if inz.any():
            zpts.append(w[inz])
            zpass.append(np.full(int(inz.sum()), 0 if seq.pose_index(stamp) < half else 1, dtype=np.int8))
        n_scans += 1
        n_points += len(p)
    zpts = np.concatenate(zpts) if zpts else np.zeros((0, 3))
    zpass = np.concatenate(zpass) if zpass else np.zeros(0, dtype=np.int8)
    print("%s: %d scans (every %d), %d points" % (name, n_scans, every, n_points))

    extent = [lo[0], lo[0] + nx * cell, lo[1], lo[1] + ny * cell]
    span = hi - lo
    wide = span[0] > 1.6 * span[1]
    if wide:  # the mine: maps on top of each other
        fig = plt.figure(figsize=(12.5, 14.0))
        gs = fig.add_gridspec(3, 2, height_ratios=[1.0, 1.0, 1.1])
        ax_map, ax_h = fig.add_subplot(gs[0, :]), fig.add_subplot(gs[1, :])
        ax_zoom, ax_prof = fig.add_subplot(gs[2, 0]), fig.add_subplot(gs[2, 1])
    else:
        fig = plt.figure(figsize=(12.5, 11.0))
        gs = fig.add_gridspec(2, 2, height_ratios=[1.25, 1.0])
        ax_map, ax_h = fig.add_subplot(gs[0, 0]), fig.add_subplot(gs[0, 1])
        ax_zoom, ax_prof = fig.add_subplot(gs[1, 0]), fig.add_subplot(gs[1, 1])

    # (a) point density + route by time
    dens = count / (cell * cell)
    vmax = np.percentile(dens[dens > 0], 99.7) if (dens > 0).any() else 1.0
    ax_map.imshow(np.where(dens > 0, dens, np.nan), origin="lower", extent=extent, cmap="Greys",
                  norm=LogNorm(vmin=max(vmax / 300.0, 1e-3), vmax=vmax), interpolation="nearest")
    lc = route_line(ax_map, xy[:half + 1], t_s[:half + 1], "plasma", lw=3.2, norm=plt.Normalize(0, t_s[-1]))
    route_line(ax_map, xy[half:], t_s[half:], "plasma", lw=1.1, norm=plt.Normalize(0, t_s[-1]))
    cb = fig.colorbar(lc, ax=ax_map, fraction=0.035, pad=0.01)
    cb.set_label("time on the route [s] (first half drawn wide)")
    ax_map.plot(*xy[0], "o", ms=7, mfc="none", mec="lime", mew=2)
    ax_map.add_patch(plt.Rectangle(zoom_c - zoom_size / 2, zoom_size, zoom_size, fill=False, ec="tab:cyan", lw=1.5))
    ax_map.set_title("%s: radar points of %s in the world frame (log density), route"
                     % (name, every_scan(every)), fontsize=10)
    ax_map.set_xlabel("x world [m]")
    ax_map.set_ylabel("y world [m]")
    ax_map.set_aspect("equal")
    ax_map.set_xlim(extent[0], extent[1])
    ax_map.set_ylim(extent[2], extent[3])

    # (b) height map
    hcells, hz = np.concatenate(hcells), np.concatenate(hz)
    o = np.lexsort((hz, hcells))
    hcells, hz = hcells[o], hz[o]
    starts = np.flatnonzero(np.r_[True, hcells[1:] != hcells[:-1]])
    ends = np.r_[starts[1:], len(hcells)]
    zmean = np.full(hnx * hny, np.nan)
    ok = ends - starts >= 3
    zmean[hcells[starts[ok]]] = hz[(starts[ok] + ends[ok]) // 2]  # median per cell
    zmean = zmean.reshape(hny, hnx)
    hext = [lo[0], lo[0] + hnx * hcell, lo[1], lo[1] + hny * hcell]
    im = ax_h.imshow(zmean, origin="lower", extent=hext, cmap="terrain", interpolation="nearest",
                     vmin=np.nanpercentile(zmean, 2), vmax=np.nanpercentile(zmean, 99.5))
    ax_h.plot(xy[:, 0], xy[:, 1], "-", color="k", lw=0.4)
    cb = fig.colorbar(im, ax=ax_h, fraction=0.035, pad=0.01)
    cb.set_label("median height z of the points [m]")
    ax_h.set_title("height: median z per 1 m cell of points < 12 m away, < 0.5 m over the base",
                   fontsize=10)
    ax_h.set_xlabel("x world [m]")
    ax_h.set_ylabel("y world [m]")
    ax_h.set_aspect("equal")
    ax_h.set_xlim(hext[0], hext[1])
    ax_h.set_ylim(hext[2], hext[3])

    # (c) zoom: the two passes as two colour channels (white where they agree)
    zc = 0.1
    zn_ = int(round(zoom_size / zc))
    rgb = np.zeros((zn_, zn_, 3))
    for ps in (0, 1):
        sel = zpass == ps
        h, _, _ = np.histogram2d(zpts[sel, 1], zpts[sel, 0], bins=zn_,
                                 range=[[zoom_c[1] - zoom_size / 2, zoom_c[1] + zoom_size / 2],
                                        [zoom_c[0] - zoom_size / 2, zoom_c[0] + zoom_size / 2]])
        if h.max() > 0:
            v = np.log1p(h) / np.log1p(np.percentile(h[h > 0], 99.5))
            v = np.clip(v, 0, 1)
            if ps == 0:
                rgb[..., 0] += v  # first pass: red
            else:
                rgb[..., 1] += v  # second pass: green + blue (cyan)
                rgb[..., 2] += v
    ax_zoom.imshow(np.clip(rgb, 0, 1),
                   origin="lower", interpolation="nearest",
                   extent=[zoom_c[0] - zoom_size / 2, zoom_c[0] + zoom_size / 2,
                           zoom_c[1] - zoom_size / 2, zoom_c[1] + zoom_size / 2])
    inside = (np.abs(xy[:, 0] - zoom_c[0]) < zoom_size / 2) & (np.abs(xy[:, 1] - zoom_c[1]) < zoom_size / 2)
    for ps, sl, col, ls in ((0, slice(0, half), "tab:red", "-"), (1, slice(half, None), "tab:cyan", "--")):
        mask = np.zeros_like(inside)
        mask[sl] = inside[sl]
        pts = np.where(mask[:, None], xy, np.nan)
        ax_zoom.plot(pts[:, 0], pts[:, 1], ls, color=col, lw=1.6 if ps == 0 else 0.9)
        idx = np.flatnonzero(mask)
        if len(idx) > 10:  # an arrow for the direction of travel
            j = idx[len(idx) // 2]
            j2 = min(int(np.searchsorted(seq.gt_s, seq.gt_s[j] + 0.12 * zoom_size)), len(xy) - 1)
            d = xy[j2] - xy[j]
            ax_zoom.annotate("", xy=xy[j] + d, xytext=xy[j],
                             arrowprops=dict(arrowstyle="-|>,head_width=0.5,head_length=0.8", color=col, lw=2.0))
    ax_zoom.plot([], [], "s", color="red", label="first half of the run only")
    ax_zoom.plot([], [], "s", color="cyan", label="second half only")
    ax_zoom.plot([], [], "s", color="0.9", mec="k", label="both (white)")
    ax_zoom.legend(loc="upper right", fontsize=8, facecolor="0.3", labelcolor="w", framealpha=0.8)
    ax_zoom.set_xlim(zoom_c[0] - zoom_size / 2, zoom_c[0] + zoom_size / 2)
    ax_zoom.set_ylim(zoom_c[1] - zoom_size / 2, zoom_c[1] + zoom_size / 2)
    ax_zoom.set_aspect("equal")
    ax_zoom.set_title("zoom (cyan box), %g m cells: the passes (arrows) overlap in white" % zc, fontsize=10)
    ax_zoom.set_xlabel("x world [m]")
    ax_zoom.set_ylabel("y world [m]")

    # (d) route height against driven distance
    ax_prof.plot(seq.gt_s, seq.gt_t[:, 2], "-", color="tab:green", lw=1.2)
    ax_prof.set_xlabel("driven distance [m]")
    ax_prof.set_ylabel("base height z [m]")
    ax_prof.set_title("ground-truth height of the base along the route (%.0f m, %.0f s)"
                      % (seq.gt_s[-1], t_s[-1]), fontsize=10)
    ax_prof.grid(alpha=0.3)
    fig.tight_layout()
    save(fig, os.path.join(out_dir, "world_%s.png" % name))


def pick_zoom(seq, half):
    """A route point of the second half with a first-half point within 1.5 m; for the mine one where
    the directions are opposite. Middle of the candidates."""
    xy = seq.gt_t[::20, :2]
    idx = np.arange(len(seq.gt_ns))[::20]
    first = idx < half
    a, b = xy[first], xy[~first]
    heading = seq.gt_R[::20, :2, 0]
    ha, hb = heading[first], heading[~first]
    d = np.linalg.norm(b[:, None, :] - a[None, :, :], axis=2)
    j = d.argmin(1)
    close = d[np.arange(len(b)), j] < 1.5
    # skip the start and end standstill region
    far_from_start = np.linalg.norm(b - seq.gt_t[0, :2], axis=1) > 15.0
    opposite = (hb * ha[j]).sum(1) < -0.5
    # straight there: heading change over +-15 m of route below 10 deg
    sb = seq.gt_s[::20][~first]
    ia = np.clip(np.searchsorted(seq.gt_s, sb - 15.0), 0, len(seq.gt_s) - 1)
    ib = np.clip(np.searchsorted(seq.gt_s, sb + 15.0), 0, len(seq.gt_s) - 1)
    straight = (seq.gt_R[ia, :2, 0] * seq.gt_R[ib, :2, 0]).sum(1) > math.cos(math.radians(10.0))
    close &= straight
    cand = np.flatnonzero(close & far_from_start & opposite) if seq.world == "mine" else np.array([], int)
    if len(cand) == 0:
        cand = np.flatnonzero(close & far_from_start)
    if len(cand) == 0:
        cand = np.arange(len(b))
    return b[cand[len(cand) // 2]].copy()


# --------------------------------------------------------------------------------------- 4D scan
def scan_figure(seq, out_dir, index):
    k, stamp, p = next(seq.radar_scans(indices=[index]))
    T_wb = seq.pose(stamp)
    T_wr = T_wb @ seq.T_base_radar
    v_w = seq.velocity(stamp, seq.T_base_radar)
    v_r = T_wr[:3, :3].T @ v_w  # sensor velocity in the radar's (x forward) axes
    xyz, dop, pw, rng = p[:, :3], p[:, 3], p[:, 4], p[:, 5]
    d = xyz / np.linalg.norm(xyz, axis=1, keepdims=True)
    pred = -(d @ v_r)  # static world, positive moving away
    res = dop - pred
    az = np.degrees(np.arctan2(xyz[:, 1], xyz[:, 0]))
    rmax = float(seq.params["radar_max_range_m"])
    haz = float(seq.params["radar_azimuth_fov_deg"]) / 2
    hel = float(seq.params["radar_elevation_fov_deg"]) / 2
    t = (stamp - seq.t0_ns) * 1e-9
    speed = np.linalg.norm(v_w)
    out_frac = np.mean(np.abs(res) > 0.3)

    fig, axes = plt.subplots(2, 3, figsize=(15.5, 9.6), gridspec_kw=dict(width_ratios=[1, 1, 1.05]))
    dl = max(2.5, np.percentile(np.abs(dop), 99))
    order = np.argsort(np.abs(dop))
    pwo = np.argsort(pw)
    hr = np.hypot(xyz[:, 0], xyz[:, 1])
    for row, (yi, ylab) in enumerate(((1, "y (left) [m]"), (2, "z (up) [m]"))):
        xs = xyz[:, 0] if row == 0 else hr
        for col, (val, cmap, norm, lab, o) in enumerate((
                (dop, "coolwarm", plt.Normalize(-dl, dl), "Doppler [m/s] (+ = moving away)", order),
                (pw, "viridis", plt.Normalize(*np.percentile(pw, [1, 99])), "power [dB]", pwo))):
            ax = axes[row, col]
            sc = ax.scatter(xs[o], xyz[o, yi], c=val[o], cmap=cmap, norm=norm, s=2.0, lw=0, rasterized=True)
            cb = fig.colorbar(sc, ax=ax, fraction=0.04, pad=0.01)
            cb.set_label(lab)
            a = math.radians(haz if row == 0 else hel)
            ax.plot([0, rmax * math.cos(a)], [0, rmax * math.sin(a)], "k--", lw=0.8)
            ax.plot([0, rmax * math.cos(a)], [0, -rmax * math.sin(a)], "k--", lw=0.8)
            arc = np.linspace(-a, a, 100)
            ax.plot(rmax * np.cos(arc), rmax * np.sin(arc), "k--", lw=0.8)
            ax.set_xlabel("x (forward) [m]" if row == 0 else "horizontal range sqrt(x^2 + y^2) [m]")
            ax.set_ylabel(ylab)
            ax.set_xlim(-1, rmax + 2)
            if row == 0:
                ax.set_ylim(-rmax * math.sin(math.radians(haz)) - 2, rmax * math.sin(math.radians(haz)) + 2)
                ax.set_aspect("equal")
                what = "Doppler" if col == 0 else "power"
                ax.set_title("bird's-eye view, coloured by %s; FoV +-%g deg" % (what, haz), fontsize=10)
            else:
                ax.set_ylim(-rmax * math.sin(math.radians(hel)) - 2, rmax * math.sin(math.radians(hel)) + 2)
                what = "Doppler" if col == 0 else "power"
                ax.set_title("side view (range-z), coloured by %s; FoV +-%g deg" % (what, hel), fontsize=10)
            ax.grid(alpha=0.25)
    # Doppler vs azimuth with the static prediction
    ax = axes[0, 2]
    ok = np.abs(res) <= 0.3
    ax.scatter(az[ok], dop[ok], s=1.5, c="0.55", lw=0, label="|Doppler - static| <= 0.3 m/s", rasterized=True)
    ax.scatter(az[~ok], dop[~ok], s=3, c="tab:red", lw=0,
               label="> 0.3 m/s: ghosts, clutter, movers (%.0f %%)" % (100 * out_frac), rasterized=True)
    ag = np.linspace(-haz, haz, 200)
    dd = np.stack([np.cos(np.radians(ag)), np.sin(np.radians(ag)), np.zeros_like(ag)], 1)
    ax.plot(ag, -(dd @ v_r), "k-", lw=1.0, label="static world at elevation 0 (ground truth)")
    mv = find_mover(az, dop, res, xyz)
    if mv is not None:
        ax.add_patch(matplotlib.patches.Ellipse((az[mv].mean(), dop[mv].mean()), 6 * max(az[mv].std(), 1.0),
                                                6 * max(dop[mv].std(), 0.1), fill=False, ec="k", lw=1.0))
        ax.annotate("a moving object? %d points at %.1f m\nwith one Doppler" % (mv.sum(), np.median(rng[mv])),
                    (az[mv].mean(), dop[mv].mean() + 3 * max(dop[mv].std(), 0.1)), xytext=(0, 18),
                    textcoords="offset points", ha="center", fontsize=8, arrowprops=dict(arrowstyle="-", lw=0.6))
        bev = axes[0, 0]
        c = xyz[mv, :2].mean(0)
        rad = max(3 * max(xyz[mv, 0].std(), xyz[mv, 1].std()), 1.5)
        bev.add_patch(plt.Circle(c, rad, fill=False, ec="k", lw=1.0))
        bev.annotate("moving object?", c + [0, rad], xytext=(25, 25), textcoords="offset points", ha="center",
                     fontsize=8, arrowprops=dict(arrowstyle="-", lw=0.6))
    ax.set_xlabel("azimuth [deg] (+ = left)")
    ax.set_ylabel("Doppler [m/s]")
    ax.set_title("Doppler against azimuth", fontsize=10)
    ax.legend(fontsize=7.5, loc="lower center", markerscale=3)
    ax.grid(alpha=0.25)
    ax = axes[1, 2]
    bins = np.linspace(np.percentile(pw, 0.2) - 1, np.percentile(pw, 99.8) + 1, 60)
    ax.hist(pw[ok], bins=bins, color="0.55", label="consistent with the static world")
    ax.hist(pw[~ok], bins=bins, color="tab:red", alpha=0.7, label="inconsistent (> 0.3 m/s)")
    ax.set_xlabel("power [dB]")
    ax.set_ylabel("points")
    ax.set_title("power of the points", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.25)
    fig.suptitle("%s, 4D radar scan %d (t = %.1f s, %d points, sensor speed %.2f m/s), radar frame "
                 "x forward / y left / z up (bag: Hugin axes)" % (seq.world, k, t, len(p), speed), fontsize=11)
    fig.tight_layout()
    save(fig, os.path.join(out_dir, "scan_%s_4d.png" % seq.world))


def find_mover(az, dop, res, xyz=None, min_points=30):
    """Points of the densest (azimuth 4 deg x Doppler 0.3 m/s) cell far (> 0.8 m/s) from the static world:
    a mover's points share one velocity, clutter and ghosts spread out. None if no cell has min_points."""
    far = np.abs(res) > 0.8
    if far.sum() < min_points:
        return None
    h, ea, ed = np.histogram2d(az[far], dop[far], bins=[np.arange(-60, 61, 4.0), np.arange(-10, 10.01, 0.3)])
    i, j = np.unravel_index(np.argmax(h), h.shape)
    if h[i, j] < min_points:
        return None
    ca, cd = 0.5 * (ea[i] + ea[i + 1]), 0.5 * (ed[j] + ed[j + 1])
    sel = far & (np.abs(az - ca) < 6.0) & (np.abs(dop - cd) < 0.45)
    if xyz is not None:  # one object: within 2.5 m of the group's median position
        sel &= np.linalg.norm(xyz - np.median(xyz[sel], axis=0), axis=1) < 2.5
    return sel if sel.sum() >= min_points else None


# ---------------------------------------------------------------------------------- spinning scan
def polar_figure(seq, out_dir, index, cart_range, zoom_range=25.0, map_every=3):
    from PIL import Image

    rdir = os.path.join(seq.folder, "oxford", "radar")
    files = sorted(f for f in os.listdir(rdir) if f.endswith(".png"))
    fname = files[index]
    img = np.array(Image.open(os.path.join(rdir, fname)))
    stamp_us = int(fname[:-4])
    row_us = np.frombuffer(np.ascontiguousarray(img[:, :8]).tobytes(), "<i8")
    enc = np.frombuffer(np.ascontiguousarray(img[:, 8:10]).tobytes(), "<u2").astype(float)
    power = img[:, 11:].astype(float)
    res = float(seq.params["spinning_range_resolution_m"])
    nb = power.shape[1]
    a_cw = enc / 5600.0 * 2 * math.pi  # clockwise from forward
    theta = -a_cw  # counter-clockwise (z up) in the base frame
    vmin, vmax = 30, 130  # noise: median 21, p99 42 (max-pooled higher); targets up to ~140

    fig = plt.figure(figsize=(16.5, 6.4))
    gs = fig.add_gridspec(1, 3, width_ratios=[0.95, 1.0, 1.0])
    ax = fig.add_subplot(gs[0, 0])
    pool = 4  # max over 4 bins for display
    rshow = min(max(1.5 * cart_range, 60.0), nb * res)
    nbp = int(rshow / res) // pool
    pp = power[:, :nbp * pool].reshape(len(power), nbp, pool).max(2)
    deg = np.degrees(a_cw)
    im = ax.imshow(pp, aspect="auto", cmap="inferno", origin="upper", vmin=vmin, vmax=vmax,
                   extent=[0, nbp * pool * res, deg[-1] + 0.45, deg[0] - 0.45], interpolation="nearest")
    cb = fig.colorbar(im, ax=ax, fraction=0.045, pad=0.01)
    cb.set_label("power [8-bit units, 2.5 per dB]")
    ax.set_xlabel("range [m] (max of %d bins of %.4f m; shown to %.0f of %.0f m)" % (pool, res, rshow, nb * res))
    ax.set_ylabel("row = encoder angle, clockwise from forward [deg]")
    ax.set_yticks(np.arange(0, 361, 45))
    ax.set_title("the PNG: %d rows (azimuths) x %d bins" % (len(power), nb), fontsize=10)

    # Cartesian images, base axes at the scan stamp: forward up, left to the left
    def cartesian(half, cell):
        n = int(2 * half / cell)
        c = (np.arange(n) + 0.5) * cell - half
        H, V = np.meshgrid(c, c[::-1])  # H: right positive, V: forward
        fwd, left = V, -H
        r = np.hypot(fwd, left)
        ang = np.mod(np.arctan2(left, fwd), 2 * math.pi)
        th = np.mod(theta, 2 * math.pi)
        order = np.argsort(th)
        ths = th[order]
        j = np.searchsorted(ths, ang)
        j0, j1 = np.mod(j - 1, len(ths)), np.mod(j, len(ths))
        d0 = np.abs(np.angle(np.exp(1j * (ang - ths[j0]))))
        d1 = np.abs(np.angle(np.exp(1j * (ang - ths[j1]))))
        row = order[np.where(d0 < d1, j0, j1)]
        poolc = max(1, int(round(cell / res)))
        ncb = nb // poolc
        pc = power[:, :ncb * poolc].reshape(len(power), ncb, poolc).max(2)
        b = np.clip((r / (res * poolc)).astype(int), 0, ncb - 1)
        return np.where(r < ncb * poolc * res, pc[row, b], 0)

    T_wb = seq.pose(stamp_us * 1000)
    T_ws = T_wb.copy()
    T_ws[:3, 3] += T_wb[:3, :3] @ np.array(seq.params["spinning_mount_xyz_m"], float)
    rt = (seq.gt_t - T_ws[:3, 3]) @ T_ws[:3, :3]
    # the 4D radar map (points 0.3-2.5 m above the base plane, near the spinning radar's 6 deg fan, off the
    # ground) of the whole run, in this scan's frame
    mp = []
    for k, rstamp, p in seq.radar_scans(every=map_every):
        T_wr = seq.pose(rstamp) @ seq.T_base_radar
        w = p[:, :3] @ T_wr[:3, :3].T + T_wr[:3, 3]
        b = (w - T_wb[:3, 3]) @ T_wb[:3, :3]
        keep = (b[:, 2] > 0.3) & (b[:, 2] < 2.5) & (np.abs(b[:, 0]) < zoom_range) & (np.abs(b[:, 1]) < zoom_range)
        mp.append(b[keep])
    mp = np.concatenate(mp)
    # the spinning image's strong bins as points (row azimuth, bin centre)
    rr, bb = np.nonzero(power > 60)
    rng = (bb + 0.5) * res
    th = theta[rr]
    sp = np.stack([rng * np.cos(th), rng * np.sin(th)], 1)  # spinning frame (the mount is unrotated)

    ax = fig.add_subplot(gs[0, 1])
    half = cart_range
    fine = cartesian(half, 0.1)
    m = fine.shape[0] // 3
    coarse = fine[:3 * m, :3 * m].reshape(m, 3, m, 3).max(axis=(1, 3))  # 0.3 m cells, max of 3 x 3
    im = ax.imshow(coarse, cmap="inferno", vmin=vmin, vmax=vmax, interpolation="nearest",
                   extent=[-half, half, -half, half])
    cb = fig.colorbar(im, ax=ax, fraction=0.045, pad=0.01)
    cb.set_label("power [8-bit units]")
    ax.plot(-rt[:, 1], rt[:, 0], "-", color="lime", lw=0.8, label="ground-truth route")
    ax.annotate("", xy=(0, 0.15 * half), xytext=(0, 0), arrowprops=dict(arrowstyle="-|>", color="w", lw=1.5))
    ax.set_xlim(-half, half)
    ax.set_ylim(-half, half)
    ax.set_xlabel("right (-y) [m]")
    ax.set_ylabel("forward (x) [m]")
    ax.legend(loc="lower right", fontsize=8, facecolor="0.3", labelcolor="w", framealpha=0.8)
    ax.set_title("Cartesian, max over 0.3 m cells, +-%.0f m (white arrow: heading)" % half, fontsize=10)

    ax = fig.add_subplot(gs[0, 2])
    half = zoom_range
    ax.scatter(-mp[:, 1], mp[:, 0], s=0.3, c="0.6", lw=0, rasterized=True)
    inz = (np.abs(sp[:, 0]) < half) & (np.abs(sp[:, 1]) < half)
    sc = ax.scatter(-sp[inz, 1], sp[inz, 0], s=3, c=power[rr, bb][inz], cmap="autumn_r", vmin=60, vmax=vmax, lw=0,
                    rasterized=True)
    cb = fig.colorbar(sc, ax=ax, fraction=0.045, pad=0.01)
    cb.set_label("spinning radar power (bins > 60)")
    ax.plot(-rt[:, 1], rt[:, 0], "-", color="tab:green", lw=0.8)
    ax.annotate("", xy=(0, 0.15 * half), xytext=(0, 0), arrowprops=dict(arrowstyle="-|>", color="k", lw=1.5))
    ax.plot([], [], "s", color="0.6", label="4D radar points of %s, 0.3-2.5 m above the base" % every_scan(map_every))
    ax.legend(loc="lower right", fontsize=7.5, markerscale=3)
    ax.set_xlim(-half, half)
    ax.set_ylim(-half, half)
    ax.set_aspect("equal")
    ax.set_xlabel("right (-y) [m]")
    ax.set_ylabel("forward (x) [m]")
    ax.set_title("frame check: bins > 60 (CFEAR z_min) on the 4D radar map", fontsize=10)
    t = (stamp_us * 1000 - seq.t0_ns) * 1e-9
    fig.suptitle("%s world, spinning radar scan %d (%s, t = %.2f s; the rows span %.0f ms, not motion-compensated)"
                 % (seq.world, index, fname, t, (row_us[-1] - row_us[0]) / 1000.0), fontsize=11)
    fig.tight_layout()
    save(fig, os.path.join(out_dir, "scan_%s_polar.png" % seq.world))


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("folders", nargs="*", help="rslam sim output folders: one world map each")
    ap.add_argument("--out", default="docs/figures", help="output folder")
    ap.add_argument("--every", type=int, default=0, help="use every Nth radar scan (0: about 1 500 scans per world)")
    ap.add_argument("--cell", type=float, default=0.25, help="density map cell [m]")
    ap.add_argument("--zoom", type=float, default=0.0, help="zoom box size [m] (0: 40 m, 30 m in the small world)")
    ap.add_argument("--scan", help="rslam sim folder: plot one 4D radar scan")
    ap.add_argument("--scan-index", type=int, default=-1, help="4D scan index (-1: at 40 %% of the run)")
    ap.add_argument("--polar", help="rslam sim --spinning folder: plot one spinning-radar image")
    ap.add_argument("--polar-index", type=int, default=-1, help="spinning scan index (-1: at 30 %% of the run)")
    ap.add_argument("--polar-range", type=float, default=40.0, help="half width of the Cartesian view [m]")
    a = ap.parse_args(argv)
    os.makedirs(a.out, exist_ok=True)
    for folder in a.folders:
        seq = Sequence(folder)
        n_scans = int(round((seq.gt_ns[-1] - seq.gt_ns[0]) * 1e-9 * 10))
        every = a.every if a.every > 0 else max(1, n_scans // 1500)
        zoom = a.zoom if a.zoom > 0 else (30.0 if seq.world == "small" else 40.0)
        world_map(seq, a.out, every, a.cell, zoom)
    if a.scan:
        seq = Sequence(a.scan)
        n_scans = int((seq.gt_ns[-1] - seq.gt_ns[0]) * 1e-9 * 10)
        scan_figure(seq, a.out, a.scan_index if a.scan_index >= 0 else int(0.4 * n_scans))
    if a.polar:
        seq = Sequence(a.polar)
        n = len([f for f in os.listdir(os.path.join(a.polar, "oxford", "radar")) if f.endswith(".png")])
        polar_figure(seq, a.out, a.polar_index if a.polar_index >= 0 else int(0.3 * n), a.polar_range)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
