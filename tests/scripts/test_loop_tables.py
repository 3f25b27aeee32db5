#!/usr/bin/python3
"""The loop tables of docs/results.md from hand-made run folders: verification_pr.py --over-seeds
(one row per bench job name without its seed, mean ± sd over the seeds, a node's candidates only,
the node's own decisions counted apart from the verifier's), facing_profile.py --accepted
--by estimated (accepted loops binned by their edge's length, not the truth's) and
roc_over_seeds.py (the alignment classifiers' AUROC over seed folders) and loop_counts.py (a bench row's
loop counts, a job without accepted loops among them).

Usage: test_loop_tables.py SCRIPTS_DIR
"""
import csv
import io
import json
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPTS = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "../../scripts")
FIELDS = ["node", "probability", "accepted", "label_distance", "label_overlap", "direction", "gt_overlap",
          "gt_distance_m", "tx_m", "ty_m", "tz_m", "facing_overlap", "yaw_disagreement_deg", "yaw_deg", "gt_yaw_deg"]


def write_run(root, name, rows):
    path = os.path.join(root, name)
    os.makedirs(path)
    with open(os.path.join(path, "loops.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in FIELDS})
    return path


def row(node, p, accepted, label, **kw):
    r = {"node": node, "probability": p, "accepted": accepted, "label_distance": label, "label_overlap": label,
         "direction": "opposite" if node == "loops_opposite" else "same", "gt_overlap": 0.5 if label else 0.1,
         "gt_distance_m": 11.0, "tx_m": 11.0, "ty_m": 0.0, "tz_m": 0.0}
    r.update(kw)
    return r


def run(script, *args):
    out = subprocess.run([sys.executable, os.path.join(SCRIPTS, script), *args], capture_output=True, text=True)
    return out.returncode, out.stdout, out.stderr


class VerificationOverSeeds(unittest.TestCase):
    def test_one_row_per_job_name_with_the_spread_over_seeds(self):
        with tempfile.TemporaryDirectory() as d:
            # Seed 1: the verifier ranks perfectly (AP 1), accepts both true (> 0.9) and one false at
            # 0.95, which a later gate rejected (accepted 0). Seed 2: one true missed (0.5), AP 1.
            # The other node's candidates must not count.
            a = write_run(d, "p__mine__seed1", [row("loops", 0.99, 1, 1), row("loops", 0.97, 1, 1),
                                                 row("loops", 0.95, 0, 0), row("loops", 0.1, 0, 0),
                                                 row("loops_opposite", 0.99, 1, 0)])
            b = write_run(d, "p__mine__seed2", [row("loops", 0.99, 1, 1), row("loops", 0.5, 0, 1),
                                                 row("loops", 0.2, 0, 0)])
            code, out, err = run("verification_pr.py", a, b, "--over-seeds", "--node", "loops")
            self.assertEqual(code, 0, err)
            cells = [c.strip() for c in out.strip().split("|")[1:-1]]
            # job, rule, seeds, candidates, true, AP, precision @ 0.9, recall @ 0.9, false at the
            # verifier, the node's accepted / false
            self.assertEqual(cells[0], "p · mine")
            self.assertEqual(cells[2:5], ["2", "7", "4"])
            self.assertEqual(cells[5], "1.000 ± 0.000")
            # precision 2/3 and 1/1: mean 0.833, sd 0.236; recall 1 and 0.5: 0.750 ± 0.354
            self.assertEqual(cells[6], "0.833 ± 0.236 (2 seeds)")
            self.assertEqual(cells[7], "0.750 ± 0.354")
            self.assertEqual(cells[8], "1")
            self.assertEqual(cells[9], "3 / 0")

    def test_a_node_without_candidates_is_named(self):
        with tempfile.TemporaryDirectory() as d:
            a = write_run(d, "p__mine__seed1", [row("loops", 0.99, 1, 1)])
            code, out, err = run("verification_pr.py", a, "--over-seeds", "--node", "loops_opposite")
            self.assertEqual(code, 1)
            self.assertIn("loops_opposite", err)


class FacingProfile(unittest.TestCase):
    def test_accepted_loops_by_their_edge_length(self):
        with tempfile.TemporaryDirectory() as d:
            # Two accepted facing loops: one whose edge is 3.5 m long (truth 3.9 m) sharing 18 %, one
            # 11.2 m (truth 11.0) sharing 80 %; a rejected candidate at 4 m that must not count.
            a = write_run(d, "r", [row("loops_opposite", 0.99, 1, 0, gt_overlap=0.18, gt_distance_m=3.9, tx_m=3.5),
                                   row("loops_opposite", 0.99, 1, 1, gt_overlap=0.8, gt_distance_m=11.0, tx_m=11.2),
                                   row("loops_opposite", 0.99, 0, 0, gt_overlap=0.0, gt_distance_m=4.0, tx_m=4.0)])
            code, out, err = run("facing_profile.py", "--accepted", "--by", "estimated", a)
            self.assertEqual(code, 0, err)
            lines = out.strip().splitlines()
            self.assertEqual(lines[0], "separation_m,n,mean_overlap,share_at_least_0.3,below_0.3")
            self.assertEqual(lines[1:], ["3-4,1,0.180,0.000,1", "11-12,1,0.800,1.000,0"])
            # By the truth, every judged candidate: 3-4 m holds the accepted one, 4-5 m the rejected one.
            code, out, err = run("facing_profile.py", a)
            self.assertEqual(out.strip().splitlines()[1:3], ["3-4,1,0.180,0.000,1", "4-5,1,0.000,0.000,1"])

    def test_judged_candidates_by_the_estimated_facing_overlap(self):
        with tempfile.TemporaryDirectory() as d:
            # Estimated 0.35 (a bin edge: 0.35-0.40, not 0.30-0.35) sharing 25 % and 0.37 sharing 40 %;
            # 0.62 sharing 70 %; one judged without a facing search (no facing_overlap) must not count.
            a = write_run(d, "r", [row("loops_opposite", 0.99, 1, 0, gt_overlap=0.25, facing_overlap=0.35),
                                   row("loops_opposite", 0.99, 0, 1, gt_overlap=0.4, facing_overlap=0.37),
                                   row("loops_opposite", 0.99, 1, 1, gt_overlap=0.7, facing_overlap=0.62),
                                   row("loops_opposite", 0.99, 0, 0, gt_overlap=0.1),
                                   row("loops_opposite", 0.99, 0, 0, gt_overlap=0.2, facing_overlap=-1)])
            code, out, err = run("facing_profile.py", "--by", "facing_overlap", a)
            self.assertEqual(code, 0, err)
            # -1: the search found no keyframe in its window, a row of its own.
            self.assertEqual(out.strip().splitlines(), ["facing_overlap,n,mean_overlap,share_at_least_0.3,below_0.3",
                                                        "none,1,0.200,0.000,1", "0.35-0.40,2,0.325,0.500,1",
                                                        "0.60-0.65,1,0.700,1.000,0"])


class RocOverSeeds(unittest.TestCase):
    def test_mean_spread_and_which_set_wins(self):
        with tempfile.TemporaryDirectory() as d:
            values = {"201": {"cfear": 0.9, "coral": 0.8}, "202": {"cfear": 0.7, "coral": 0.8}, "203": {"cfear": 0.95}}
            for seed, sets in values.items():
                os.makedirs(os.path.join(d, "seed-" + seed))
                for k, v in sets.items():
                    with open(os.path.join(d, "seed-" + seed, f"roc_{k}.json"), "w") as f:
                        f.write('{"auroc": %r, "points": []}' % v)
            code, out, err = run("roc_over_seeds.py", d)
            self.assertEqual(code, 0, err)
            rows = [line for line in out.splitlines() if line.startswith("| c")]
            # cfear over three seeds: 0.85 ± 0.1323; coral over two (seed 203 misses it, named on
            # stderr): 0.8 ± 0; "highest on" counts seeds that have every set: cfear 201, coral 202.
            self.assertEqual(rows, ["| cfear | 3 | 0.8500 ± 0.1323 | 0.7000 | 0.9500 | 1 |",
                                    "| coral | 2 | 0.8000 ± 0.0000 | 0.8000 | 0.8000 | 1 |"])
            self.assertIn("seed-203/roc_coral.json: missing", err)


class LoopCounts(unittest.TestCase):
    def test_a_run_without_accepted_loops_counts_zero(self):
        # loop_counts.py sums a bench row's jobs; a run that accepted no loop has null false-positive
        # counts (no precision) and no loops.edge_error: zero, not a crash (session 22: a spinning
        # run that spun out).
        with tempfile.TemporaryDirectory() as d:
            def job(name, loops, rows):
                path = write_run(os.path.join(d, "jobs"), name, rows)
                by_direction = {k: {"accepted_true": 0, "accepted_false": 0, "opportunities": 4, "recall": 0.0}
                                for k in ("same", "opposite")}
                with open(os.path.join(path, "metrics.json"), "w") as f:
                    json.dump({"loops": {**loops, "by_direction": by_direction}}, f)
            job("p__mine__seed1", {"accepted": 0, "false_positive": None, "dangerous_failures": 0,
                                   "overlap_rule": {"false_positive": None, "dangerous_failures": 0}}, [])
            job("p__mine__seed2", {"accepted": 1, "false_positive": 1, "dangerous_failures": 1,
                                   "overlap_rule": {"false_positive": 1, "dangerous_failures": 1},
                                   "edge_error": {"same": {"wrong": 1}, "opposite": {"wrong": 0}}},
                [row("loops", 0.95, 1, 0, yaw_disagreement_deg=1.0, yaw_deg=0.0, gt_yaw_deg=0.0)])
            code, out, err = run("loop_counts.py", d)
            self.assertEqual(code, 0, err)
            for part in ("'edges': 1", "'fp': 1", "'ofp': 1", "'wrong': 1", "'cand': 1", "'jobs': 2"):
                self.assertIn(part, out)


if __name__ == "__main__":
    unittest.main(verbosity=2)
