#!/usr/bin/python3
"""Ground-truth view overlap of opposite-direction keyframe pairs by their ground-truth separation,
from the loops.csv of run folders: where two radars facing each other share a view. It is how the
facing window of configs/radar4d/tbv_mine.yaml (facing_target_separation_m, facing_max_separation_m)
was read off the training seeds; run it on training runs only.

Every judged candidate of the given loop node (default loops_opposite) whose ground-truth direction
is opposite counts once, binned by its ground-truth distance (1 m bins): n, the mean overlap
(gt_overlap, the overlap rule's fraction) and the share at or above the rule's 30 %.

With --accepted only the accepted candidates count (the loops the node closed), and with
--by estimated they are binned by the separation the node knew — the length of the edge's
relative translation (tx_m, ty_m, tz_m of loops.csv) — rather than the ground truth's: a gate on
the separation can only use that one (session 18: the facing pairs the overlap rule calls false).
With --by facing_overlap they are binned by the overlap the facing search estimated under the
loop's pose (loops.csv facing_overlap, 0.05 wide bins; "none": the search found no keyframe in
its window, the row's gt_overlap is then the candidate's own): how far the node's own overlap can be
trusted as a gate against the overlap rule's (session 20).

Usage: facing_profile.py [--node NAME] [--max-m M] [--accepted] [--by {truth,estimated,facing_overlap}]
                         RUN_DIR [RUN_DIR ...]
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
    ap.add_argument("--accepted", action="store_true", help="accepted candidates only")
    ap.add_argument("--by", choices=("truth", "estimated", "facing_overlap"), default="truth",
                    help="bin by the ground-truth separation (default), the edge's estimated one, "
                    "or the facing search's estimated overlap")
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
                if a.accepted and r.get("accepted") != "1":
                    continue
                if a.by == "truth":
                    key = int(float(r["gt_distance_m"]))
                elif a.by == "facing_overlap":
                    if not r.get("facing_overlap"):
                        continue  # judged without a facing search (no keyframe in its submap)
                    o = float(r["facing_overlap"])
                    key = None if o < 0.0 else int(o / 0.05 + 1e-9)  # -1: no keyframe in the window
                else:
                    key = int(sum(float(r[k]) ** 2 for k in ("tx_m", "ty_m", "tz_m")) ** 0.5)
                bins[key].append(float(r["gt_overlap"]))
    if not bins:
        sys.exit(f"facing_profile: no opposite-direction candidates of node '{a.node}' with a ground-truth overlap")
    by_overlap = a.by == "facing_overlap"
    print(("facing_overlap" if by_overlap else "separation_m") + ",n,mean_overlap,share_at_least_0.3,below_0.3")

    def row(label, v):
        print(f"{label},{len(v)},{sum(v) / len(v):.3f},{sum(x >= 0.3 for x in v) / len(v):.3f},{sum(x < 0.3 for x in v)}")

    if None in bins:
        row("none", bins.pop(None))
    for k in sorted(bins):
        if not by_overlap and k > a.max_m:
            break
        row(f"{k * 0.05:.2f}-{(k + 1) * 0.05:.2f}" if by_overlap else f"{k}-{k + 1}", bins[k])

if __name__ == "__main__":
    main()
