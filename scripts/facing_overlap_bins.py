#!/usr/bin/env python3
"""How the opposite-direction node's estimated facing overlap (loops.csv `facing_overlap`, the overlap
of the chosen facing pair under the registered pose, gated by `facing_min_overlap`) compares with the
true overlap of that pair (`gt_overlap`), over the accepted opposite-direction loops of a bench row.

  /usr/bin/python3 scripts/facing_overlap_bins.py BENCH_OUT ROW

Prints, per bin of the estimate, the count, the true overlap's median and minimum, and the share
below the overlap rule's 0.3 (false under that rule).
"""
import csv
import glob
import os
import statistics
import sys


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    pairs = []
    for path in glob.glob(os.path.join(sys.argv[1], "jobs", sys.argv[2] + "__*", "loops.csv")):
        with open(path) as f:
            for c in csv.DictReader(f):
                if c["accepted"] != "1" or c["direction"] != "opposite":
                    continue
                try:
                    pairs.append((float(c["facing_overlap"]), float(c["gt_overlap"])))
                except ValueError:
                    continue  # no facing search (e.g. an anchor without a facing keyframe) or no truth
    print(f"{len(pairs)} accepted opposite-direction loops")
    for lo, hi in [(0.3, 0.33), (0.33, 0.36), (0.36, 0.4), (0.4, 0.5), (0.5, 1.01)]:
        g = [t for e, t in pairs if lo <= e < hi]
        if g:
            below = sum(1 for t in g if t < 0.3) / len(g)
            print(f"estimate [{lo:.2f}, {hi:.2f}): n {len(g)}, true median {statistics.median(g):.3f}, "
                  f"min {min(g):.3f}, share below 0.3 {below:.3f}")


if __name__ == "__main__":
    main()
