#!/usr/bin/python3
"""The alignment classifiers' held-out AUROC over seeds (issue #17): reads DIR/seed-*/roc_<set>.json
(written by `EVAL_SEEDS="201 ... 210" scripts/alignment-roc.sh`) and prints one Markdown row per
feature set: the number of seeds, mean ± sample standard deviation, min and max, and on how many
seeds that set had the highest AUROC of all sets (a tie counts for each set in it). A seed folder missing a set's file is named on
stderr and left out of that set's row.

Usage: roc_over_seeds.py DIR [DIR ...]   e.g. roc_over_seeds.py runs/roc/forest
"""
import glob
import json
import os
import statistics
import sys


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    failed = False
    for root in sys.argv[1:]:
        seeds = sorted(glob.glob(os.path.join(root, "seed-*")))
        if not seeds:
            print(f"roc_over_seeds.py: {root}: no seed-* folders (EVAL_SEEDS=... scripts/alignment-roc.sh writes them)",
                  file=sys.stderr)
            failed = True
            continue
        sets = sorted({os.path.basename(p)[4:-5] for s in seeds for p in glob.glob(os.path.join(s, "roc_*.json"))})
        auroc = {k: {} for k in sets}
        for s in seeds:
            for k in sets:
                path = os.path.join(s, f"roc_{k}.json")
                if not os.path.exists(path):
                    print(f"roc_over_seeds.py: {path}: missing, left out", file=sys.stderr)
                    continue
                with open(path) as f:
                    auroc[k][s] = float(json.load(f)["auroc"])
        best = {k: 0 for k in sets}
        for s in seeds:
            have = {k: auroc[k][s] for k in sets if s in auroc[k]}
            if len(have) == len(sets):
                top = max(have.values())
                for k, v in have.items():  # a tie counts for every set that reaches the top
                    best[k] += v >= top - 1e-12
        print(f"{root}:")
        print("| feature set | seeds | AUROC mean ± sd | min | max | highest on |")
        print("| --- | --- | --- | --- | --- | --- |")
        for k in sets:
            v = list(auroc[k].values())
            if not v:
                continue
            sd = statistics.stdev(v) if len(v) > 1 else 0.0
            print(f"| {k} | {len(v)} | {statistics.mean(v):.4f} ± {sd:.4f} | {min(v):.4f} | {max(v):.4f} | {best[k]} |")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
