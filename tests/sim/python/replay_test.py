"""mrms.replay against `collide --scenario I`'s result files: the table and run summaries
exactly (both are the same doubles through the same JSON writer), the time series to the
9 significant digits collide's CSV prints."""

import csv
import json
import os
import subprocess
import tempfile
import unittest

import numpy as np

import mrms
from tool_output import tool


class ReplayAgainstCollide(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.out = tempfile.TemporaryDirectory()
        subprocess.run([tool("collide"), "--scenario", "I", "--out", cls.out.name, "--no-plots", "--quiet"], check=True)
        cls.r = mrms.replay(scenario="I")

    @classmethod
    def tearDownClass(cls):
        cls.out.cleanup()

    def read(self, name):
        with open(os.path.join(self.out.name, name)) as f:
            return f.read()

    def test_table(self):
        table = json.loads(self.read("table1.json"))
        self.assertEqual(self.r["table"], table)
        self.assertEqual([row["configuration"] for row in self.r["rows"]], ["q_min", "q_max"])
        self.assertEqual(self.r["ratios"], table["ratios_qmax_over_qmin"])

    def test_runs(self):
        self.assertEqual([run["row"] for run in self.r["runs"]], ["I:q_min", "I:q_max"])
        for run in self.r["runs"]:
            name = run["row"].replace(":", "_")
            with self.subTest(run=name):
                self.assertEqual(run["summary"], json.loads(self.read(f"run_{name}.json")))
                self.assert_columns(run["series"], self.read(f"run_{name}_series.csv"))
                self.assert_columns(run["sensor_300hz"], self.read(f"run_{name}_300hz.csv"))
                # the peak the table reports is the maximum of the series
                self.assertEqual(run["series"]["cover_force_N"].max(), run["summary"]["peak_force_N"])

    def assert_columns(self, arrays, text):
        rows = list(csv.reader(text.splitlines()))
        header, values = rows[0], np.array(rows[1:], dtype=float)
        self.assertEqual(sorted(arrays), sorted(header))
        for i, name in enumerate(header):
            a = arrays[name]
            self.assertEqual(a.shape, (len(values),))
            # %.9g (time: %.10g) rounds to half a unit of the 9th significant digit
            rel = 5e-10 if name == "time_s" else 5e-9
            np.testing.assert_array_less(np.abs(a - values[:, i]), rel * np.abs(a) + 1e-300, err_msg=name)


if __name__ == "__main__":
    unittest.main()
