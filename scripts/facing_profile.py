#!/usr/bin/python3
"""Ground-truth view overlap of opposite-direction keyframe pairs by their ground-truth separation,
from the loops.csv of run folders: where two radars facing each other share a view. It is how the
facing window of configs/radar4d/tbv_mine.yaml (facing_target_separation_m, facing_max_separation_m)
was read off the training seeds; run it on training runs only.

Every judged candidate of the given loop node (default loops_opposite) whose ground-truth direction
is opposite counts once, binned by its ground-truth distance (1 m bins): n, the mean overlap
(gt_overlap, the overlap rule's fraction) and the share at or above the rule's 30 %.

Usage: facing_profile.py [--node NAME] [--max-m M] RUN_DIR [RUN_DIR ...]
  e.g. facing_profile.py runs/bench/mine_train_seeds/jobs/*
"""
import argparse
import collections
import csv
import os
import sys


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", help="run folders with loops.csv")
    ap.add_argument("--node", default="loops_opposite", help="loop node (column 'node' of loops.csv)")
    ap.add_argument("--max-m", type=int, default=25, help="largest separation bin printed")
    a = ap.parse_args()
    bins = collections.defaultdict(list)
    for run in a.runs:
        path = os.path.join(run, "loops.csv")
        if not os.path.exists(path):
            sys.exit(f"facing_profile: {path}: no such file (a run folder of rslam run has one)")
        with open(path, newline="") as f:
            for r in csv.DictReader(f):
                if r.get("node") != a.node or r.get("direction") != "opposite" or not r.get("gt_overlap"):
                    continue
                bins[int(float(r["gt_distance_m"]))].append(float(r["gt_overlap"]))
    if not bins:
        sys.exit(f"facing_profile: no opposite-direction candidates of node '{a.node}' with a ground-truth overlap")
    print("separation_m,n,mean_overlap,share_at_least_0.3")
    for k in sorted(bins):
        if k > a.max_m:
            break
        v = bins[k]
        print(f"{k}-{k + 1},{len(v)},{sum(v) / len(v):.3f},{sum(x >= 0.3 for x in v) / len(v):.3f}")


if __name__ == "__main__":
    main()
