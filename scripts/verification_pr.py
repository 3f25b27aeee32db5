#!/usr/bin/python3
"""Precision-recall of loop verification from a run folder whose loop node had a verifier: every
candidate's verifier probability (loops.csv) against its ground-truth label (6 m rule, or the
overlap rule with --overlap). Prints average precision and precision / recall at the operating
threshold (default 0.9). Recall here is over labelled true candidates; metrics.json's recall is
over loop opportunities.

Usage: verification_pr.py RUN_DIR [--threshold 0.9] [--overlap]
"""
import csv
import os
import sys


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    run = sys.argv[1]
    threshold = float(sys.argv[sys.argv.index("--threshold") + 1]) if "--threshold" in sys.argv else 0.9
    column = "label_overlap" if "--overlap" in sys.argv else "label_distance"
    rows = []
    with open(os.path.join(run, "loops.csv")) as f:
        for r in csv.DictReader(f):
            if r[column] != "":
                rows.append((float(r["probability"]), r[column] == "1"))
    positives = sum(1 for _, t in rows if t)
    ranked = sorted(rows, key=lambda x: -x[0])
    tp = fp = 0
    ap = 0.0
    for _, truth in ranked:
        if truth:
            tp += 1
            ap += tp / (tp + fp) / positives if positives else 0.0
        else:
            fp += 1
    acc = [(p, t) for p, t in rows if p > threshold]
    atp = sum(1 for _, t in acc if t)
    precision = atp / len(acc) if acc else float("nan")
    recall = atp / positives if positives else float("nan")
    print(f"| {os.path.basename(os.path.normpath(run))} | {column} | {len(rows)} | {positives} | {ap:.3f} | "
          f"{precision:.3f} | {recall:.3f} | {len(acc) - atp} |")


if __name__ == "__main__":
    main()
