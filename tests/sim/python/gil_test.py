"""metrics_batch releases the GIL: a Python thread makes progress while it runs.

Measured as progress of a pure-Python counting thread during the call, compared with the
same work done with the GIL held (mrms._core._testing.metrics_batch_holding_gil): with the
GIL held the counter can only advance in the few switch intervals (5 ms) around the call,
with it released it runs for the whole call. The ratio is used, not a time: on a loaded
machine both counts shrink together. A trial is repeated (up to 3) only if the counter got
too little CPU to tell, never to pick a favourable ratio."""

import threading
import time
import unittest

import mrms
from tool_output import random_postures


class Counter(threading.Thread):
    def __init__(self):
        super().__init__(daemon=True)
        self.count = 0
        self.stop = False

    def run(self):
        while not self.stop:
            self.count += 1


class GilReleased(unittest.TestCase):
    def progress_during(self, call):
        c = Counter()
        c.start()
        time.sleep(0.05)  # the counter is running
        before = c.count
        call()
        after = c.count
        c.stop = True
        c.join()
        return after - before

    def test_python_thread_runs_during_the_batch(self):
        robot = mrms.Robot.from_urdf()
        Q = random_postures(robot, 200000, seed=3)
        for trial in range(3):
            released = self.progress_during(lambda: robot.metrics_batch(Q, threads=1))
            held = self.progress_during(lambda: mrms._core._testing.metrics_batch_holding_gil(robot, Q))
            if released > 10000:
                break
        self.assertGreater(released, 10 * max(held, 1000), f"released {released}, held {held}")


if __name__ == "__main__":
    unittest.main()
