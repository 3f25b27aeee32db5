#!/usr/bin/python3
"""Two pipelines of one bench folder paired on seeds: the per-seed differences of a metric
(pipeline − baseline), their median, on how many seeds it is lower, and the two-sided p of an
exact Wilcoxon signed-rank test (zero differences dropped, tied magnitudes given their average
rank) — what `rslam bench`'s summary.md reports against its first pipeline only, for any pair.

Usage: paired_seeds.py OUT BASELINE PIPELINE [--metric "SLAM ATE m"] [--sequence NAME]
OUT is a `rslam bench --out` folder (its results.csv); only seeds both finished (status ok) count.
"""
import argparse
import csv
import itertools
import os
import statistics
import sys


def ranks(values):
    """Average ranks (1-based) of values."""
    order = sorted(range(len(values)), key=lambda i: values[i])
    r = [0.0] * len(values)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        for k in range(i, j + 1):
            r[order[k]] = (i + j) / 2.0 + 1.0
        i = j + 1
    return r


def wilcoxon_exact(diffs):
    """Two-sided exact p of the signed-rank statistic over every sign assignment (n <= 20)."""
    d = [x for x in diffs if round(x, 9) != 0.0]
    n = len(d)
    if n == 0:
        return 1.0
    if n > 20:
        raise SystemExit("paired_seeds.py: more than 20 non-zero pairs; the exact enumeration is for small seed sets")
    # Magnitudes equal to 1e-9 are ties (differences of metrics printed to a few digits).
    r = ranks([round(abs(x), 9) for x in d])
    w_plus = sum(ri for ri, x in zip(r, d) if x > 0)
    total = sum(r)
    centre = total / 2.0
    observed = abs(w_plus - centre)
    extreme = 0
    for signs in itertools.product((0, 1), repeat=n):
        w = sum(ri for ri, s in zip(r, signs) if s)
        if abs(w - centre) >= observed - 1e-12:
            extreme += 1
    return extreme / 2.0**n


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("out")
    ap.add_argument("baseline")
    ap.add_argument("pipeline")
    ap.add_argument("--metric", default="SLAM ATE m")
    ap.add_argument("--sequence")
    a = ap.parse_args()
    path = os.path.join(a.out, "results.csv")
    if not os.path.exists(path):
        sys.exit(f"paired_seeds.py: {path} not found (a `rslam bench --out` folder has one)")
    rows = list(csv.DictReader(open(path, newline="")))
    if rows and a.metric not in rows[0]:
        sys.exit(f"paired_seeds.py: no column '{a.metric}' in {path}; columns: {', '.join(rows[0].keys())}")

    def values(pipeline):
        v = {}
        for r in rows:
            if r["pipeline"] != pipeline or r.get("status") != "ok" or r.get(a.metric, "") == "":
                continue
            if a.sequence and r["sequence"] != a.sequence:
                continue
            v[(r["sequence"], int(r["seed"]))] = float(r[a.metric])
        return v

    base, other = values(a.baseline), values(a.pipeline)
    for name, v in ((a.baseline, base), (a.pipeline, other)):
        if not v:
            have = sorted({r["pipeline"] for r in rows})
            sys.exit(f"paired_seeds.py: no finished '{name}' rows in {path}; pipelines: {', '.join(have)}")
    keys = sorted(set(base) & set(other))
    diffs = [other[k] - base[k] for k in keys]
    print(f"{a.pipeline} − {a.baseline}, {a.metric}, {len(keys)} seeds")
    for k, dv in zip(keys, diffs):
        print(f"  {k[0]} seed {k[1]}: {base[k]:.4f} -> {other[k]:.4f} ({dv:+.4f})")
    print(f"median difference {statistics.median(diffs):+.4f}; lower on {sum(x < 0 for x in diffs)}, "
          f"higher on {sum(x > 0 for x in diffs)} of {len(diffs)}; Wilcoxon signed-rank p {wilcoxon_exact(diffs):.3g}")


if __name__ == "__main__":
    main()
