#!/usr/bin/env python3
"""Loop counts of a bench folder, per pipeline row, summed over its jobs: accepted edges, false
positives and dangerous failures under both truth rules, wrong edges (loops.edge_error.*.wrong), and
accepted candidates whose registered yaw differs by more than 15 deg from the odometry's
(`yaw_disagreement_deg` in loops.csv) or from ground truth; and per direction
(loops.by_direction) the accepted true / false loops under the overlap rule and the pooled recall
(opportunity keyframes closed over all opportunities of the row's jobs). A job without
metrics.json (not finished) is skipped and named on stderr.

  /usr/bin/python3 scripts/loop_counts.py BENCH_OUT [ROW ...]

Without ROW, every pipeline row found under BENCH_OUT/jobs (job folders are ROW__SEQUENCE__SEED).
"""
import csv
import glob
import json
import os
import sys


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    jobs = sorted(glob.glob(os.path.join(out, "jobs", "*")))
    rows = sys.argv[2:] or sorted({os.path.basename(j).split("__")[0] for j in jobs})
    for row in rows:
        n = dict(edges=0, fp=0, dang=0, ofp=0, odang=0, wrong=0, cand=0, yaw15=0, gt15=0, jobs=0)
        found = {"same": 0.0, "opposite": 0.0}
        opportunities = {"same": 0, "opposite": 0}
        for job in sorted(glob.glob(os.path.join(out, "jobs", row + "__*"))):
            if not os.path.exists(os.path.join(job, "metrics.json")):
                print(f"loop_counts.py: {job}: no metrics.json (not finished), skipped", file=sys.stderr)
                continue
            n["jobs"] += 1
            with open(os.path.join(job, "metrics.json")) as f:
                loops = json.load(f)["loops"]
            for d in ("same", "opposite"):
                b = loops["by_direction"][d]
                n[d + "_true"] = n.get(d + "_true", 0) + b["accepted_true"]
                n[d + "_false"] = n.get(d + "_false", 0) + b["accepted_false"]
                opportunities[d] += b["opportunities"]
                found[d] += (b["recall"] or 0.0) * b["opportunities"]
            n["edges"] += loops["accepted"]

            def count(key, value):
                # null: no accepted loop (no precision to count from; 0 false) or no ground truth.
                if value is None and loops["accepted"]:
                    print(f"loop_counts.py: {job}: {key} unknown (no ground truth?), counted as 0", file=sys.stderr)
                n[key] += value or 0

            count("fp", loops["false_positive"])
            count("dang", loops["dangerous_failures"])
            count("ofp", loops["overlap_rule"]["false_positive"])
            count("odang", loops["overlap_rule"]["dangerous_failures"])
            edge_error = loops.get("edge_error", {})  # absent without accepted loops
            n["wrong"] += sum(edge_error.get(d, {}).get("wrong", 0) for d in ("same", "opposite"))
            with open(os.path.join(job, "loops.csv")) as f:
                for c in csv.DictReader(f):
                    if c["accepted"] != "1":
                        continue
                    n["cand"] += 1
                    n["yaw15"] += abs(float(c["yaw_disagreement_deg"])) > 15
                    n["gt15"] += abs((float(c["yaw_deg"]) - float(c["gt_yaw_deg"]) + 180) % 360 - 180) > 15
        for d in ("same", "opposite"):
            n[d + "_recall"] = round(found[d] / opportunities[d], 3) if opportunities[d] else None
        print(row, n)


if __name__ == "__main__":
    main()
