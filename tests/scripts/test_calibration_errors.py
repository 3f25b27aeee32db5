#!/usr/bin/python3
"""calibration_errors.py from hand-made run folders: the worst and the final error after the given
distance against the truth counters of metrics.json, rows grouped by bench job name without its
seed, and the count of seeds within the issue's tolerance.

Usage: test_calibration_errors.py SCRIPTS_DIR
"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPTS = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "../../scripts")
HEADER = ("stamp_s,distance_m,scale,scale_sigma,mount_yaw_deg,mount_yaw_sigma_deg,yaw_observations,scale_pairs,"
          "rejected_scale_pairs\n")


def write_run(root, name, rows, k_true=1.005, yaw_true=0.5, t_rel=0.7):
    path = os.path.join(root, name)
    os.makedirs(path)
    with open(os.path.join(path, "calibration.csv"), "w") as f:
        f.write(HEADER)
        for i, (d, k, yaw) in enumerate(rows):
            f.write(f"{1700000000 + i},{d},{k},0.001,{yaw},0.01,{10 * i},{i},0\n")
    with open(os.path.join(path, "metrics.json"), "w") as f:
        json.dump({"odometry": {"t_rel_pct": t_rel},
                   "counters": {"data": {"truth_radar_doppler_scale": k_true,
                                         "truth_radar_mount_yaw_error_deg": yaw_true}}}, f)
    return path


class CalibrationErrors(unittest.TestCase):
    def test_worst_after_the_distance_and_seeds_within_tolerance(self):
        with tempfile.TemporaryDirectory() as root:
            # Seed 1: 2 % off before 200 m (not counted), then 0.3 % and finally 0.05 % high.
            a = write_run(root, "cons__mine__seed1",
                          [(0, 1.0, 0.0), (150, 1.005 * 1.02, 0.4), (200, 1.005 * 1.003, 0.45),
                           (400, 1.005 * 1.0005, 0.52)])
            # Seed 2: within 0.05 % and 0.05 deg after 200 m.
            b = write_run(root, "cons__mine__seed2",
                          [(0, 1.0, 0.0), (250, 1.005 * 0.9995, 0.55), (500, 1.005, 0.5)], t_rel=0.9)
            out = subprocess.run([sys.executable, os.path.join(SCRIPTS, "calibration_errors.py"), "--per-run", a, b],
                                 capture_output=True, text=True, check=True).stdout
            self.assertIn("cons__mine__seed1: scale worst 0.300 % final +0.050 %, yaw worst 0.050 deg final "
                          "+0.020 deg, t_rel 0.700 %, 3 pairs", out)
            row = [line for line in out.splitlines() if line.startswith("| cons__mine |")]
            self.assertEqual(len(row), 1, out)
            cells = [c.strip() for c in row[0].strip("|").split("|")]
            self.assertEqual(cells[1], "2")
            self.assertEqual(cells[2], "0.175 ± 0.177")  # worst scale errors 0.300 and 0.050 %
            self.assertEqual(cells[3], "0.300")
            self.assertEqual(cells[4], "1 of 2")
            self.assertEqual(cells[7], "0.050")
            self.assertEqual(cells[8], "2 of 2")
            self.assertEqual(cells[9], "0.800 ± 0.141")

    def test_a_run_that_never_passed_the_distance_is_skipped(self):
        with tempfile.TemporaryDirectory() as root:
            a = write_run(root, "x__forest__seed1", [(0, 1.0, 0.0), (100, 1.0, 0.0)])
            r = subprocess.run([sys.executable, os.path.join(SCRIPTS, "calibration_errors.py"), a],
                               capture_output=True, text=True)
            self.assertNotEqual(r.returncode, 0)
            self.assertIn("no calibration.csv rows after 200 m", r.stderr)


if __name__ == "__main__":
    unittest.main()
