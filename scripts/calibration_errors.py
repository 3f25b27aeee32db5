#!/usr/bin/python3
"""How close an odometry's online calibration (issue #16) came to the simulator's true values, per
run and over seeds: the worst and the final error of the Doppler scale (relative, %) and of the
mounting yaw (deg) after a given distance travelled, from each run folder's calibration.csv against
the truth counters of its metrics.json (truth_radar_doppler_scale, truth_radar_mount_yaw_error_deg),
and the odometry's t_rel.

Run folders of a suite (OUT/jobs/PIPELINE__SEQUENCE__seedN) are grouped by PIPELINE__SEQUENCE; one
table row per group: mean ± sd over its seeds, the largest, and on how many seeds the worst error
after the distance is within the issue's tolerance (0.1 % and 0.1 deg).

Usage: calibration_errors.py [--after-m 200] [--per-run] RUN_DIR...
"""
import argparse
import csv
import json
import os
import re
import statistics
import sys


def truth(run):
    with open(os.path.join(run, "metrics.json")) as f:
        m = json.load(f)
    t = {}
    for counters in m.get("counters", {}).values():
        for k in ("truth_radar_doppler_scale", "truth_radar_mount_yaw_error_deg"):
            if k in counters:
                t[k] = counters[k]
    return m, t


def run_errors(run, after_m):
    path = os.path.join(run, "calibration.csv")
    if not os.path.exists(path) or not os.path.exists(os.path.join(run, "metrics.json")):
        return None  # not calibrating, or not finished (metrics.json is written at the end)
    m, t = truth(run)
    if "truth_radar_doppler_scale" not in t:
        sys.exit(f"{run}: metrics.json has no truth_radar_doppler_scale (not simulated data?)")
    with open(path) as f:
        rows = [r for r in csv.DictReader(f)]
    late = [r for r in rows if float(r["distance_m"]) >= after_m]
    if not late:
        return None
    k_true = t["truth_radar_doppler_scale"]
    yaw_true = t.get("truth_radar_mount_yaw_error_deg", 0.0)
    scale_err = [100.0 * (float(r["scale"]) / k_true - 1.0) for r in late]
    yaw_err = [float(r["mount_yaw_deg"]) - yaw_true for r in late]
    return {
        "scale_worst_pct": max(abs(e) for e in scale_err),
        "scale_final_pct": scale_err[-1],
        "yaw_worst_deg": max(abs(e) for e in yaw_err),
        "yaw_final_deg": yaw_err[-1],
        "t_rel_pct": m.get("odometry", {}).get("t_rel_pct", float("nan")),
        "scale_pairs": int(late[-1]["scale_pairs"]),
    }


def fmt(values, digits):
    if len(values) == 1:
        return f"{values[0]:.{digits}f}"
    return f"{statistics.mean(values):.{digits}f} ± {statistics.stdev(values):.{digits}f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--after-m", type=float, default=200.0)
    ap.add_argument("--per-run", action="store_true", help="also one line per run")
    a = ap.parse_args()
    groups = {}
    for run in a.runs:
        e = run_errors(run, a.after_m)
        if e is None:
            print(f"{run}: no calibration.csv rows after {a.after_m:g} m (or no metrics.json: not finished), "
                  "skipped", file=sys.stderr)
            continue
        name = os.path.basename(os.path.normpath(run))
        key = re.sub(r"__seed\d+$", "", name)
        groups.setdefault(key, []).append((name, e))
        if a.per_run:
            print(f"{name}: scale worst {e['scale_worst_pct']:.3f} % final {e['scale_final_pct']:+.3f} %, "
                  f"yaw worst {e['yaw_worst_deg']:.3f} deg final {e['yaw_final_deg']:+.3f} deg, "
                  f"t_rel {e['t_rel_pct']:.3f} %, {e['scale_pairs']} pairs")
    if not groups:
        sys.exit("no run with a calibration.csv")
    print(f"| runs | seeds | scale: worst error after {a.after_m:g} m, % | largest | within 0.1 % | final error, % "
          f"| mount yaw: worst error after {a.after_m:g} m, deg | largest | within 0.1 deg | odometry t_rel % |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for key in sorted(groups):
        es = [e for _, e in groups[key]]
        sw = [e["scale_worst_pct"] for e in es]
        yw = [e["yaw_worst_deg"] for e in es]
        print(f"| {key} | {len(es)} | {fmt(sw, 3)} | {max(sw):.3f} | {sum(v <= 0.1 for v in sw)} of {len(es)} "
              f"| {fmt([e['scale_final_pct'] for e in es], 3)} | {fmt(yw, 3)} | {max(yw):.3f} "
              f"| {sum(v <= 0.1 for v in yw)} of {len(es)} | {fmt([e['t_rel_pct'] for e in es], 3)} |")


if __name__ == "__main__":
    main()
