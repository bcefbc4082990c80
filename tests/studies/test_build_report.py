"""Tests of studies/report/build_report.py on synthetic run folders.

  /usr/bin/python3 -m unittest discover -s tests/studies

Each study's report is built once from synthetic runs (synthetic_runs.py); the tests check
that every figure and table is written, that table values equal values recomputed here
straight from the CSVs, that failed and missing cases are reported with their cause, and
that index.html references only files that exist.
"""
import csv
import math
import re
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

import synthetic_runs as synthetic

ROOT = Path(__file__).resolve().parents[2]
BUILDER = ROOT / "studies" / "report" / "build_report.py"
SCREENSHOT = Path(__file__).resolve().parent / "screenshot_report.sh"
CHROMIUM = "/usr/bin/chromium"

FIGURES = {
    "000": ["fig9_pitch.png", "fig8_trajectory.png", "thrust.png", "inflow.png", "descent_rate.png"],
    "001": ["fig_rpm_attitude_001_flu_stop.png", "fig_rpm_attitude_001_flu_fll_stop_limited.png",
            "fig_rpm_attitude_001_flu_fll_stop_unlimited.png", "fig10_yz_path.png", "altitude.png",
            "fig14_lift_vs_rpm.png"],
    "003": ["fig8_forward_speed.png", "fig10_fx.png", "fig11_track_accelerating.png",
            "fig13_track_constant_speed.png", "fig14_rpm_turn.png", "table4_forces_vs_wind.png"],
}
TABLES = {
    "000": ["paper_vs_flightsim", "cases", "descent"],
    "001": ["paper_vs_flightsim", "cases", "stops", "flu_stop_rpm", "captive_lift"],
    "003": ["paper_vs_flightsim", "cases", "table4_forces_accelerating", "table4_forces_constant_speed",
            "table5_wind_force_accelerating", "table5_wind_force_constant_speed", "turns"],
}


def run_builder(*args):
    return subprocess.run([sys.executable, str(BUILDER), *map(str, args)], capture_output=True, text=True,
                          timeout=300)


def read_columns(path):
    """A CSV as {column: list of float} (independent of the builder's reader)."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) if k != "phase" else r[k] for r in rows] for k in rows[0]}


def read_table(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def mean_between(t, v, t0, t1):
    picked = [x for ti, x in zip(t, v) if t0 <= ti <= t1]
    return sum(picked) / len(picked)


class ReportCase:
    """Checks shared by every study (mixed into one unittest.TestCase per study)."""
    study = None
    make_runs = None

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.runs = Path(cls.tmp.name) / "runs"
        cls.runs.mkdir()
        cls.make_runs(cls.runs)
        cls.out = Path(cls.tmp.name) / "report"
        cls.result = run_builder("--study", cls.study, "--runs", cls.runs, "--out", cls.out, "--commit", "0123abc",
                                 "--date", "2025-01-02")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def table(self, slug):
        return read_table(self.out / "tables" / f"{slug}.csv")

    def test_exit_status(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)

    def test_figures_written(self):
        for name in FIGURES[self.study]:
            path = self.out / "figures" / name
            self.assertTrue(path.is_file(), name)
            self.assertGreater(path.stat().st_size, 1000, name)
            self.assertEqual(path.read_bytes()[:8], b"\x89PNG\r\n\x1a\n", name)

    def test_tables_written(self):
        for slug in TABLES[self.study]:
            self.assertTrue((self.out / "tables" / f"{slug}.csv").is_file(), slug)
        self.assertTrue((self.out / "summary.md").is_file())

    def test_html_references_exist(self):
        page = (self.out / "index.html").read_text()
        refs = re.findall(r'(?:src|href)="([^"]+)"', page)
        self.assertTrue(refs)
        for ref in refs:
            self.assertFalse(re.match(r"[a-z]+://", ref), f"{ref} is not a relative path")
            self.assertTrue((self.out / ref).is_file(), ref)
        images = set(re.findall(r'<img src="figures/([^"]+)"', page))
        self.assertEqual(images, {p.name for p in (self.out / "figures").glob("*.png")})
        for slug in TABLES[self.study]:
            self.assertIn(f"tables/{slug}.csv", page)

    def test_comparison_table_first(self):
        page = (self.out / "index.html").read_text()
        self.assertLess(page.index("Paper vs flightsim"), page.index("<h2>Cases"))
        self.assertLess(page.index("<h2>Cases"), page.index("<h2>Figures"))
        rows = self.table("paper_vs_flightsim")
        self.assertEqual(list(rows[0]), ["quantity", "paper", "flightsim", "deviation", "verdict"])
        for r in rows:
            self.assertRegex(r["verdict"], r"^(reproduced|differs|not flown|case failed: |no data)")
        summary = (self.out / "summary.md").read_text()
        self.assertIn("| quantity | paper | flightsim | deviation | verdict |", summary)
        self.assertIn("commit: 0123abc", summary)


class Study003(ReportCase, unittest.TestCase):
    study = "003"
    make_runs = staticmethod(synthetic.set_003)

    def test_table4_recomputed(self):
        for mode in ("accelerating", "constant_speed"):
            rows = {int(r["headwind km/h"]): r for r in self.table(f"table4_forces_{mode}")}
            for wind in (0, 60):
                folder = self.runs / f"003_{mode}_turn_headwind_{wind:02d}kmh"
                c = read_columns(folder / "control.csv")
                loads = read_columns(folder / "rotor_loads.csv")
                self.assertEqual(c["time_s"], loads["time_s"])  # same steps: no interpolation needed
                # The window counts from the start of forward flight (the paper's t = 0), after the spin-up.
                t0 = c["time_s"][next(i for i, p in enumerate(c["phase"]) if p == "forward")]
                self.assertAlmostEqual(t0, synthetic.SPIN_UP_003_S, delta=1e-9)
                fx = mean_between(c["time_s"], c["fx_n"], t0 + 4.0, t0 + 8.0)
                thrust = [sum(loads[f"{r}_thrust_n"][i] for r in synthetic.OCTO) for i in range(len(c["time_s"]))]
                t_sin = mean_between(c["time_s"], [T * math.sin(math.radians(-p)) for T, p in
                                                   zip(thrust, c["pitch_deg"])], t0 + 4.0, t0 + 8.0)
                row = rows[wind]
                self.assertAlmostEqual(float(row["Fx flightsim N"]), fx, delta=1e-9 * abs(fx))
                self.assertAlmostEqual(float(row["T sin θ flightsim N"]), t_sin, delta=1e-9 * abs(t_sin))
                self.assertAlmostEqual(float(row["F flightsim N"]), t_sin - fx, delta=1e-9 * abs(t_sin))
            self.assertEqual(rows[30]["status"], "not_run")

    def test_table5_recomputed(self):
        t4 = {int(r["headwind km/h"]): r for r in self.table("table4_forces_accelerating")}
        t5 = {int(r["headwind km/h"]): r for r in self.table("table5_wind_force_accelerating")}
        expected = float(t4[60]["F flightsim N"]) - float(t4[0]["F flightsim N"])
        self.assertAlmostEqual(float(t5[60]["F_wind flightsim N"]), expected, delta=1e-9 * abs(expected))

    def test_z_travel_recomputed(self):
        rows = {int(r["headwind km/h"]): r for r in self.table("turns")}
        for mode, column in (("accelerating", "−z travel acc. m"), ("constant_speed", "−z travel const. m")):
            for wind in (0, 60):
                folder = self.runs / f"003_{mode}_turn_headwind_{wind:02d}kmh"
                c = read_columns(folder / "control.csv")
                traj = read_columns(folder / "trajectory.csv")
                turn = [i for i, p in enumerate(c["phase"]) if p == "turn"]
                start, end = turn[0], turn[-1] + 1  # the first row after the turn: yaw beyond 90°
                expected = traj["z_m"][start] - traj["z_m"][end]
                self.assertAlmostEqual(float(rows[wind][column]), expected, delta=1e-9 * abs(expected))
                self.assertGreater(expected, 0.0)
                yaw_column = "yaw at turn end " + ("acc." if mode == "accelerating" else "const.") + " deg"
                self.assertEqual(float(rows[wind][yaw_column]), traj["yaw_deg"][end])

    def test_turn_yaw_law_stated_from_the_runs(self):
        # The synthetic runs' turn phases name no turn_yaw: the scenario's default, held.
        self.assertIn("Turn yaw target: held at the turn phase&#x27;s attitude yaw (the paper&#x27;s law",
                      (self.out / "index.html").read_text())

    def test_not_run_cases_listed(self):
        cases = {r["case"]: r for r in self.table("cases")}
        self.assertEqual(len(cases), 14)
        self.assertEqual(cases["003_accelerating_turn_headwind_30kmh"]["status"], "not_run")
        verdicts = {r["quantity"]: r["verdict"] for r in self.table("paper_vs_flightsim")}
        self.assertEqual(verdicts["Fx, mean 4–8 s, headwind 30 km/h [003 Table 4]"],
                         "not flown (003_accelerating_turn_headwind_30kmh)")


@unittest.skipUnless(Path(CHROMIUM).is_file(), f"{CHROMIUM} not installed")
class Browser(unittest.TestCase):
    """screenshot_report.sh on a built report: passes, and fails once a figure is missing."""

    def test_screenshot_and_images(self):
        with tempfile.TemporaryDirectory() as tmp:
            runs, report = Path(tmp) / "runs", Path(tmp) / "report"
            runs.mkdir()
            synthetic.set_001(runs)
            self.assertEqual(run_builder("--study", "001", "--runs", runs, "--out", report).returncode, 0)
            shot = Path(tmp) / "shot.png"
            ok = subprocess.run([str(SCREENSHOT), str(report), str(shot)], capture_output=True, text=True,
                                timeout=300)
            self.assertEqual(ok.returncode, 0, ok.stderr)
            self.assertGreater(shot.stat().st_size, 10240)
            self.assertIn("images loaded", ok.stdout)
            (report / "figures" / "altitude.png").unlink()
            broken = subprocess.run([str(SCREENSHOT), str(report), str(shot)], capture_output=True, text=True,
                                    timeout=300)
            self.assertEqual(broken.returncode, 1)
            self.assertIn("figures/altitude.png", broken.stderr)


class Study001(ReportCase, unittest.TestCase):
    study = "001"
    make_runs = staticmethod(synthetic.set_001)

    def test_failed_case_reported(self):
        cases = {r["case"]: r for r in self.table("cases")}
        failed = cases["001_flu_fll_stop_limited"]
        self.assertEqual(failed["status"], "failed")
        self.assertIn(synthetic.FAILED_CAUSE, failed["outcome"])
        self.assertEqual(cases["001_flu_stop"]["status"], "completed")
        rows = [r for r in self.table("paper_vs_flightsim") if "0–4000 rpm" in r["quantity"]]
        self.assertEqual(len(rows), 1)
        self.assertTrue(rows[0]["verdict"].startswith(f"case failed: {synthetic.FAILED_CAUSE}"))
        self.assertIn(synthetic.FAILED_CAUSE, (self.out / "index.html").read_text())

    def test_partial_csv_used(self):
        # The failed run's CSVs end mid-line: the figure is still drawn from the complete rows.
        stops = {r["case"]: r for r in self.table("stops")}
        lines = (self.runs / "001_flu_fll_stop_limited" / "trajectory.csv").read_text().splitlines()
        complete = [line.split(",") for line in lines[1:-1]]  # the last line is the half-written one
        expected_min = min(float(row[3]) for row in complete if float(row[1]) >= 1.0)
        self.assertAlmostEqual(float(stops["001_flu_fll_stop_limited"]["min altitude after stop m"]), expected_min,
                               delta=1e-12)

    def test_captive_lift_recomputed(self):
        rows = {r["case"]: r for r in self.table("captive_lift")}
        for name in ("001_captive_rotor_lift_p2000", "001_captive_rotor_lift_m2000"):
            c = read_columns(self.runs / name / "control.csv")
            loads = read_columns(self.runs / name / "rotor_loads.csv")
            t = c["time_s"]
            half = t[0] + 0.5 * (t[-1] - t[0])
            rpm = mean_between(t, c["FLU.rpm"], half, t[-1])
            thrust = mean_between(loads["time_s"], loads["FLU_thrust_n"], half, t[-1])
            self.assertEqual(rows[name]["rotor"], "FLU")
            self.assertAlmostEqual(float(rows[name]["mean rpm"]), rpm, delta=1e-9 * abs(rpm))
            self.assertAlmostEqual(float(rows[name]["mean thrust N"]), thrust, delta=1e-9 * abs(thrust))

    def test_flu_stop_verdicts(self):
        verdicts = {r["quantity"].split(" (judged by")[0]: r["verdict"] for r in self.table("paper_vs_flightsim")}
        self.assertEqual(verdicts["FLU stop: pitch tilt, max |pitch| after the stop [001 §4.1, Fig. 8]"], "reproduced")
        self.assertEqual(verdicts["FLU-FLL stop, no limit: recovers [001 §4.3, Fig. 12]"], "reproduced")
        self.assertEqual(verdicts["reverse rotation gives negative lift [001 §4.3, Fig. 14]"], "reproduced")


class Study000(ReportCase, unittest.TestCase):
    """No cases.json: the builder finds the cases from their folders' summary.json."""
    study = "000"
    make_runs = staticmethod(synthetic.set_000)

    def test_descent_rate_recomputed(self):
        rows = {r["case"]: r for r in self.table("descent")}
        for name in ("000_descent_002", "000_descent_004"):
            traj = read_columns(self.runs / name / "trajectory.csv")
            t = traj["time_s"]
            release = 5.0
            settled = release + 0.5 * (t[-1] - release)
            expected = mean_between(t, [-v for v in traj["vy_m_s"]], settled, t[-1])
            self.assertAlmostEqual(float(rows[name]["mean −vy, last half of descent m/s"]), expected,
                                   delta=1e-9 * expected)
            self.assertEqual(rows[name]["status"], "completed")
            # Downwash: the rotors' mean inflow over the last half against the last second before release.
            loads = read_columns(self.runs / name / "rotor_loads.csv")
            inflow = [(a + b) / 2 for a, b in zip(loads["left_inflow_m_s"], loads["right_inflow_m_s"])]
            hover = mean_between(loads["time_s"], inflow, release - 1.0, release)
            late = mean_between(loads["time_s"], inflow, settled, t[-1])
            self.assertAlmostEqual(float(rows[name]["downwash ratio"]), late / hover, delta=1e-9)
        verdicts = {r["quantity"][:24]: r["verdict"] for r in self.table("paper_vs_flightsim")}
        self.assertTrue(verdicts["0.02 c∞: downwash kept ["].startswith("reproduced"))
        self.assertTrue(verdicts["0.04 c∞: downwash gone ("].startswith("differs"))

    def test_drift_noted_from_the_trajectories(self):
        # The synthetic descents stay level: the note gives the horizontal speed at their end.
        page = (self.out / "index.html").read_text()
        self.assertIn("Horizontal drift in the descent", page)
        for name in ("000_descent_002", "000_descent_004"):
            traj = read_columns(self.runs / name / "trajectory.csv")
            speed = math.hypot(traj["vx_m_s"][-1], traj["vz_m_s"][-1])
            self.assertIn(f"{name}: horizontal speed {speed:.1f} m/s at t* ", page)

    def test_airframe_parts_noted_before_release(self):
        # The wing's forward force over the last second before release (4 <= t < 5 s), from
        # airframe_loads.csv, largest part first, and the whole airframe's.
        page = (self.out / "index.html").read_text()
        a = read_columns(self.runs / "000_descent_002" / "airframe_loads.csv")
        window = [i for i, t in enumerate(a["time_s"]) if 4.0 <= t < 5.0]
        wing_fx = sum(a["wing_fx_body_n"][i] for i in window) / len(window)
        self.assertIn(f"000_descent_002: wing {wing_fx / 1e3:+.1f} kN along x, -28.0 kN along y, fuselage +0.2 kN "
                      f"along x, -0.3 kN along y; the whole airframe {(wing_fx + 200.0) / 1e3:+.1f} kN along x, "
                      "-28.3 kN along y", page)


class CommandLine(unittest.TestCase):
    def test_missing_runs_dir(self):
        with tempfile.TemporaryDirectory() as tmp:
            result = run_builder("--study", "003", "--runs", Path(tmp) / "nowhere", "--out", Path(tmp) / "r")
        self.assertEqual(result.returncode, 2)
        self.assertIn("nowhere", result.stderr)

    def test_unknown_study(self):
        with tempfile.TemporaryDirectory() as tmp:
            result = run_builder("--study", "002", "--runs", tmp, "--out", Path(tmp) / "r")
        self.assertEqual(result.returncode, 2)
        self.assertIn("'002'", result.stderr)

    def test_empty_runs_dir(self):
        # Nothing flown yet: every case is 'not_run' and the report is still written.
        with tempfile.TemporaryDirectory() as tmp:
            result = run_builder("--study", "001", "--runs", tmp, "--out", Path(tmp) / "r")
            self.assertEqual(result.returncode, 0, result.stderr)
            rows = read_table(Path(tmp) / "r" / "tables" / "cases.csv")
            self.assertEqual({r["status"] for r in rows}, {"not_run"})
            self.assertTrue((Path(tmp) / "r" / "index.html").is_file())


if __name__ == "__main__":
    unittest.main()
