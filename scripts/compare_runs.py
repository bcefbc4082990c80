#!/usr/bin/env python3
"""compare_runs.py [--phase NAME] RUN REF [RUN ...]: how far flights are from a reference flight, as JSON.

Reads each run folder's trajectory.csv and rotor_loads.csv (the same steps) and prints, per
run: the largest position and attitude differences over the flight, and the rotor thrust
and torque differences (largest over the rotors and steps, and the rms of the total thrust),
each relative to the reference's rms value. Used to judge an inner-solver setting against a
run with (more nearly) converged inner iterations (issue 25).

--phase NAME compares from the step at which each run's control.csv enters the mission phase
NAME instead of step by step from the start (a mission whose phases end on events, such as
the demo's captive trim, reaches them at different times), positions relative to each run's
own at that step; it adds when every phase began, the trimmed rotor speed, and the outcome
after NAME began (largest roll and pitch, lowest height) beside the reference's. Every run and
the reference are then compared over the same span after NAME began, the shortest any of them
has (a run that reaches NAME later has less flight left, and drift grows with the span), or
--window-s S if given (at most that shortest span)."""
import csv
import json
import math
import sys


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def rms(v):
    return math.sqrt(sum(x * x for x in v) / len(v))


def phases(run):
    """Mission phases in order: the index of each one's first row in control.csv, its time and trim rpm."""
    with open(f"{run}/control.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    starts = {}
    for i, row in enumerate(rows):
        starts.setdefault(row["phase"], (i, float(row["time_s"]), float(row["trim_rpm"])))
    return starts


def shifted(table, first):
    return {k: v[first:] for k, v in table.items()}


def outcome(traj, first, steps):
    return {"max_abs_roll_deg": max(abs(v) for v in traj["roll_deg"][first:first + steps]),
            "max_abs_pitch_deg": max(abs(v) for v in traj["pitch_deg"][first:first + steps]),
            "min_height_m": min(traj["y_m"][first:first + steps])}


def steps_left(run, phase):
    """Rows of trajectory.csv from the step that enters `phase` to the end."""
    with open(f"{run}/trajectory.csv", newline="") as f:
        rows = sum(1 for _ in f) - 1
    return rows - phases(run)[phase][0]


def compare(run, ref, phase=None, steps=None):
    t, r = read(f"{run}/trajectory.csv"), read(f"{ref}/trajectory.csv")
    lt, lr = read(f"{run}/rotor_loads.csv"), read(f"{ref}/rotor_loads.csv")
    extra = {}
    if phase is not None:
        st, sr = phases(run), phases(ref)
        if phase not in st or phase not in sr:
            sys.exit(f"compare_runs.py: phase '{phase}' not in {run}/control.csv or {ref}/control.csv")
        i, j = st[phase][0], sr[phase][0]
        extra = {"phase_start_s": {k: v[1] for k, v in st.items()},
                 "reference_phase_start_s": {k: v[1] for k, v in sr.items()},
                 "trim_rpm_at_phase": st[phase][2], "reference_trim_rpm_at_phase": sr[phase][2],
                 "outcome": outcome(t, i, steps), "reference_outcome": outcome(r, j, steps),
                 "compared_steps_from_phase": steps}
        t, lt, r, lr = shifted(t, i), shifted(lt, i), shifted(r, j), shifted(lr, j)
        for table in (t, r):  # positions from each run's own at the phase's start
            for k in ("x_m", "y_m", "z_m"):
                table[k] = [v - table[k][0] for v in table[k]]
    n = min(len(t["step"]), len(r["step"]), steps if steps is not None else len(t["step"]))
    pos = max(math.dist((t["x_m"][i], t["y_m"][i], t["z_m"][i]), (r["x_m"][i], r["y_m"][i], r["z_m"][i])) for i in range(n))
    att = max(max(abs(t[k][i] - r[k][i]) for k in ("roll_deg", "pitch_deg", "yaw_deg")) for i in range(n))
    n = min(n, len(lt["step"]), len(lr["step"]))
    rotors = sorted({k[: -len("_thrust_n")] for k in lr if k.endswith("_thrust_n")})
    out = {"steps": n, "max_position_diff_m": pos, "max_attitude_diff_deg": att}
    for quantity in ("thrust_n", "torque_nm"):
        keys = [f"{name}_{quantity}" for name in rotors]
        scale = rms([v for k in keys for v in lr[k][:n]])
        worst = max(abs(lt[k][i] - lr[k][i]) for k in keys for i in range(n))
        out[f"max_rotor_{quantity.split('_')[0]}_diff_rel"] = worst / scale
    total = lambda loads, i: sum(loads[f"{name}_thrust_n"][i] for name in rotors)
    out["rms_total_thrust_diff_rel"] = rms([total(lt, i) - total(lr, i) for i in range(n)]) / rms(
        [total(lr, i) for i in range(n)])
    out.update(extra)
    return out


if __name__ == "__main__":
    args = sys.argv[1:]
    phase, window_s = None, None
    while args[:1] in (["--phase"], ["--window-s"]):
        if len(args) < 2:
            sys.exit(__doc__)
        if args[0] == "--phase":
            phase = args[1]
        else:
            window_s = float(args[1])
        args = args[2:]
    if len(args) < 2 or (window_s is not None and phase is None):
        sys.exit(__doc__)
    ref = args[1]
    runs = [args[0]] + args[2:]
    steps = None
    if phase is not None:
        for run in runs + [ref]:
            if phase not in phases(run):
                sys.exit(f"compare_runs.py: phase '{phase}' not in {run}/control.csv")
        steps = min(steps_left(run, phase) for run in runs + [ref])
        if window_s is not None:
            dt = read(f"{ref}/trajectory.csv")["time_s"]
            steps = min(steps, round(window_s / (dt[1] - dt[0])) + 1)
    out = {"reference": ref, "phase": phase, "runs": {run: compare(run, ref, phase, steps) for run in runs}}
    if steps is not None:
        out["compared_steps_from_phase"] = steps
    print(json.dumps(out, indent=1))
