"""Study 000's downwash rows judge each proprotor on its own (studies/report/analysis_000.py).

A mean over both disks hid one disk's collapse: a flight whose left downwash went to zero while
the aircraft tumbled still passed "kept" on the two disks' last-half mean (2026-12-25).
"""
import sys
import unittest
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "studies" / "report"))

import analysis_000  # noqa: E402
from runs import Table  # noqa: E402


def downwash(left, right, t):
    loads = Table({"time_s": t, "left_inflow_m_s": left, "right_inflow_m_s": right})
    m = {"release": 5.0, "downwash_rotors": {}}
    analysis_000.measure_rotor_downwash(m, loads, late_from=15.0)
    return m


class RotorDownwash(unittest.TestCase):
    t = np.round(np.arange(0.0, 25.0 + 1e-9, 0.02), 10)

    def test_steady_disks_keep_their_hover_fraction(self):
        m = downwash(np.full(len(self.t), 20.0), np.full(len(self.t), 10.0), self.t)
        self.assertAlmostEqual(m["downwash_rotors"]["left"][0], 1.0, delta=1e-12)
        self.assertAlmostEqual(m["downwash_lowest"], 1.0, delta=1e-12)
        self.assertAlmostEqual(m["downwash_highest"], 1.0, delta=1e-12)

    def test_one_disk_collapsing_for_two_seconds_is_not_kept(self):
        left = np.where((self.t > 18.0) & (self.t < 20.0), 0.0, 20.0)  # mean over the half still 0.8
        m = downwash(left, np.full(len(self.t), 20.0), self.t)
        self.assertAlmostEqual(m["downwash_rotors"]["left"][0], 0.8, delta=0.01)
        self.assertLess(m["downwash_lowest"], 0.01)  # the 1 s running mean reaches 0
        self.assertAlmostEqual(m["downwash_rotors"]["right"][1], 1.0, delta=1e-12)

    def test_gone_only_when_gone_from_both(self):
        late = self.t >= 15.0
        m = downwash(np.where(late, 4.0, 20.0), np.where(late, 18.0, 20.0), self.t)
        self.assertAlmostEqual(m["downwash_highest"], 0.9, delta=1e-12)  # right keeps it: not gone
        m = downwash(np.where(late, 4.0, 20.0), np.where(late, 6.0, 20.0), self.t)
        self.assertAlmostEqual(m["downwash_highest"], 0.3, delta=1e-12)


if __name__ == "__main__":
    unittest.main()
