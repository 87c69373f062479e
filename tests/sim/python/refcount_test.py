"""No reference or memory leaks over 10^5 calls: the arguments' reference counts are
unchanged, memory traced by tracemalloc (Python objects and NumPy buffers) stays flat, and
so does the resident set (the C++ side: a leak of 100 bytes per call would add 10 MB)."""

import sys
import tracemalloc
import unittest

import numpy as np

import mrms

CALLS = 100_000


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096


class NoLeaks(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.robot = mrms.Robot.from_urdf()
        cls.q = mrms.postures()["q_min"]

    def assert_flat(self, call, calls=CALLS):
        args_refs = [sys.getrefcount(self.q), sys.getrefcount(self.robot)]
        for _ in range(1000):  # warm-up: caches, interned strings, allocator pools
            call()
        # the resident set without tracemalloc running: its own trace tables grow the
        # process's memory by tens of MB at times, which is not the module's
        rss0 = rss_bytes()
        for _ in range(calls):
            call()
        rss1 = rss_bytes()
        tracemalloc.start()
        traced0 = tracemalloc.get_traced_memory()[0]
        for _ in range(calls):
            call()
        traced1 = tracemalloc.get_traced_memory()[0]
        tracemalloc.stop()
        self.assertEqual([sys.getrefcount(self.q), sys.getrefcount(self.robot)], args_refs)
        # one object (>= 16 bytes) kept per call would be >= 1.6 MB
        self.assertLess(traced1 - traced0, 64 * 1024)
        self.assertLess(rss1 - rss0, 4 * 1024 * 1024)

    def test_metrics(self):
        def call():
            m = self.robot.metrics(self.q)
            m.principal_axes, m.principal_masses_kg, m.mrm_kg, m.status
        self.assert_flat(call)

    def test_reflected_mass_and_gradient(self):
        d = np.array([1.0, 0.0, 0.0])
        self.assert_flat(lambda: self.robot.reflected_mass(self.q, d))
        self.assert_flat(lambda: self.robot.mrm_gradient(self.q), calls=CALLS // 10)

    def test_batch(self):
        Q = np.tile(self.q, (4, 1))
        self.assert_flat(lambda: self.robot.metrics_batch(Q).principal_axes, calls=CALLS // 5)

    def test_errors(self):
        bad = self.q[:6]

        def call():
            try:
                self.robot.metrics(bad)
            except ValueError:
                pass
        self.assert_flat(call)
        self.assert_flat(lambda: mrms.mrm_from_masses(1.0, 2.0, 3.0))


if __name__ == "__main__":
    unittest.main()
