"""mrms.plan_motion against `motion plan`'s result files: the summaries exactly (the same
doubles through the same JSON writer), the joint trajectory to every digit (%.17g), the
per-sample tracks and the binding labels of samples.csv; bad input as ValueError/OSError."""

import csv
import json
import os
import subprocess
import tempfile
import unittest

import numpy as np

import mrms
from tool_output import tool

SOURCE = os.path.normpath(os.path.join(os.path.dirname(__file__), "../../.."))
LIMITS = os.path.join(SOURCE, "experiments", "motions", "panda_limits.yaml")

# a short pass along x0 (0.2 m, 200 samples): every strategy plans it in well under a second
TASK = f"""
name: short_pass
limits: {LIMITS}
waypoints:
  - {{position_m: [0.415, 0.0, 0.226], tool_down_yaw_rad: 0.7853981633974483}}
  - {{position_m: [0.615, 0.0, 0.226]}}
regions: all
samples: 200
"""


class PlanMotionAgainstTheTool(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.task = os.path.join(cls.tmp.name, "short_pass.yaml")
        with open(cls.task, "w") as f:
            f.write(TASK)
        cls.out = os.path.join(cls.tmp.name, "out")
        subprocess.run([tool("motion"), "plan", "--task", cls.task, "--out", cls.out, "--no-plots", "--quiet"], check=True)
        cls.plan = mrms.plan_motion(cls.task)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def read(self, name):
        with open(os.path.join(self.out, name)) as f:
            return f.read()

    def test_strategies_and_summaries(self):
        self.assertEqual(sorted(self.plan["strategies"]), ["baseline", "database", "local"])
        self.assertEqual(self.plan["mass"], "directional")
        for name, s in self.plan["strategies"].items():
            with self.subTest(strategy=name):
                summary = json.loads(self.read(f"{name}/summary.json"))
                self.assertTrue(s["ok"], s["message"])
                self.assertEqual(summary["status"], "ok")
                self.assertEqual(s["cycle_time_s"], summary["cycle_time_s"])
                self.assertEqual(s["mean_mrm_kg"], summary["mean_mrm_kg"])
                self.assertEqual(s["worst_margin_mps"], summary["worst_margin"]["margin_mps"])
                self.assertEqual(s["t_s"][-1], s["cycle_time_s"])

    def test_arrays_match_the_files(self):
        for name, s in self.plan["strategies"].items():
            with self.subTest(strategy=name):
                rows = list(csv.reader(self.read(f"{name}/joint_trajectory.csv").splitlines()))
                values = np.array(rows[1:], dtype=float)
                self.assertEqual(rows[0][0], "time")
                n = len(s["t_s"])
                self.assertEqual(s["q_rad"].shape, (n, 7))
                np.testing.assert_array_equal(values[:, 0], s["t_s"])
                np.testing.assert_array_equal(values[:, 1:], s["q_rad"])
                samples = list(csv.DictReader(self.read(f"{name}/samples.csv").splitlines()))
                self.assertEqual(len(samples), n)
                self.assertEqual([r["binding"] for r in samples], s["binding"])
                np.testing.assert_array_equal([float(r["speed_tcp_mps"]) for r in samples], s["speed_mps"][:, 0])
                np.testing.assert_array_equal([float(r["mrm_tcp_kg"]) for r in samples], s["mrm_kg"][:, 0])
                # the plan keeps every sample at or below the limit (the time scaling's first-order bound)
                finite = np.isfinite(s["limit_mps"][:, 0])
                self.assertTrue(np.all(s["speed_mps"][finite, 0] <= s["limit_mps"][finite, 0]))

    def test_options_and_errors(self):
        p = mrms.plan_motion(self.task, strategies=["baseline"], region="hand", mass="max")
        self.assertEqual(list(p["strategies"]), ["baseline"])
        self.assertEqual(p["regions"], ["hand"])
        self.assertEqual(p["mass"], "max")
        with self.assertRaisesRegex(ValueError, "no transient contact"):
            mrms.plan_motion(self.task, region="skull")
        with self.assertRaisesRegex(ValueError, "unknown strategy"):
            mrms.plan_motion(self.task, strategies=["fast"])
        with self.assertRaises(FileNotFoundError):
            mrms.plan_motion(os.path.join(self.tmp.name, "missing.yaml"))
        bad = os.path.join(self.tmp.name, "bad.yaml")
        with open(bad, "w") as f:
            f.write(TASK + "speed: 3\n")
        with self.assertRaisesRegex(ValueError, "speed: unknown key"):
            mrms.plan_motion(bad)


if __name__ == "__main__":
    unittest.main()
