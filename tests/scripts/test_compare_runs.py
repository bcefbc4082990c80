# SPDX-License-Identifier: MIT
"""scripts/compare_runs.py on synthetic run folders: with --phase every run is compared with the
reference over the same span after the phase began (the shortest any of them has, or
--window-s), so a run that reaches the phase late is not judged over less drift."""
import csv
import json
import os
import subprocess
import sys
import tempfile
import unittest

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "compare_runs.py")
DT = 0.02


def write_run(folder, steps, stop_step, drift_m_s, roll_deg):
    """A hover that enters phase 'stop' at stop_step, then drifts in x at drift_m_s and rolls to
    roll_deg over the following second; thrust 10 N a rotor throughout."""
    os.makedirs(folder)
    with open(f"{folder}/trajectory.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["step", "time_s", "x_m", "y_m", "z_m", "roll_deg", "pitch_deg", "yaw_deg"])
        for s in range(steps):
            after = max(0, s - stop_step) * DT
            w.writerow([s, s * DT, drift_m_s * after, 0.5, 0.0, roll_deg * min(after, 1.0), 0.0, 0.0])
    with open(f"{folder}/rotor_loads.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["step", "time_s", "A_thrust_n", "A_torque_nm"])
        for s in range(steps):
            w.writerow([s, s * DT, 10.0, 1.0])
    with open(f"{folder}/control.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["step", "time_s", "phase", "trim_rpm"])
        for s in range(steps):
            w.writerow([s, s * DT, "hover" if s < stop_step else "stop", 2400])


class CompareRuns(unittest.TestCase):
    def run_script(self, *args):
        out = subprocess.run([sys.executable, SCRIPT, *args], check=True, capture_output=True, text=True).stdout
        return json.loads(out)

    def test_runs_are_compared_over_the_span_they_all_have(self):
        with tempfile.TemporaryDirectory() as d:
            write_run(f"{d}/ref", 500, 100, 0.0, 2.0)    # 400 steps after its stop
            write_run(f"{d}/late", 500, 350, 1.0, 4.0)   # 150 steps after its stop
            write_run(f"{d}/early", 500, 200, 1.0, 3.0)  # 300 steps
            out = self.run_script("--phase", "stop", f"{d}/early", f"{d}/ref", f"{d}/late")
            self.assertEqual(out["compared_steps_from_phase"], 150)
            for run in ("early", "late"):  # the same drift over the same 149 steps: 2.98 m
                r = out["runs"][f"{d}/{run}"]
                self.assertAlmostEqual(r["max_position_diff_m"], 149 * DT, places=9)
                self.assertEqual(r["compared_steps_from_phase"], 150)
            self.assertAlmostEqual(out["runs"][f"{d}/late"]["outcome"]["max_abs_roll_deg"], 4.0, places=9)
            self.assertAlmostEqual(out["runs"][f"{d}/late"]["max_attitude_diff_deg"], 2.0, places=9)
            # A window shorter than every span: half a second (26 rows), roll then 2 x 0.5.
            out = self.run_script("--phase", "stop", "--window-s", "0.5", f"{d}/early", f"{d}/ref")
            self.assertEqual(out["compared_steps_from_phase"], 26)
            r = out["runs"][f"{d}/early"]
            self.assertAlmostEqual(r["max_position_diff_m"], 25 * DT, places=9)
            self.assertAlmostEqual(r["outcome"]["max_abs_roll_deg"], 1.5, places=9)
            self.assertAlmostEqual(r["reference_outcome"]["max_abs_roll_deg"], 1.0, places=9)

    def test_without_a_phase_runs_are_compared_step_by_step(self):
        with tempfile.TemporaryDirectory() as d:
            write_run(f"{d}/ref", 100, 50, 0.0, 0.0)
            write_run(f"{d}/run", 100, 50, 1.0, 0.0)
            out = self.run_script(f"{d}/run", f"{d}/ref")
            self.assertAlmostEqual(out["runs"][f"{d}/run"]["max_position_diff_m"], 49 * DT, places=9)
            self.assertNotIn("compared_steps_from_phase", out)


if __name__ == "__main__":
    unittest.main()
