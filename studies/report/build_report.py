#!/usr/bin/python3
"""Build the report of one reference study from its run folders.

  /usr/bin/python3 studies/report/build_report.py --study 000|001|003 --runs RUNS_DIR --out REPORT_DIR
                                                  [--commit SHA] [--date YYYY-MM-DD]

RUNS_DIR holds one flightsim run folder per case (named by the case) and, from the study
runner, cases.json. REPORT_DIR receives index.html, summary.md, figures/*.png and
tables/*.csv. Exit status: 0 written, 2 bad arguments (unknown study, no RUNS_DIR).
"""
import argparse
import datetime
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import analysis_000  # noqa: E402  (after the path set-up above)
import analysis_001  # noqa: E402
import analysis_003  # noqa: E402
import figures_000  # noqa: E402
import figures_001  # noqa: E402
import figures_003  # noqa: E402
import html_page  # noqa: E402
import paper_values as pv  # noqa: E402
from content import StudyReport  # noqa: E402
from runs import load_cases  # noqa: E402

STUDIES = {
    "000": ("Study 000 — tiltrotor descent at 0.02 and 0.04 c∞", pv.PAPER_000, pv.CASES_000, None,
            analysis_000, figures_000),
    "001": ("Study 001 — octorotor sudden rotor stop", pv.PAPER_001, pv.CASES_001, pv.CAPTIVE_LIFT_PREFIX,
            analysis_001, figures_001),
    "003": ("Study 003 — octorotor forward flight and turns in headwind", pv.PAPER_003, pv.CASES_003, None,
            analysis_003, figures_003),
}

# The octorotor cases start with a captive spin-up the papers do not have: their t = 0 is the
# release. 000's captive trim is the paper's own procedure (§3.2), so its time runs from the start.
RELEASE_IS_TIME_ZERO = {"001", "003"}

NOTES = {
    "000": "t* = t·c∞/L with t from the start of the run (the paper's t = 0 is the start of the computation, "
           "before spin-up and release). The paper gives no pitch magnitudes in its text (Fig. 9 is not in the "
           "extracted paper), so its outcomes are judged qualitatively.",
    "001": "t = 0 at the release from the captive spin-up and trim (flightsim's start of a developed hover; "
           "001 starts from hovering rotors). Altitude is y (up); the hover target is 0.5 m (001 §3.3). Rotor "
           "speeds are the commanded speeds of control.csv.",
    "003": "t = 0 at the release from the captive spin-up and trim, where the forward flight starts (003's "
           "t = 0). Table 4 and 5 rows compare the accelerating runs (their forward flight is the same as the "
           "constant-speed runs' until the turn); both modes are tabulated. T = sum of the rotor thrusts of "
           "rotor_loads.csv (eq. 7's A n² where that file is absent), θ = −pitch_deg, Fx = control.csv fx_n.",
}


def build(study, runs_dir, out_dir, meta):
    title, paper, expected, optional, analysis, figures = STUDIES[study]
    cases = load_cases(runs_dir, expected, optional)
    metrics = {}
    for case in cases:
        case.load()
        if study in RELEASE_IS_TIME_ZERO:
            case.shift_time(case.release_s())
        metrics[case.name] = analysis.measure(case)
        case.thin()  # figures need no more than a few thousand rows per case
    (out_dir / "figures").mkdir(parents=True, exist_ok=True)
    (out_dir / "tables").mkdir(parents=True, exist_ok=True)
    report = StudyReport(study, title, paper, rows=analysis.rows(cases, metrics),
                         tables=analysis.tables(cases, metrics),
                         notes=[NOTES[study]] + analysis.notes(cases))
    report.figures = figures.draw(cases, metrics, out_dir / "figures")
    html_page.write(report, cases, out_dir, meta)
    return report


def main(argv=None):
    parser = argparse.ArgumentParser(description="Build a reference study's report from its run folders.")
    parser.add_argument("--study", required=True, help="000, 001 or 003")
    parser.add_argument("--runs", required=True, type=Path, help="folder with one run folder per case")
    parser.add_argument("--out", required=True, type=Path, help="report folder to write")
    parser.add_argument("--commit", default="", help="flightsim commit the runs were made with")
    parser.add_argument("--date", default=datetime.date.today().isoformat(), help="YYYY-MM-DD")
    args = parser.parse_args(argv)
    if args.study not in STUDIES:
        print(f"build_report: unknown study '{args.study}' (known: {', '.join(STUDIES)})", file=sys.stderr)
        return 2
    if not args.runs.is_dir():
        print(f"build_report: runs folder '{args.runs}' does not exist", file=sys.stderr)
        return 2
    meta = {"commit": args.commit, "date": args.date, "runs": str(args.runs)}
    report = build(args.study, args.runs, args.out, meta)
    print(f"build_report: study {args.study}: {len(report.rows)} comparisons, {len(report.figures)} figures "
          f"-> {args.out / 'index.html'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
