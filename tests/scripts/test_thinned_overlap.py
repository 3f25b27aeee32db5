#!/usr/bin/python3
"""scripts/thinned_overlap.py on a hand-made run folder: the overlap rule with both sides thinned
(the rule before session 22) against loops.csv's whole-cloud labels. The candidate keyframe sees a
wall as points every 6 m (its thinned cloud in keyframe_clouds.bin); the query sees the same wall
from 0.8 m beside it, a point every 0.1 m: within 1 m of a thinned wall point only where one lies
within 0.6 m along the wall, a fifth of the query — false thinned, though loops.csv (the whole
cloud) labels the loop true. A second query on the wall line itself is true either way.

Usage: test_thinned_overlap.py SCRIPTS_DIR
"""
import csv
import os
import struct
import subprocess
import sys
import tempfile
import unittest

SCRIPTS = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "../../scripts")
FIELDS = ["node", "query_id", "candidate_id", "query_stamp_s", "candidate_stamp_s", "accepted", "direction",
          "label_overlap"]


def write_clouds(path, clouds):
    with open(path, "wb") as f:
        f.write(b"RSLAMKC1")
        for kf, stamp_ns, pts in clouds:
            f.write(struct.pack("<qqI", kf, stamp_ns, len(pts)))
            for p in pts:
                f.write(struct.pack("<3f", *p))


class ThinnedOverlap(unittest.TestCase):
    def test_a_loop_true_whole_can_be_false_thinned(self):
        with tempfile.TemporaryDirectory() as d:
            run = os.path.join(d, "p__mine__seed1")
            os.makedirs(run)
            # Every keyframe at the world origin, identity rotation: base frame = world frame.
            with open(os.path.join(run, "ground_truth.tum"), "w") as f:
                f.write("# timestamp tx ty tz qx qy qz qw\n")
                for s in (1, 2, 3):
                    f.write(f"{s}.000000000 0 0 0 0 0 0 1\n")
            wall = [(0.1 * i, 4.0, 1.0) for i in range(601)]
            write_clouds(os.path.join(run, "keyframe_clouds.bin"),
                         [(0, 1_000_000_000, wall[::60]), (1, 2_000_000_000, [(x, 4.8, z) for x, _, z in wall]),
                          (2, 3_000_000_000, wall[::3])])
            with open(os.path.join(run, "loops.csv"), "w", newline="") as f:
                w = csv.DictWriter(f, fieldnames=FIELDS)
                w.writeheader()
                base = {"node": "loops_opposite", "candidate_id": 0, "candidate_stamp_s": "1.000000000",
                        "accepted": 1, "direction": "opposite", "label_overlap": 1}
                w.writerow({**base, "query_id": 1, "query_stamp_s": "2.000000000"})
                w.writerow({**base, "query_id": 2, "query_stamp_s": "3.000000000"})
                w.writerow({**base, "query_id": 2, "query_stamp_s": "3.000000000", "label_overlap": 0})
                w.writerow({**base, "query_id": 1, "query_stamp_s": "2.000000000", "accepted": 0})
            out = subprocess.run([sys.executable, os.path.join(SCRIPTS, "thinned_overlap.py"), run],
                                 capture_output=True, text=True)
            self.assertEqual(out.returncode, 0, out.stderr)
            self.assertIn("opposite: 2 true (whole cloud), 1 of them false thinned, 1 false", out.stdout)
            self.assertIn("same: 0 true (whole cloud), 0 of them false thinned, 0 false", out.stdout)


if __name__ == "__main__":
    unittest.main()
