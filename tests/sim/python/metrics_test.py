"""Robot.metrics, reflected_mass, mrm_gradient, mrm_from_masses against `mrm --json` and
independent routes.

Equality is exact where Python and the tool run the same compiled function on the same
input bits: `mrm --json` prints every double so that it reads back to the same bits, and a
posture passed as repr(float) is read back exactly, so any difference would be a second
code path."""

import math
import os
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

import numpy as np

import mrms
from tool_output import mrm_json, q_arg, random_postures, tool

SOURCE_DIR = os.path.join(os.path.dirname(__file__), "../../..")
sys.path.insert(0, os.path.join(SOURCE_DIR, "tests/support"))
import mjcf_reference  # noqa: E402  (the independent numpy route, tests/support)


def finite_or_inf(x):
    return math.inf if x is None else x


class MetricsAgainstMrmTool(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.robot = mrms.Robot.from_urdf()
        cls.postures = mrms.postures()

    def assert_same_as_tool(self, m, j):
        self.assertEqual(m.status, j["status"])
        self.assertEqual(m.mrm_kg, finite_or_inf(j["mrm_kg"]))
        self.assertEqual(list(m.principal_masses_kg), [finite_or_inf(x) for x in j["principal_masses_kg"]])
        for i in range(3):  # the tool lists axis i as a row; Metrics holds it as column i
            self.assertEqual(list(m.principal_axes[:, i]), j["principal_axes"][i])
        self.assertEqual(m.gim, finite_or_inf(j["gim"]))
        self.assertEqual(m.manipulability, j["manipulability"])
        self.assertEqual(m.coupled_manipulability, j["coupled_manipulability"])
        self.assertEqual(list(m.position_m), j["point"]["position_m"])

    def test_named_postures_and_points(self):
        for name in ("q_min", "q_max"):
            for point in ("tcp", "flange", "panda_link5:0.01,-0.02,0.03"):
                with self.subTest(posture=name, point=point):
                    m = self.robot.metrics(self.postures[name], point=point)
                    self.assert_same_as_tool(m, mrm_json("--posture", name, "--point", point))

    def test_random_postures(self):
        for q in random_postures(self.robot, 5, seed=14):
            with self.subTest(q=list(q)):
                self.assert_same_as_tool(self.robot.metrics(q), mrm_json(q_arg(q)))

    def test_singular_point_on_the_first_joint_axis(self):
        # a point of link 1 on joint 1's axis does not move at all: Lambda_v^-1 = 0
        q = self.postures["q_min"]
        m = self.robot.metrics(q, point="panda_link1")
        self.assertEqual(m.status, "singular")
        self.assertEqual(m.mrm_kg, math.inf)
        self.assert_same_as_tool(m, mrm_json("--posture", "q_min", "--point", "panda_link1"))
        self.assertIsNone(self.robot.mrm_gradient(q, point="panda_link1"))

    def test_robot_options_as_the_tool_flags(self):
        robot = mrms.Robot.from_urdf(hand=False, armature=0.1, tcp_offset=(0.01, 0.0, 0.05))
        j = mrm_json("--posture", "q_max", "--no-hand", "--armature", "0.1", "--tcp-offset", "0.01,0,0.05")
        self.assert_same_as_tool(robot.metrics(self.postures["q_max"]), j)
        self.assertNotEqual(robot.metrics(self.postures["q_max"]).mrm_kg, self.robot.metrics(self.postures["q_max"]).mrm_kg)

    def test_reflected_mass(self):
        for direction in ((1.0, 0.0, 0.0), (0.3, -2.0, 0.7), (1e-3, 1e-3, -1e-3)):
            with self.subTest(direction=direction):
                got = self.robot.reflected_mass(self.postures["q_min"], direction)
                j = mrm_json("--posture", "q_min", "--direction", ",".join(repr(x) for x in direction))
                # the tool normalises the direction once more before the same function does:
                # two roundings of u (1 ulp each) move u^T A u by at most ~4 ulp
                self.assertAlmostEqual(got, j["reflected_mass_kg"], delta=8 * np.finfo(float).eps * got)
                # and 1 / (u^T Lambda_v^-1 u) from the returned matrix (same quantity, numpy)
                m = self.robot.metrics(self.postures["q_min"])
                u = np.array(direction) / np.linalg.norm(direction)
                self.assertAlmostEqual(got, 1.0 / (u @ m.lambda_v_inv @ u), delta=1e-13 * got)

    def test_principal_axes_diagonalise_lambda(self):
        m = self.robot.metrics(self.postures["q_max"])
        V = m.principal_axes
        np.testing.assert_allclose(V.T @ V, np.eye(3), atol=1e-14)
        # Lambda_v^-1 = V diag(1/m) V^T (the eigen-solver is accurate to ~8 eps |lambda|_max)
        A = V @ np.diag(1.0 / m.principal_masses_kg) @ V.T
        np.testing.assert_allclose(A, m.lambda_v_inv, atol=1e-13 * np.abs(m.lambda_v_inv).max())

    def test_gradient_against_central_differences(self):
        q = self.postures["q_max"]
        g = self.robot.mrm_gradient(q)
        self.assertEqual(g.shape, (7,))
        h = 1e-6  # truncation ~h^2 |MRM'''| ~ 1e-12 kg, round-off ~eps MRM / h ~ 1e-9 kg/rad
        fd = np.empty(7)
        for k in range(7):
            e = np.zeros(7)
            e[k] = h
            fd[k] = (self.robot.metrics(q + e).mrm_kg - self.robot.metrics(q - e).mrm_kg) / (2 * h)
        np.testing.assert_allclose(g, fd, atol=1e-7 * np.abs(g).max())


class MjcfRobot(unittest.TestCase):
    """Robot.from_mjcf on the Panda as `mrm --save-mjcf` writes it: the same numbers as
    `mrm --robot FILE.xml` (same compiled route, exactly) and, by the independent URDF route,
    the same physics to round-off."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.xml = os.path.join(cls.tmp.name, "panda.xml")
        subprocess.run([tool("mrm"), "--save-mjcf", cls.xml], check=True, capture_output=True)
        # the exported Panda is another file than the shipped one: its flange and TCP are named
        cls.panda = dict(flange="panda_link8", tcp_offset=(0.0, 0.0, 0.1034))
        cls.panda_flags = ("--flange", "panda_link8", "--tcp-offset", "0,0,0.1034")
        cls.robot = mrms.Robot.from_mjcf(cls.xml, **cls.panda)
        cls.urdf_robot = mrms.Robot.from_urdf()
        cls.postures = mrms.postures()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_same_as_the_tool_reading_the_same_file(self):
        for name in ("q_min", "q_max"):
            for point in ("tcp", "panda_link5:0.01,-0.02,0.03"):
                with self.subTest(posture=name, point=point):
                    m = self.robot.metrics(self.postures[name], point=point)
                    MetricsAgainstMrmTool.assert_same_as_tool(
                        self, m, mrm_json("--robot", self.xml, *self.panda_flags, "--posture", name, "--point", point))

    def test_same_numbers_as_the_numpy_reference_reading_the_file(self):
        # tests/support/mjcf_reference.py: M(q) and the Jacobian from the MJCF text by numpy,
        # no MuJoCo and no code of the suite; with and without panda_joint7 locked
        for lock in ({}, {"panda_joint7": 0.4}):
            robot = mrms.Robot.from_mjcf(self.xml, lock=lock, **self.panda) if lock else self.robot
            for q in random_postures(robot, 3, seed=21):
                for point in ("panda_link8:0,0,0.1034", "panda_link4:0.05,0.02,-0.03"):
                    with self.subTest(lock=lock, q=list(q), point=point):
                        m = robot.metrics(q, point=point)
                        e = mjcf_reference.metrics(self.xml, point, list(q), lock)
                        np.testing.assert_allclose(m.principal_masses_kg, e["principal_masses_kg"], rtol=1e-10)
                        self.assertAlmostEqual(m.mrm_kg, e["mrm_kg"], delta=1e-10 * e["mrm_kg"])
                        np.testing.assert_allclose(m.position_m, e["position_m"], rtol=0, atol=1e-13)

    def test_same_physics_as_the_urdf_route(self):
        self.assertEqual(self.robot.dof, 7)
        self.assertEqual(self.robot.joint_names, self.urdf_robot.joint_names)
        np.testing.assert_array_equal(self.robot.joint_limits, self.urdf_robot.joint_limits)
        self.assertAlmostEqual(self.robot.total_mass_kg, self.urdf_robot.total_mass_kg, delta=1e-12)
        Q = random_postures(self.robot, 50, seed=5)
        a, b = self.robot.metrics_batch(Q), self.urdf_robot.metrics_batch(Q)
        np.testing.assert_allclose(a.mrm_kg, b.mrm_kg, rtol=1e-10)
        np.testing.assert_allclose(a.principal_masses_kg, b.principal_masses_kg, rtol=1e-10)
        np.testing.assert_allclose(a.position_m, b.position_m, atol=1e-12)

    def test_robot_options_apply(self):
        q = self.postures["q_max"]
        a = mrms.Robot.from_mjcf(self.xml, drop_subtree=["panda_hand"], armature=0.1, **self.panda).metrics(q)
        b = mrms.Robot.from_urdf(hand=False, armature=0.1).metrics(q)
        self.assertAlmostEqual(a.mrm_kg, b.mrm_kg, delta=1e-10 * b.mrm_kg)
        self.assertNotAlmostEqual(a.mrm_kg, self.robot.metrics(q).mrm_kg, delta=1e-3)


class MrmFromMasses(unittest.TestCase):
    def test_same_as_the_tool_on_its_principal_masses(self):
        j = mrm_json("--posture", "q_max")
        self.assertEqual(mrms.mrm_from_masses(*j["principal_masses_kg"]), j["mrm_kg"])

    def test_isotropic(self):
        for m in (1e-3, 1.0, 7.5, 1e3):
            self.assertAlmostEqual(mrms.mrm_from_masses(m, m, m), m, delta=4 * np.finfo(float).eps * m)

    def test_exact_over_the_whole_double_range(self):
        # MRM is homogeneous of degree 1: scaled masses give the scaled MRM, from the
        # smallest normal double to the largest (before: inf at 1e300, 0.0 at 1e-300)
        for m in (1e300, 1e-300, 1.7e308, 2.3e-308, 5e-324):
            with self.subTest(m=m):
                self.assertAlmostEqual(mrms.mrm_from_masses(m, m, m), m, delta=4 * np.finfo(float).eps * m)
        base = mrms.mrm_from_masses(1.0, 2.0, 3.0)
        for s in (1e300, 1e-300, 2.0**1000, 2.0**-1000):
            with self.subTest(s=s):
                self.assertAlmostEqual(mrms.mrm_from_masses(s, 2 * s, 3 * s) / s, base, delta=8 * np.finfo(float).eps * base)
        # masses 1e150 apart: finite, positive, between the smallest and the largest
        v = mrms.mrm_from_masses(1e150, 1e-150, 1.0)
        self.assertTrue(1e-150 < v < 1e150 and math.isfinite(v), v)
        # a ratio beyond the double range is refused, not answered 0 or nan
        for masses in ((1e300, 1e-300, 1.0), (1e-300, 1e-300, 1e300)):
            with self.subTest(masses=masses):
                with self.assertRaisesRegex(ValueError, "beyond the double range"):
                    mrms.mrm_from_masses(*masses)

    def test_against_quadrature_over_the_sphere(self):
        # mean of m_u = 1 / sum(u_i^2 / m_i) over the unit sphere: Gauss-Legendre in cos(theta)
        # times the trapezoid rule in phi (spectrally accurate for this smooth periodic
        # integrand: 200 x 400 nodes resolve mass ratios up to 1e2 to ~1e-13)
        x, w = np.polynomial.legendre.leggauss(200)
        phi = np.linspace(0, 2 * np.pi, 400, endpoint=False)
        ct, P = np.meshgrid(x, phi, indexing="ij")
        st = np.sqrt(1 - ct**2)
        u = np.stack([st * np.cos(P), st * np.sin(P), ct])
        for masses in ((1.0, 2.0, 3.0), (0.946, 1.0, 6.468), (0.5, 5.0, 50.0)):
            m = np.array(masses)[:, None, None]
            mu = 1.0 / (u**2 / m).sum(axis=0)
            mean = (w[:, None] * mu).sum() * (2 * np.pi / 400) / (4 * np.pi)
            self.assertAlmostEqual(mrms.mrm_from_masses(*masses), mean, delta=1e-11 * mean)
            self.assertEqual(mrms.mrm_from_masses(*masses), mrms.mrm_from_masses(*masses[::-1]))


class RobotDescription(unittest.TestCase):
    def test_dof_and_limits_from_the_urdf(self):
        robot = mrms.Robot.from_urdf()
        self.assertEqual(robot.dof, 7)
        # the URDF read by a second parser (ElementTree): the revolute joints' limits in order
        root = ET.parse(os.path.join(SOURCE_DIR, "models/panda/panda.urdf")).getroot()
        limits = [
            (float(j.find("limit").get("lower")), float(j.find("limit").get("upper")))
            for j in root.iter("joint")
            if j.get("type") == "revolute"
        ]
        self.assertEqual(robot.joint_limits.shape, (7, 2))
        np.testing.assert_array_equal(robot.joint_limits, np.array(limits))
        self.assertEqual(robot.joint_names[0].endswith("joint1"), True)

    def test_help_has_units(self):
        for f in (mrms.Robot.metrics, mrms.Robot.metrics_batch, mrms.Robot.reflected_mass, mrms.Robot.mrm_gradient,
                  mrms.Robot.from_urdf, mrms.mrm_from_masses, mrms.transient_speed_limit, mrms.replay,
                  mrms.iso15066.regions, mrms.postures, mrms.Robot.self_motion):
            with self.subTest(f=f.__name__):
                self.assertRegex(f.__doc__, r"\[(kg|rad|m/s|N|m)[^\]]*\]|\[s\]|rad")


class RobotOptionsOfAnotherRobot(unittest.TestCase):
    """lock=, drop_subtree=, the per-joint armature and no Panda default, against `mrm --json`
    on the same MJCF file (tests/data/robots/two_link_arm.xml)."""

    ARM = os.path.join(SOURCE_DIR, "tests/data/robots/two_link_arm.xml")

    def test_a_locked_joint_is_held_and_q_gives_the_others(self):
        robot = mrms.Robot.from_mjcf(self.ARM, lock={"j1": 0.5}, armature=0.05)
        self.assertEqual(robot.dof, 1)
        self.assertEqual(robot.joint_names, ["j2"])
        self.assertEqual(robot.locked_joints, {"j1": 0.5})
        self.assertEqual(robot.file_kind, "mjcf")
        np.testing.assert_allclose(robot.armature, [0.1 + 0.05], rtol=0, atol=0)  # the file's 0.1 plus the option
        self.assertTrue(any("added to the file's own armature" in w for w in robot.warnings))
        m = robot.metrics(np.array([0.2]), point="tip")
        j = mrm_json("--robot", self.ARM, "--lock", "j1=0.5", "--armature", "0.05", "--point", "tip", "--q=0.2")
        MetricsAgainstMrmTool.assert_same_as_tool(self, m, j)
        full = mrms.Robot.from_mjcf(self.ARM).metrics(np.array([0.5, 0.2]), point="tip")
        np.testing.assert_allclose(m.position_m, full.position_m, atol=1e-15)

    def test_no_panda_default_reaches_another_robot(self):
        robot = mrms.Robot.from_mjcf(self.ARM)
        with self.assertRaisesRegex(ValueError, r"is not the shipped Panda.*\(flange=LINK\)"):
            robot.metrics(np.array([0.3, 0.2]), point="tcp")
        with self.assertRaisesRegex(ValueError, r"needs the TCP offset.*tcp_offset=\(x, y, z\)"):
            mrms.Robot.from_mjcf(self.ARM, flange="l2").metrics(np.array([0.3, 0.2]), point="tcp")
        with self.assertRaisesRegex(ValueError, r"hand=False drops the Franka Hand.*\(drop_subtree=\[BODY\]\)"):
            mrms.Robot.from_mjcf(self.ARM, hand=False)
        dropped = mrms.Robot.from_mjcf(self.ARM, drop_subtree=["hand"])
        self.assertEqual(dropped.dropped_subtrees, ["hand"])
        with self.assertRaisesRegex(ValueError, "locked joint 'j9'"):
            mrms.Robot.from_mjcf(self.ARM, lock={"j9": 0.0})


if __name__ == "__main__":
    unittest.main()
