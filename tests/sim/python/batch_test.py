"""Robot.metrics_batch: the same bits as single Robot.metrics calls, whatever the thread
count or the memory layout of Q."""

import csv
import subprocess
import unittest

import numpy as np

import mrms
from tool_output import random_postures, tool

FIELDS = ("mrm_kg", "principal_masses_kg", "principal_axes", "gim", "manipulability", "coupled_manipulability",
          "position_m")


class BatchVersusSingle(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.robot = mrms.Robot.from_urdf()
        # enough rows for several threads (a thread takes at least 256 rows)
        cls.Q = random_postures(cls.robot, 1500, seed=7)

    def assert_batch_is_singles(self, b, Q, point):
        self.assertEqual(len(b), len(Q))
        for k in range(0, len(Q), 37):
            m = self.robot.metrics(Q[k], point=point)
            for f in FIELDS:
                np.testing.assert_array_equal(getattr(b, f)[k], getattr(m, f), err_msg=f"{f} row {k}")
            self.assertEqual(mrms.STATUS_NAMES[b.status[k]], m.status)

    def test_identical_to_single_calls(self):
        for point in ("tcp", "flange", "panda_link4:0,0.1,0"):
            with self.subTest(point=point):
                self.assert_batch_is_singles(self.robot.metrics_batch(self.Q, point=point), self.Q, point)

    def test_every_row_against_single_calls(self):
        Q = self.Q[:300]
        b = self.robot.metrics_batch(Q, threads=2)
        single = np.array([self.robot.metrics(q).mrm_kg for q in Q])
        np.testing.assert_array_equal(b.mrm_kg, single)

    def test_thread_count_does_not_change_a_bit(self):
        ref = self.robot.metrics_batch(self.Q, threads=1)
        for threads in (2, 3, 5, 0):
            b = self.robot.metrics_batch(self.Q, threads=threads)
            for f in FIELDS + ("status",):
                np.testing.assert_array_equal(getattr(b, f), getattr(ref, f), err_msg=f"{f}, {threads} threads")

    def test_layouts_and_dtypes(self):
        ref = self.robot.metrics_batch(self.Q[:20])
        fortran = np.asfortranarray(self.Q[:20])
        strided = np.repeat(self.Q[:20], 2, axis=0)[::2]
        as_list = self.Q[:20].tolist()
        for Q in (fortran, strided, as_list, self.Q[:20].astype(np.longdouble)):
            np.testing.assert_array_equal(self.robot.metrics_batch(Q).mrm_kg, ref.mrm_kg)

    def test_shapes(self):
        b = self.robot.metrics_batch(self.Q[:4])
        self.assertEqual(b.mrm_kg.shape, (4,))
        self.assertEqual(b.principal_masses_kg.shape, (4, 3))
        self.assertEqual(b.principal_axes.shape, (4, 3, 3))
        self.assertEqual(b.position_m.shape, (4, 3))
        self.assertEqual(b.status.dtype, np.int8)
        empty = self.robot.metrics_batch(np.empty((0, 7)))
        self.assertEqual(empty.mrm_kg.shape, (0,))
        self.assertEqual(empty.principal_axes.shape, (0, 3, 3))

    def test_singular_rows(self):
        b = self.robot.metrics_batch(self.Q[:10], point="panda_link1")
        self.assertTrue(np.all(b.status == mrms.STATUS_NAMES.index("singular")))
        self.assertTrue(np.all(np.isinf(b.mrm_kg)))
        b = self.robot.metrics_batch(self.Q[:10])
        self.assertTrue(np.all(b.status != mrms.STATUS_NAMES.index("singular")))


class SelfMotion(unittest.TestCase):
    def test_samples_keep_the_tcp_pose(self):
        robot = mrms.Robot.from_urdf()
        q_min = mrms.postures()["q_min"]
        sm = robot.self_motion(q_min)
        self.assertGreaterEqual(sm["branch_of_q"], 0)
        Q = sm["q"]
        self.assertGreater(len(Q), 10)
        # every sample puts the TCP where q_min puts it (closed-form IK: round-off, 1e-9 m
        # allows for the DH-vs-MuJoCo check's own tolerance of the model)
        p = robot.metrics_batch(Q).position_m
        np.testing.assert_allclose(p, np.tile(robot.metrics(q_min).position_m, (len(Q), 1)), atol=1e-9)
        lim = robot.joint_limits
        self.assertTrue(np.all((Q >= lim[:, 0] - 1e-9) & (Q <= lim[:, 1] + 1e-9)))
        # q_min itself lies on an interval of its branch
        self.assertTrue(any(iv["branch"] == sm["branch_of_q"] and iv["q7_lo_rad"] <= q_min[6] <= iv["q7_hi_rad"]
                            for iv in sm["intervals"]))

    def test_same_manifold_as_cube_enumerate(self):
        robot = mrms.Robot.from_urdf()
        sm = robot.self_motion(mrms.postures()["q_min"], q7_samples=72)
        out = subprocess.run([tool("cube"), "enumerate", "--posture", "q_min", "--q7-samples", "72"], check=True,
                             capture_output=True, text=True).stdout
        rows = list(csv.DictReader(out.splitlines()))
        self.assertEqual(len(rows), len(sm["q"]))
        self.assertEqual([int(r["branch"]) for r in rows], list(sm["branch"]))
        self.assertEqual(len({r["interval"] for r in rows}), len(sm["intervals"]))
        q_cube = np.array([[float(r[f"q{j}_rad"]) for j in range(1, 8)] for r in rows])
        np.testing.assert_allclose(sm["q"], q_cube, rtol=0, atol=5e-11)  # printed with 10 decimals
        mrm = robot.metrics_batch(sm["q"]).mrm_kg
        # printed with 10 significant digits (%.10g): half a unit of the 10th
        np.testing.assert_allclose(mrm, [float(r["mrm_kg"]) for r in rows], rtol=5e-10, atol=0)


if __name__ == "__main__":
    unittest.main()
