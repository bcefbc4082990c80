"""Reading a study's run folders: cases.json, each case's summary.json, scenario.yaml and CSVs.

A failed case may have partial CSVs (a half-written last line) or none; readers return what
can be read and None where nothing can.
"""
import csv
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

# Flight CSVs hold one row per step (250 000 rows for 20 s at 8e-5 s); figures get at most
# this many rows per case, analyses use every row before thinning.
PLOT_ROWS = 8000


class Table:
    """The columns of one CSV file: numeric columns as float arrays, others as object arrays."""

    def __init__(self, columns):
        self.columns = columns

    def __contains__(self, name):
        return name in self.columns

    def __getitem__(self, name):
        return self.columns[name]

    def __len__(self):
        return len(next(iter(self.columns.values()))) if self.columns else 0

    def names(self):
        return list(self.columns)

    def rows(self, mask):
        return Table({k: v[mask] for k, v in self.columns.items()})

    def thinned(self, max_rows=PLOT_ROWS):
        n = len(self)
        if n <= max_rows:
            return self
        keep = np.unique(np.append(np.arange(0, n, math.ceil(n / max_rows)), n - 1))
        return self.rows(keep)


def _is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def read_csv(path):
    """The CSV at path as a Table, or None when it is missing or has no data row.

    Rows with the wrong number of fields are skipped, and a last line without its newline
    (the writer stopped mid-line: a failed run) is dropped. Columns whose first value is not a
    number (control.csv's phase) stay text.
    """
    path = Path(path)
    if not path.is_file():
        return None
    lines = path.read_text(errors="replace").split("\n")
    lines.pop()  # '' after the final newline, or an incomplete last line
    if len(lines) < 2:
        return None
    header = lines[0].split(",")
    body = [line for line in lines[1:] if line.count(",") == len(header) - 1]
    if not body:
        return None
    first = body[0].split(",")
    text = [i for i, v in enumerate(first) if not _is_number(v)]
    numeric = [i for i in range(len(header)) if i not in text]
    columns = {}
    try:
        # numpy's C parser: ten times faster and far smaller than csv.reader on 250 000-row flights
        values = np.loadtxt(body, delimiter=",", usecols=numeric, ndmin=2, dtype=float) if numeric else None
    except ValueError:
        return _read_rows_slowly(header, body)
    for k, i in enumerate(numeric):
        columns[header[i]] = values[:, k]
    for i in text:
        columns[header[i]] = np.array([line.split(",", i + 1)[i] for line in body], dtype=object)
    return Table({name: columns[name] for name in header})


def _read_rows_slowly(header, body):
    """Column by column, for files where a numeric column holds text somewhere."""
    columns = {}
    for name, values in zip(header, zip(*csv.reader(body))):
        try:
            columns[name] = np.array(values, dtype=float)
        except ValueError:
            columns[name] = np.array(values, dtype=object)
    return Table(columns)


def read_yaml(path):
    path = Path(path)
    if not path.is_file():
        return {}
    try:
        return yaml.safe_load(path.read_text()) or {}
    except yaml.YAMLError:
        return {}


def read_json(path):
    path = Path(path)
    if not path.is_file():
        return {}
    try:
        return json.loads(path.read_text())
    except json.JSONDecodeError:
        return {}


@dataclass
class Case:
    name: str
    status: str           # completed | failed | not_run
    outcome: str          # "completed", "failed: <cause>" or "not run"
    sim_s: float = math.nan
    wall_s: float = math.nan
    folder: Path = None
    scenario: dict = field(default_factory=dict)
    trajectory: Table = None
    control: Table = None
    loads: Table = None
    airframe: Table = None  # airframe_loads.csv: each airframe part's force and moment (body axes)

    @property
    def flown(self):
        return self.status == "completed"

    def cause(self):
        """Why this case gives no verdict: 'not flown' or 'case failed: <cause>'."""
        if self.status == "not_run":
            return "not flown"
        if self.status == "failed":
            cause = self.outcome.split(":", 1)[1].strip() if ":" in self.outcome else self.outcome
            return f"case failed: {cause or 'unknown cause'}"
        return "" if self.flown else f"case {self.status}: {self.outcome}"

    def load(self):
        if self.folder is None:
            return
        self.trajectory = read_csv(self.folder / "trajectory.csv")
        self.control = read_csv(self.folder / "control.csv")
        self.loads = read_csv(self.folder / "rotor_loads.csv")
        self.airframe = read_csv(self.folder / "airframe_loads.csv")

    def release_s(self):
        """Time of the first control.csv row after the leading captive_trim phases (0 without any)."""
        captive = []
        for p in self.phases():
            if p.get("kind") != "captive_trim":
                break
            captive.append(p.get("name"))
        c = self.control
        if not captive or c is None or "phase" not in c:
            return 0.0
        after = np.nonzero(~np.isin(c["phase"].astype(str), captive))[0]
        return float(c["time_s"][after[0]]) if len(after) else math.inf

    def shift_time(self, origin_s):
        """Measure every table's time_s from origin_s (rows before it get negative times)."""
        for table in (self.trajectory, self.control, self.loads, self.airframe):
            if table is not None and "time_s" in table and math.isfinite(origin_s):
                table.columns["time_s"] = table["time_s"] - origin_s

    def thin(self):
        for name in ("trajectory", "control", "loads", "airframe"):
            table = getattr(self, name)
            if table is not None:
                setattr(self, name, table.thinned())

    def phases(self):
        return (self.scenario.get("mission") or {}).get("phases") or []

    def phase_start_s(self, phase_name):
        """Time of the first control.csv row in the named phase, or None."""
        c = self.control
        if c is None or "phase" not in c or phase_name is None:
            return None
        hits = np.nonzero(c["phase"].astype(str) == phase_name)[0]
        return float(c["time_s"][hits[0]]) if len(hits) else None

    def phase_end_s(self, phase_name):
        """Time of the first row after the named phase, or None while it never ended."""
        c = self.control
        if c is None or "phase" not in c:
            return None
        inside = np.nonzero(c["phase"].astype(str) == phase_name)[0]
        if not len(inside) or inside[-1] + 1 >= len(c):
            return None
        return float(c["time_s"][inside[-1] + 1])

    def phase_named(self, kind=None, stops=False):
        """Name of the first mission phase of this kind (or the first stopping rotors)."""
        for p in self.phases():
            if (kind and p.get("kind") == kind) or (stops and p.get("stop_rotors")):
                return p.get("name")
        return None


def _case_from_folder(name, folder):
    summary = read_json(folder / "summary.json")
    outcome = str(summary.get("outcome", "failed: no summary.json"))
    return Case(name=name, status="completed" if outcome == "completed" else "failed", outcome=outcome,
                sim_s=float(summary.get("sim_s", math.nan)), wall_s=float(summary.get("wall_s", math.nan)),
                folder=folder, scenario=read_yaml(folder / "scenario.yaml"))


def load_cases(runs_dir, expected, optional_prefix=None):
    """The study's cases: those in cases.json (or the subfolders), then expected ones not there.

    Cases named in cases.json keep its status, outcome and wall time; sim_s comes from the
    case's summary.json. Expected cases without a folder or entry are 'not_run'.
    """
    runs_dir = Path(runs_dir)
    listed = read_json(runs_dir / "cases.json").get("cases")
    cases = []
    if listed is not None:
        for entry in listed:
            name = entry["name"]
            folder = runs_dir / name
            case = _case_from_folder(name, folder) if folder.is_dir() else Case(name, "not_run", "not run")
            case.status = entry.get("status", case.status)
            case.outcome = entry.get("outcome", case.outcome)
            if case.status == "not_run":
                case.outcome, case.wall_s = "not run", math.nan
            elif entry.get("wall_s") is not None:
                case.wall_s = float(entry["wall_s"])
            cases.append(case)
    else:
        for folder in sorted(p for p in runs_dir.iterdir() if (p / "summary.json").is_file()):
            if folder.name in expected or (optional_prefix and folder.name.startswith(optional_prefix)):
                cases.append(_case_from_folder(folder.name, folder))
    known = {c.name for c in cases}
    cases += [Case(name, "not_run", "not run") for name in expected if name not in known]
    order = {name: i for i, name in enumerate(expected)}
    return sorted(cases, key=lambda c: (order.get(c.name, len(order)), c.name))


def mean_in(t, values, t0, t1):
    """Mean of values over t0 <= t <= t1 (NaN where no sample lies in it)."""
    mask = (t >= t0) & (t <= t1) & np.isfinite(values)
    return float(np.mean(values[mask])) if mask.any() else math.nan


def rpm_columns(control):
    """{rotor: column} of the commanded rotor speeds in control.csv ('<ROTOR>.rpm')."""
    if control is None:
        return {}
    return {n[:-len(".rpm")]: n for n in control.names() if n.endswith(".rpm")}


def thrust_columns(loads):
    """{rotor: column} of each rotor's thrust along its axis in rotor_loads.csv."""
    if loads is None:
        return {}
    return {n[:-len("_thrust_n")]: n for n in loads.names() if n.endswith("_thrust_n")}


def total_thrust(loads):
    cols = thrust_columns(loads)
    return sum(loads[c] for c in cols.values()) if cols else None


def inflow_columns(loads):
    """{rotor: column} of each rotor's inflow through its disk in rotor_loads.csv, for the rotors
    that have one (resolved rotors write nan there)."""
    if loads is None:
        return {}
    return {n[:-len("_inflow_m_s")]: n for n in loads.names()
            if n.endswith("_inflow_m_s") and np.isfinite(loads[n]).any()}


def mean_inflow(loads):
    """Mean over the rotors of their inflow (inflow_columns), or None where no rotor has one."""
    cols = inflow_columns(loads)
    return sum(loads[c] for c in cols.values()) / len(cols) if cols else None
