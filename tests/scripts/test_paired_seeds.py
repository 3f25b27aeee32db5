#!/usr/bin/python3
"""scripts/paired_seeds.py on a hand-made bench folder: the per-seed differences, their median, the
lower / higher counts and the exact Wilcoxon p (zeros dropped, ties averaged), the seeds only one
pipeline finished left out, and a clear error naming what exists.

Usage: test_paired_seeds.py SCRIPTS_DIR
"""
import csv
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPTS = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "../../scripts")
FIELDS = ["pipeline", "sequence", "seed", "status", "SLAM ATE m"]


def bench_folder(root, rows):
    with open(os.path.join(root, "results.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        for r in rows:
            w.writerow(dict(zip(FIELDS, r)))


def run(*args):
    return subprocess.run(["/usr/bin/python3", os.path.join(SCRIPTS, "paired_seeds.py"), *args],
                          capture_output=True, text=True)


class PairedSeeds(unittest.TestCase):
    def test_all_lower_on_five_seeds(self):
        with tempfile.TemporaryDirectory() as d:
            rows = []
            for i, (a, b) in enumerate([(1.0, 0.9), (1.2, 1.0), (0.8, 0.75), (1.1, 0.7), (1.0, 0.6)]):
                rows += [("base", "mine", 201 + i, "ok", a), ("new", "mine", 201 + i, "ok", b)]
            rows.append(("new", "mine", 299, "ok", 5.0))  # no baseline for this seed: not paired
            rows.append(("base", "mine", 298, "failed", ""))
            bench_folder(d, rows)
            r = run(d, "base", "new")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("5 seeds", r.stdout)
            self.assertIn("median difference -0.2000", r.stdout)
            self.assertIn("lower on 5, higher on 0 of 5", r.stdout)
            # Every difference negative: the two extreme sign assignments of 2^5, p = 2 / 32.
            self.assertIn("p 0.0625", r.stdout)
            self.assertNotIn("seed 299", r.stdout)

    def test_zeros_dropped_and_ties_averaged(self):
        with tempfile.TemporaryDirectory() as d:
            diffs = [0.0, -0.1, -0.1, 0.1, -0.3]
            rows = []
            for i, x in enumerate(diffs):
                rows += [("base", "forest", 101 + i, "ok", 1.0), ("new", "forest", 101 + i, "ok", 1.0 + x)]
            bench_folder(d, rows)
            r = run(d, "base", "new")
            self.assertEqual(r.returncode, 0, r.stderr)
            # Non-zero |d|: 0.1, 0.1, 0.1, 0.3 -> ranks 2, 2, 2, 4; W+ = 2 (the one positive), centre 5;
            # |W - 5| >= 3 for W in {0, 2} and {8, 10}: 1 + 3 + 3 + 1 = 8 of 16 assignments -> p 0.5.
            self.assertIn("p 0.5", r.stdout)
            self.assertIn("lower on 3, higher on 1 of 5", r.stdout)

    def test_unknown_pipeline_names_what_exists(self):
        with tempfile.TemporaryDirectory() as d:
            bench_folder(d, [("base", "mine", 201, "ok", 1.0)])
            r = run(d, "base", "typo")
            self.assertNotEqual(r.returncode, 0)
            self.assertIn("no finished 'typo' rows", r.stderr)
            self.assertIn("pipelines: base", r.stderr)
            r = run(d, "base", "base", "--metric", "SLAM ATE")
            self.assertIn("no column 'SLAM ATE'", r.stderr)


if __name__ == "__main__":
    unittest.main()
