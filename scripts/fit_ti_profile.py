#!/usr/bin/env python3
"""Fit the simulator's TI-like radar profile (radar_profile: ti_iwr6843) to the real TI bag on
statistics of the data only (issue #20 item 3; docs/simulator.md "Fitted to the real recording
indoors"). Nothing here runs a pipeline or looks at a SLAM result.

For each candidate set of values the script simulates `--seeds` (default 101-105, 60 s each) of the
indoor world walked with the hand-carried rig (the rig of configs/radar4d/ti_indoor_sim.yaml),
pools their scans and compares them with the real bag by the two-sample Kolmogorov-Smirnov
statistic of scripts/compare_ti_profile.py's distributions. The objective is the mean KS over the
statistics the sensor's values shape (OBJECTIVE below; range is among them because the detector's
threshold decides how far out echoes are still detected, though the building's size bounds it);
the fitted speed (the walker's) and the points seen again (the detection model's persistence) are
reported but left out. The candidate values are explicit parameters, which win over the
profile's, so the fit needs no rebuild:

  - radar_range_loss_db_per_decade: how the power the detector sees falls with range (the real
    bag's SNR does not fall with range: a CFAR that compares each cell with its neighbours);

  - radar_sensitivity_loss_db: the sensor's sensitivity on the simulator's power scale, i.e. the
    detector's yield (points per scan) at its fixed CFAR threshold;
  - radar_beam_edge_loss_db: the antenna pattern (how points thin out towards the field of view's
    edges: the azimuth and elevation distributions);
  - radar_azimuth_noise_deg = radar_elevation_noise_deg: the angle noise (the Doppler fit's
    residual spread, as before);
  - radar_ghost_probability, radar_clutter_fraction: the multipath and false-alarm rates (the
    Doppler fit's inlier share).

The search is coordinate descent over the grids below, from the --start values, --rounds times.

  /usr/bin/python3 scripts/fit_ti_profile.py --model independent --rounds 1   # 33 candidates, ~7 min
  /usr/bin/python3 scripts/fit_ti_profile.py --model radar_like               # 2 rounds, ~14 min

(the values in plugins/sources/sim/src/radar_profile.cpp are the first command's best; the second
ties with it, docs/simulator.md says why the first was kept).

--evaluate prints the KS table of one set of values (`--set key=value`, repeatable; none: the
profile as built) on `--seeds`, e.g. the held-out seeds 201-203; --before evaluates the profile as
it was before this fit (10 x 10 rays, no cells, no threshold, no beam pattern, power on the
simulator's scale), which explicit values reproduce bit for bit; --before-and-after puts that
(with independent detections, as it was used) beside the values given, and --figure draws both:

  /usr/bin/python3 scripts/fit_ti_profile.py --evaluate --seeds 201 202 203 --model radar_like \
      --before-and-after --figure docs/figures/ti_profile_fit_heldout.png
"""
import argparse
import os
import shutil
import subprocess
import sys

import numpy as np
from scipy.stats import ks_2samp

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from compare_ti_profile import detection_stats, distributions, read_scans  # noqa: E402

ROOT = os.path.dirname(HERE)
REAL_BAG = os.path.join(ROOT, "..", "shared", "data", "real", "ti_mmwave_rospkg_demo.bag")
RIG = ["world=indoor", "radar_profile=ti_iwr6843", "radar_mount_xyz_m=[0.05,0,0]", "imu_mount_xyz_m=[0,0,0]"]
# The profile before this fit, as explicit values (the mechanisms added with the fit are off at 0).
BEFORE = ["radar_azimuth_rays=10", "radar_elevation_rays=10", "radar_range_cell_m=0", "radar_doppler_cell_mps=0",
          "radar_cfar_threshold_db=0", "radar_beam_edge_loss_db=0", "radar_sensitivity_loss_db=0",
          "radar_report_snr=0", "radar_azimuth_noise_deg=1.5", "radar_elevation_noise_deg=1.5",
          "radar_ghost_probability=0.15", "radar_clutter_fraction=0.06", "radar_range_noise_m=0.044",
          "radar_range_loss_db_per_decade=20"]
OBJECTIVE = ["points per scan", "range m", "azimuth deg", "elevation deg", "return strength (as stored)",
             "return strength rel. scan median dB", "Doppler fit inlier share", "Doppler fit residual m/s"]
GRIDS = {
    "radar_range_loss_db_per_decade": [0, 5, 10, 15, 20],
    "radar_sensitivity_loss_db": [34, 36, 38, 40, 41, 42, 43, 44, 46],
    "radar_beam_edge_loss_db": [0, 4, 8, 12, 16],
    "angle_noise_deg": [1.5, 2.0, 2.5, 3.0, 3.5, 4.0],
    "radar_ghost_probability": [0.0, 0.02, 0.05, 0.1, 0.15],
    "radar_clutter_fraction": [0.0, 0.01, 0.03, 0.06, 0.1],
}


def simulate(sets, seeds, work, duration_s, rslam):
    scans = []
    for seed in seeds:
        out = os.path.join(work, f"seed{seed}")
        if os.path.exists(out):
            shutil.rmtree(out)
        cmd = ["nice", rslam, "sim", "small", "--out", out, "--seed", str(seed), "--set", f"duration_s={duration_s}"]
        for s in RIG + sets:
            cmd += ["--set", s]
        subprocess.run(cmd, check=True, capture_output=True)
        scans += read_scans(os.path.join(out, "small.bag"), "/hugin_raf_1/radar_data",
                            ["x", "y", "z", "doppler", "power"], forward_y=True)
        shutil.rmtree(out)
    return scans


def stats(scans, seed):
    d = distributions(scans, seed, 0.3)
    d.update(detection_stats(scans, 0.3, seed + 2, 0.3))
    return d


def as_sets(values):
    sets = []
    for k, v in values.items():
        if k == "angle_noise_deg":
            sets += [f"radar_azimuth_noise_deg={v}", f"radar_elevation_noise_deg={v}"]
        else:
            sets.append(f"{k}={v}")
    return sets


def draw(path, real, sims):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    keys = list(real)
    rows = (len(keys) + 3) // 4
    fig, axes = plt.subplots(rows, 4, figsize=(16, 3.5 * rows))
    for ax in axes.ravel()[len(keys):]:
        ax.axis("off")
    styles = [dict(histtype="step", lw=1.5, color="0.35", ls="--"), dict(histtype="step", lw=1.8, color="C3")]
    for ax, k in zip(axes.ravel(), keys):
        every = [real[k]] + [sim[k] for _, sim in sims]
        lo = min(np.percentile(v, 0.5) for v in every)
        hi = max(np.percentile(v, 99.5) for v in every)
        bins = np.linspace(lo, hi if hi > lo else lo + 1, 40)
        ax.hist(real[k], bins=bins, density=True, alpha=0.45, color="C0", label="real TI bag")
        title = k + "\nKS " + ", ".join(f"{name} {ks_2samp(real[k], sim[k]).statistic:.2f}" for name, sim in sims)
        for (name, sim), style in zip(sims, styles[-len(sims):]):
            ax.hist(sim[k], bins=bins, density=True, label=f"simulated, {name}", **style)
        ax.set_title(title, fontsize=9)
    axes.ravel()[0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    print(f"\nfigure: {path}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--model", default="independent", choices=["independent", "radar_like"])
    ap.add_argument("--seeds", type=int, nargs="+", default=[101, 102, 103, 104, 105])
    ap.add_argument("--duration-s", type=float, default=60.0)
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--start", nargs="*", default=["radar_range_loss_db_per_decade=5", "radar_sensitivity_loss_db=42",
                                                    "radar_beam_edge_loss_db=8", "angle_noise_deg=2",
                                                    "radar_ghost_probability=0.02", "radar_clutter_fraction=0.03"])
    ap.add_argument("--evaluate", action="store_true", help="print one set of values' KS table, no search")
    ap.add_argument("--before", action="store_true", help="--evaluate: the profile before this fit")
    ap.add_argument("--set", action="append", default=[], help="--evaluate: an explicit key=value")
    ap.add_argument("--before-and-after", action="store_true",
                    help="--evaluate: also the profile before this fit (independent detections), side by side")
    ap.add_argument("--figure", default="", help="--evaluate: draw the distributions into this file")
    ap.add_argument("--work", default="/tmp/fit_ti_profile")
    ap.add_argument("--rslam", default=os.path.join(ROOT, "build", "bin", "rslam"))
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    real = stats(read_scans(REAL_BAG, "/ti_mmwave/radar_scan_pcl", ["x", "y", "z", "velocity", "intensity"],
                            forward_y=False), 1)
    model = [f"radar_detection_model={a.model}"]
    q = lambda v: f"{np.median(v):.3g} [{np.percentile(v, 10):.3g}, {np.percentile(v, 90):.3g}]"

    if a.evaluate:
        # --before-and-after: the profile before this fit (independent detections, as it was used)
        # and the values given, side by side.
        columns = [("before", ["radar_detection_model=independent"] + BEFORE)] if a.before_and_after else []
        columns.append(("after" if a.before_and_after else "simulated",
                        model + (BEFORE if a.before else []) + a.set))
        sims = [stats(simulate(sets, a.seeds, a.work, a.duration_s, a.rslam), 2) for _, sets in columns]
        print(f"seeds {' '.join(map(str, a.seeds))}, {a.duration_s:g} s each")
        for name, sets in columns:
            print(f"  {name}: {' '.join(sets)}")
        print("\n| quantity | real median [p10, p90] | "
              + " | ".join(f"{name} median [p10, p90] | KS" for name, _ in columns) + " |")
        print("| --- | --- |" + " --- | --- |" * len(columns))
        for k in real:
            print(f"| {k} | {q(real[k])} | "
                  + " | ".join(f"{q(sim[k])} | {ks_2samp(real[k], sim[k]).statistic:.3f}" for sim in sims) + " |")
        print("| objective: mean KS over " + ", ".join(OBJECTIVE) + " | | "
              + " | ".join(f"| {np.mean([ks_2samp(real[k], sim[k]).statistic for k in OBJECTIVE]):.3f}"
                           for sim in sims) + " |")
        if a.figure:
            draw(a.figure, real, [(name, sim) for (name, _), sim in zip(columns, sims)])
        return

    values = dict(s.split("=", 1) for s in a.start)
    values = {k: float(v) for k, v in values.items()}
    cache = {}

    def objective(v):
        key = tuple(sorted(v.items()))
        if key not in cache:
            sim = stats(simulate(model + as_sets(v), a.seeds, a.work, a.duration_s, a.rslam), 2)
            ks = {k: ks_2samp(real[k], sim[k]).statistic for k in real}
            cache[key] = (float(np.mean([ks[k] for k in OBJECTIVE])), ks)
            print(f"  {' '.join(f'{k}={x:g}' for k, x in v.items())}: objective {cache[key][0]:.3f}  "
                  + " ".join(f"{k.split()[0]}:{ks[k]:.2f}" for k in OBJECTIVE), flush=True)
        return cache[key][0]

    print(f"fit of ti_iwr6843, radar_detection_model {a.model}, seeds {a.seeds}, {a.duration_s:g} s each")
    for r in range(a.rounds):
        for name, grid in GRIDS.items():
            print(f"round {r + 1}: {name}")
            best = min(grid, key=lambda x: objective({**values, name: x}))
            values[name] = float(best)
    best_obj, ks = cache[tuple(sorted(values.items()))]
    print(f"\nbest ({a.model}): {' '.join(f'{k}={x:g}' for k, x in values.items())}, objective {best_obj:.3f}")
    for k in real:
        print(f"  KS {k}: {ks[k]:.3f}" + ("" if k in OBJECTIVE else "  (not in the objective)"))


if __name__ == "__main__":
    main()
