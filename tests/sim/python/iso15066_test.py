"""mrms.iso15066 and mrms.transient_speed_limit against `mrm --region KEY --json` and the
formula v_max = F_max / sqrt(mu k)."""

import math
import unittest

import mrms
from tool_output import mrm_json


class Regions(unittest.TestCase):
    def test_every_region_as_the_tool_prints_it(self):
        regions = mrms.iso15066.regions()
        self.assertEqual(len(regions), 12)
        for r in regions:
            with self.subTest(region=r.key):
                j = mrm_json("--posture", "q_min", "--region", r.key)
                t = j["region"]
                self.assertEqual((r.key, r.name), (t["key"], t["name"]))
                self.assertEqual(r.k_N_per_m, t["k_N_per_m"])
                self.assertEqual(r.m_kg, t["m_kg"])
                self.assertEqual(r.f_transient_N, t["f_transient_N"])
                self.assertEqual(r.f_transient_N, 2 * r.f_quasistatic_N)
                self.assertEqual(r.transient_permitted, t["transient_permitted"])
                # the tool's limit is the one for the MRM at the posture
                v = mrms.transient_speed_limit(r.key, j["mrm_kg"])
                self.assertEqual(v, t["transient_speed_limit_mps"])
                self.assertEqual(v, mrms.transient_speed_limit(r, j["mrm_kg"]))

    def test_formula(self):
        chest = mrms.iso15066.region("chest")
        for m_robot in (0.5, 1.689, 20.0):
            mu = 1.0 / (1.0 / chest.m_kg + 1.0 / m_robot)
            expected = chest.f_transient_N / math.sqrt(mu * chest.k_N_per_m)
            self.assertAlmostEqual(mrms.transient_speed_limit("chest", m_robot), expected, delta=4e-16 * 4 * expected)
        # an unbounded robot mass leaves the human's mass alone in mu
        self.assertAlmostEqual(mrms.transient_speed_limit("chest", math.inf),
                               chest.f_transient_N / math.sqrt(chest.m_kg * chest.k_N_per_m), delta=1e-15)

    def test_no_transient_contact_on_the_head(self):
        not_permitted = [r.key for r in mrms.iso15066.regions() if not r.transient_permitted]
        self.assertEqual(len(not_permitted), 2)  # skull/forehead and face
        for key in not_permitted:
            self.assertIsNone(mrms.transient_speed_limit(key, 1.0))


if __name__ == "__main__":
    unittest.main()
