"""Bad input raises (ValueError with the library's message, OSError for files, TypeError
for wrong types), MuJoCo errors raise mrms.MujocoError, and the interpreter survives."""

import math
import os
import tempfile
import unittest
import warnings

import numpy as np

import mrms


class BadInput(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.robot = mrms.Robot.from_urdf()
        cls.q = mrms.postures()["q_min"]

    def test_files(self):
        with self.assertRaises(FileNotFoundError):
            mrms.Robot.from_urdf("/nonexistent/arm.urdf")
        with self.assertRaises(IsADirectoryError):
            mrms.Robot.from_urdf(tempfile.gettempdir())
        with self.assertRaises(FileNotFoundError):
            mrms.replay("/nonexistent/table1.yaml")
        with self.assertRaises(FileNotFoundError):
            mrms.postures("/nonexistent/table1.yaml")
        with tempfile.NamedTemporaryFile("w", suffix=".urdf") as f:
            f.write("<robot name='x'><link name='a'></robot>")
            f.flush()
            with self.assertRaisesRegex(ValueError, os.path.basename(f.name)):
                mrms.Robot.from_urdf(f.name)

    def test_paths_with_nul_are_refused_as_open_refuses_them(self):
        # the C file functions stop at the NUL: "p.xml\0junk" would load p.xml (issue 22)
        urdf = os.path.join(os.path.dirname(__file__), "../../../models/panda/panda.urdf")
        with self.assertRaises(ValueError):
            open(urdf + "\0junk")  # Python's own rule
        for load in (mrms.Robot.from_urdf, mrms.Robot.from_mjcf, mrms.postures, mrms.replay):
            with self.subTest(load=load.__name__):
                with self.assertRaisesRegex(ValueError, "embedded null byte"):
                    load(urdf + "\0junk")

    def test_each_loader_refuses_the_other_format(self):
        urdf = os.path.join(os.path.dirname(__file__), "../../../models/panda/panda.urdf")
        with self.assertRaisesRegex(ValueError, "not an MJCF file.*Robot.from_urdf"):
            mrms.Robot.from_mjcf(urdf)
        with tempfile.NamedTemporaryFile("w", suffix=".xml") as f:
            f.write("<?xml version='1.0'?>\n<!-- a comment -->\n<mujoco><worldbody/></mujoco>")
            f.flush()
            with self.assertRaisesRegex(ValueError, "is an MJCF file.*Robot.from_mjcf"):
                mrms.Robot.from_urdf(f.name)
            # an MJCF file without joints: the MJCF route's own message, naming the file
            with self.assertRaisesRegex(ValueError, os.path.basename(f.name)):
                mrms.Robot.from_mjcf(f.name)
        with self.assertRaises(FileNotFoundError):
            mrms.Robot.from_mjcf("/nonexistent/arm.xml")
        with self.assertRaises(IsADirectoryError):
            mrms.Robot.from_mjcf(tempfile.gettempdir())
        with self.assertRaises(TypeError):
            mrms.Robot.from_mjcf()  # no default MJCF: the path is required

    def test_robot_options(self):
        with self.assertRaisesRegex(ValueError, "armature"):
            mrms.Robot.from_urdf(armature=-1.0)
        with self.assertRaisesRegex(ValueError, "armature"):
            mrms.Robot.from_urdf(armature=math.nan)
        # a robot without the flange link loads (its links are usable); its 'tcp' is not
        robot = mrms.Robot.from_urdf(flange="no_such_link")
        with self.assertRaisesRegex(ValueError, "no_such_link"):
            robot.metrics(mrms.postures()["q_min"])
        robot.metrics(mrms.postures()["q_min"], point="panda_link8")
        with self.assertRaises(ValueError):
            mrms.Robot.from_urdf(tcp_offset=(0.0, 0.0, 11.0))

    def test_postures(self):
        with self.assertRaisesRegex(ValueError, "expected 7 joint values, got 6"):
            self.robot.metrics(self.q[:6])
        with self.assertRaisesRegex(ValueError, "not a finite number"):
            self.robot.metrics(np.r_[self.q[:6], math.nan])
        with self.assertRaisesRegex(ValueError, "outside its limits .*allow_outside_limits=True"):
            self.robot.metrics(np.r_[self.q[:6], 3.0])
        self.robot.metrics(np.r_[self.q[:6], 3.0], allow_outside_limits=True)
        with self.assertRaisesRegex(ValueError, "outside \\+-100"):
            self.robot.metrics(np.r_[self.q[:6], 1e3], allow_outside_limits=True)
        with self.assertRaisesRegex(ValueError, "1-D array"):
            self.robot.metrics(self.q.reshape(1, 7))
        with self.assertRaisesRegex(ValueError, "1-D array"):
            self.robot.metrics(0.5)
        with self.assertRaises(TypeError):
            self.robot.metrics(["a"] * 7)

    def test_points_and_directions(self):
        with self.assertRaisesRegex(ValueError, "no_link"):
            self.robot.metrics(self.q, point="no_link")
        with self.assertRaises(ValueError):
            self.robot.metrics(self.q, point="panda_link7:0,0,20")
        with self.assertRaisesRegex(ValueError, "direction"):
            self.robot.reflected_mass(self.q, (0.0, 0.0, 0.0))
        with self.assertRaisesRegex(ValueError, "direction"):
            self.robot.reflected_mass(self.q, (1.0, math.inf, 0.0))
        with self.assertRaisesRegex(ValueError, "3 components"):
            self.robot.reflected_mass(self.q, (1.0, 0.0))
        with self.assertRaisesRegex(ValueError, "outside its limits"):
            self.robot.mrm_gradient(np.r_[self.q[:6], 3.0])

    def test_batch(self):
        Q = np.tile(self.q, (5, 1))
        with self.assertRaisesRegex(ValueError, r"shape \(N, 7\)"):
            self.robot.metrics_batch(Q[:, :6])
        with self.assertRaisesRegex(ValueError, r"shape \(N, 7\)"):
            self.robot.metrics_batch(self.q)
        Q[3, 2] = math.nan
        with self.assertRaisesRegex(ValueError, "Q row 3: .*not a finite number"):
            self.robot.metrics_batch(Q)
        with self.assertRaisesRegex(ValueError, "threads"):
            self.robot.metrics_batch(Q[:2], threads=-1)

    def test_scalar_functions(self):
        for masses in ((0.0, 1.0, 1.0), (1.0, -1.0, 1.0), (math.nan, 1.0, 1.0), (math.inf, 1.0, 1.0)):
            with self.subTest(masses=masses), self.assertRaises(ValueError):
                mrms.mrm_from_masses(*masses)
        with self.assertRaisesRegex(ValueError, "chest"):  # the message lists the valid keys
            mrms.transient_speed_limit("elbow", 1.0)
        with self.assertRaisesRegex(ValueError, "m_robot_kg"):
            mrms.transient_speed_limit("chest", 0.0)
        with self.assertRaisesRegex(ValueError, "m_robot_kg"):
            mrms.transient_speed_limit("chest", math.nan)
        with self.assertRaises(TypeError):
            mrms.transient_speed_limit(3, 1.0)

    def test_replay_arguments(self):
        with self.assertRaisesRegex(ValueError, "scenario"):
            mrms.replay(scenario="IX")
        with tempfile.NamedTemporaryFile("w", suffix=".yaml") as f:
            f.write("postures: {q_min: [0, 0]}\nno_such_key: 1\n")
            f.flush()
            with self.assertRaises(ValueError):
                mrms.replay(f.name)

    def test_self_motion_needs_the_panda_posture(self):
        with self.assertRaisesRegex(ValueError, "outside its limits"):
            self.robot.self_motion(np.r_[self.q[:6], 3.0])
        with self.assertRaises(ValueError):
            self.robot.self_motion(self.q, q7_samples=0)


class MujocoErrors(unittest.TestCase):
    def test_raised_not_fatal(self):
        robot = mrms.Robot.from_urdf()
        q = mrms.postures()["q_max"]
        before = robot.metrics(q).mrm_kg
        for _ in range(3):
            with self.assertRaisesRegex(mrms.MujocoError, "mujoco error: .*[Ss]tack"):
                mrms._core._testing.raise_mujoco_error()
        self.assertTrue(issubclass(mrms.MujocoError, RuntimeError))
        # the interpreter and the module carry on
        self.assertEqual(robot.metrics(q).mrm_kg, before)

    def test_warnings_become_python_warnings(self):
        with self.assertWarnsRegex(RuntimeWarning, "mujoco warning: watch out"):
            mrms._core._testing.mujoco_warning("watch out")
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            with self.assertRaisesRegex(RuntimeWarning, "mujoco warning: again"):
                mrms._core._testing.mujoco_warning("again")


if __name__ == "__main__":
    unittest.main()
