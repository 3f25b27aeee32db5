#!/usr/bin/python3
"""Place-recognition report of a run folder with a loop node (its loops.csv and metrics.json):
recall@1 and recall@k of the retrieval (before verification) over the run's loop opportunities,
average precision of the best candidate ranked by the descriptor distance d_sc alone and by the
joint cost d_sc + d_odom, and same- vs opposite-direction true candidates (ground-truth relative
yaw below / above 90°). Ground truth: the 6 m rule. Prints a Markdown row; --json for JSON.

Usage: retrieval_report.py RUN_DIR [--json]
       retrieval_report.py --suite BENCH_OUT   (mean ± sample sd over the seeds of every
                                               pipeline × sequence of an `rslam bench` folder)
"""
import csv
import json
import os
import re
import statistics
import sys

from verification_pr import average_precision  # scripts/verification_pr.py, beside this one


def report_of(run):
    metrics = json.load(open(os.path.join(run, "metrics.json")))
    opportunities = metrics["loops"].get("opportunities") or 0
    by_query = {}
    with open(os.path.join(run, "loops.csv")) as f:
        for row in csv.DictReader(f):
            if row["label_distance"] == "":
                continue
            by_query.setdefault(row["query_id"], []).append(row)
    top1 = topk = 0
    best = []
    same_dir = opposite_dir = opposite_accepted = 0
    for rows in by_query.values():
        rows.sort(key=lambda r: int(r["rank"]))
        labels = [r["label_distance"] == "1" for r in rows]
        top1 += labels[0]
        topk += any(labels)
        r0 = rows[0]
        best.append((float(r0["d_sc"]), float(r0["joint_cost"]), labels[0]))
        for r, lab in zip(rows, labels):
            if lab:
                if abs(float(r["gt_yaw_deg"])) > 90:
                    opposite_dir += 1
                    opposite_accepted += r["accepted"] == "1"
                else:
                    same_dir += 1
    positives = sum(1 for b in best if b[2])
    report = {
        "run": run,
        "queries_with_candidates": len(by_query),
        "loop_opportunities": opportunities,
        "recall_at_1": top1 / opportunities if opportunities else None,
        "recall_at_k": topk / opportunities if opportunities else None,
        "ap_d_sc": average_precision([(-b[0], b[2]) for b in best], positives),
        "ap_joint": average_precision([(-b[1], b[2]) for b in best], positives),
        "true_candidates_same_direction": same_dir,
        "true_candidates_opposite_direction": opposite_dir,
        "opposite_direction_accepted": opposite_accepted,
    }
    return report


def suite(out):
    """Every job folder of a bench output, grouped by pipeline and sequence (its __seed<S> dropped)."""
    groups = {}
    jobs = os.path.join(out, "jobs")
    for name in sorted(os.listdir(jobs)):
        if not os.path.exists(os.path.join(jobs, name, "loops.csv")):
            continue
        groups.setdefault(re.sub(r"__seed\d+$", "", name), []).append(report_of(os.path.join(jobs, name)))
    keys = ["loop_opportunities", "recall_at_1", "recall_at_k", "ap_d_sc", "ap_joint",
            "true_candidates_same_direction", "true_candidates_opposite_direction"]
    print("| job | seeds | " + " | ".join(keys) + " |")
    print("| --- | --- | " + " | ".join("---" for _ in keys) + " |")
    for g, reps in groups.items():
        cells = []
        for k in keys:
            v = [r[k] for r in reps if r[k] is not None and r[k] == r[k]]
            if not v:
                cells.append("n/a")
            elif len(v) == 1:
                cells.append(f"{v[0]:.3f}")
            else:
                cells.append(f"{statistics.mean(v):.3f} ± {statistics.stdev(v):.3f}")
        print(f"| {g} | {len(reps)} | " + " | ".join(cells) + " |")


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    if sys.argv[1] == "--suite":
        if len(sys.argv) < 3:
            sys.exit(__doc__)
        suite(sys.argv[2])
        return
    run = sys.argv[1]
    report = report_of(run)
    same_dir = report["true_candidates_same_direction"]
    opposite_dir = report["true_candidates_opposite_direction"]
    opposite_accepted = report["opposite_direction_accepted"]
    if "--json" in sys.argv:
        print(json.dumps(report, indent=2))
        return
    fmt = lambda v: "n/a" if v is None or v != v else f"{v:.3f}"  # noqa: E731
    print(f"| {os.path.basename(os.path.normpath(run))} | {report['loop_opportunities']} | {fmt(report['recall_at_1'])} | "
          f"{fmt(report['recall_at_k'])} | {fmt(report['ap_d_sc'])} | {fmt(report['ap_joint'])} | "
          f"{same_dir} | {opposite_dir} | {opposite_accepted} |")


if __name__ == "__main__":
    main()
