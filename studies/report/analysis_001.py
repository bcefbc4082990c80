"""Study 001: SD-03-like octorotor hovering at 0.5 m, then a sudden stop of FLU or FLU-FLL.

The stop time is the first control.csv row in the mission phase that stops rotors; attitude
and altitude (y, up) come from trajectory.csv, rotor speeds from control.csv <ROTOR>.rpm.
Captive cases (001_captive_rotor_lift_*) give Fig. 14: the mean thrust of the spinning rotor
(rotor_loads.csv <ROTOR>_thrust_n, along its axis) and its mean rpm over the run's last half.
"""
import math

import numpy as np

import paper_values as pv
from content import ReportTable
from runs import mean_in, rpm_columns
from verdicts import fmt, numeric, qualitative


def is_captive(case):
    return case.name.startswith(pv.CAPTIVE_LIFT_PREFIX)


def stop_s(case):
    return case.phase_start_s(case.phase_named(stops=True))


def stopped_rotors(case):
    for p in case.phases():
        if p.get("stop_rotors"):
            return list(p["stop_rotors"])
    return []


def measure_stop(case):
    m = {"stop": stop_s(case), "stopped": stopped_rotors(case), "crashed": None, "recovered": None}
    for key in ("min_alt", "max_roll", "max_pitch", "end_attitude", "yaw_change", "pitch_tilt"):
        m[key] = math.nan
    m["rpm_before"], m["rpm_after"], m["min_rpm"], m["first_negative"] = {}, {}, {}, {}
    traj, c = case.trajectory, case.control
    if traj is None or m["stop"] is None:
        return m
    t = traj["time_s"]
    after = t >= m["stop"]
    if not after.any():
        return m
    roll, pitch, yaw = (np.abs(traj[k][after]) for k in ("roll_deg", "pitch_deg", "yaw_deg"))
    m["min_alt"] = float(np.min(traj["y_m"][after]))
    m["max_roll"], m["max_pitch"] = float(np.max(roll)), float(np.max(pitch))
    m["pitch_tilt"] = m["max_pitch"]
    m["yaw_change"] = float(traj["yaw_deg"][after][-1] - traj["yaw_deg"][after][0])
    end = t[after] >= t[-1] - pv.SETTLE_S
    m["end_attitude"] = float(max(np.max(roll[end]), np.max(pitch[end])))
    m["crashed"] = bool(m["min_alt"] <= 0.0 or max(m["max_roll"], m["max_pitch"]) > pv.DIVERGED_ATTITUDE_DEG)
    m["recovered"] = bool(m["min_alt"] > 0.0 and m["end_attitude"] < pv.RECOVERED_ATTITUDE_DEG)
    if c is not None:
        tc = c["time_s"]
        t_end = tc[-1]
        for rotor, col in rpm_columns(c).items():
            m["rpm_before"][rotor] = mean_in(tc, c[col], m["stop"] - pv.RPM_BEFORE_STOP_S, m["stop"] - 1e-12)
            m["rpm_after"][rotor] = mean_in(tc, c[col], m["stop"] + 0.5 * (t_end - m["stop"]), t_end)
            later = tc >= m["stop"]
            m["min_rpm"][rotor] = float(np.min(c[col][later])) if later.any() else math.nan
            negative = np.nonzero(later & (c[col] < 0))[0]
            m["first_negative"][rotor] = float(tc[negative[0]] - m["stop"]) if len(negative) else math.nan
    return m


def open_loop_speeds(case):
    """{rotor: rpm} an open-loop case commands (its control writes no control.csv)."""
    law = (case.scenario.get("control") or {})
    if law.get("law") != "open_loop":
        return {}
    rotors = [r.get("name") for r in (case.scenario.get("aircraft") or {}).get("rotors") or []]
    loop = law.get("open_loop") or {}
    speeds = {r: float(loop.get("rpm", 0.0)) for r in rotors}
    speeds.update({r: float(v) for r, v in (loop.get("rpm_per_rotor") or {}).items()})
    return speeds


def measure_captive(case):
    """(rotor, mean rpm, mean thrust) of the spinning rotor over the last half of the run."""
    m = {"rotor": None, "rpm": math.nan, "thrust": math.nan}
    c, loads = case.control, case.loads
    rpm = rpm_columns(c)
    if rpm:
        tc = c["time_s"]
        half = tc >= tc[0] + 0.5 * (tc[-1] - tc[0])
        rotor = max(rpm, key=lambda r: abs(np.mean(c[rpm[r]][half])))
        m["rotor"], m["rpm"] = rotor, float(np.mean(c[rpm[rotor]][half]))
    elif speeds := open_loop_speeds(case):
        rotor = max(speeds, key=lambda r: abs(speeds[r]))
        m["rotor"], m["rpm"] = rotor, speeds[rotor]
    else:
        return m
    col = f"{rotor}_thrust_n"
    if loads is not None and col in loads:
        tl = loads["time_s"]
        m["thrust"] = mean_in(tl, loads[col], tl[0] + 0.5 * (tl[-1] - tl[0]), tl[-1])
    return m


def measure(case):
    return measure_captive(case) if is_captive(case) else measure_stop(case)


def _judged(m):
    if m["crashed"]:
        return "crashed"
    if m["recovered"]:
        return "recovered"
    return "neither" if m["crashed"] is not None else "–"


def tables(cases, metrics):
    stops = [c for c in cases if not is_captive(c)]
    rows = []
    for c in stops:
        m = metrics[c.name]
        rows.append([c.name, "-".join(m["stopped"]) or "–", m["stop"], m["min_alt"], m["max_roll"],
                     m["max_pitch"], m["end_attitude"], m["yaw_change"]]
                    + [m["min_rpm"].get(r) for r in pv.REVERSING_PAIR] + [_judged(m), c.status])
    out = [ReportTable(
        "stops", "Rotor stops — altitude, attitude and the diagonal pair's speed after the stop",
        ["case", "stopped", "stop at s", "min altitude after stop m", "max |roll| deg", "max |pitch| deg",
         "max |roll|,|pitch| last 0.5 s deg", "yaw change deg"]
        + [f"min rpm {r} after stop" for r in pv.REVERSING_PAIR] + ["judged", "status"], rows,
        f"Judged 'crashed' when the altitude y reaches 0 m or |roll| or |pitch| exceeds {pv.DIVERGED_ATTITUDE_DEG:g}° "
        f"after the stop; 'recovered' when y > 0 m throughout and |roll|, |pitch| < {pv.RECOVERED_ATTITUDE_DEG:g}° "
        f"over the last {pv.SETTLE_S:g} s.")]
    flu = next((c for c in stops if c.name == "001_flu_stop"), None)
    if flu is not None and metrics[flu.name]["rpm_before"]:
        m = metrics[flu.name]
        rows = [[r, m["rpm_before"][r], m["rpm_after"][r],
                 m["rpm_after"][r] - m["rpm_before"][r],
                 {1: "increase", -1: "decrease"}.get(pv.FLU_STOP_RPM_CHANGES.get(r), "–")] for r in m["rpm_before"]]
        out.append(ReportTable(
            "flu_stop_rpm", "FLU stop — rotor speeds before and after the stop",
            ["rotor", "before rpm", "after rpm", "change rpm", "paper (§4.1)"], rows,
            f"Before: mean over the last {pv.RPM_BEFORE_STOP_S:g} s of hover; after: mean over the last half of "
            "the time after the stop (commanded rpm, control.csv)."))
    captive = [c for c in cases if is_captive(c)]
    if captive:
        rows = [[c.name, metrics[c.name]["rotor"] or "–", metrics[c.name]["rpm"],
                 metrics[c.name]["thrust"], c.status]
                for c in sorted(captive, key=lambda c: metrics[c.name]["rpm"])]
        out.append(ReportTable("captive_lift", "Captive rotor — lift vs rotor speed (Fig. 14)",
                               ["case", "rotor", "mean rpm", "mean thrust N", "status"], rows,
                               "Means over the last half of each run."))
    return out


def rows(cases, metrics):
    by_name = {c.name: c for c in cases}
    flu, limited, unlimited = (by_name[n] for n in pv.CASES_001)
    out = []
    recovered_rule = (f"altitude y > 0 m throughout after the stop and |roll|, |pitch| < "
                      f"{pv.RECOVERED_ATTITUDE_DEG:g}° over the last {pv.SETTLE_S:g} s")
    crashed_rule = (f"altitude y reaches 0 m or |roll| or |pitch| exceeds {pv.DIVERGED_ATTITUDE_DEG:g}° "
                    "after the stop")

    def attitude_text(m):
        if not math.isfinite(m["min_alt"]):
            return "–"
        return (f"min y {fmt(m['min_alt'])} m, max |roll| {fmt(m['max_roll'])}°, max |pitch| "
                f"{fmt(m['max_pitch'])}°, end {fmt(m['end_attitude'])}°, yaw change {fmt(m['yaw_change'])}°")

    m = metrics[flu.name]
    out.append(qualitative("FLU stop: attitude and altitude kept [001 §4.1, Fig. 8, §5]", "no crash",
                           attitude_text(m), m["recovered"], recovered_rule, [flu]))
    out.append(numeric("FLU stop: pitch tilt, max |pitch| after the stop [001 §4.1, Fig. 8]", pv.FLU_PITCH_TILT_DEG,
                       m["pitch_tilt"], "deg", [flu], "no stop in the run"))
    for rotor, sign in pv.FLU_STOP_RPM_CHANGES.items():
        before, after = m["rpm_before"].get(rotor), m["rpm_after"].get(rotor)
        known = before is not None and math.isfinite(before) and math.isfinite(after)
        word = "increases" if sign > 0 else "decreases"
        out.append(qualitative(
            f"FLU stop: {rotor} speed {word} [001 §4.1, Fig. 8]", word,
            f"{fmt(before, 5)} → {fmt(after, 5)} rpm" if known else "–",
            (after - before) * sign > 0 if known else None,
            f"mean rpm over the last half after the stop vs the last {pv.RPM_BEFORE_STOP_S:g} s before it", [flu]))
    m = metrics[limited.name]
    out.append(qualitative("FLU-FLL stop, 0–4000 rpm: crashes [001 §4.2, Fig. 10]", "crashed while rotating",
                           attitude_text(m), m["crashed"], crashed_rule, [limited]))
    m = metrics[unlimited.name]
    first = [m["first_negative"].get(r, math.nan) for r in pv.REVERSING_PAIR]
    known = bool(m["first_negative"])
    out.append(qualitative(
        "FLU-FLL stop, no limit: RRU-RRL turn in reverse as soon as the pair stops [001 §4.3, Fig. 12]",
        "reverse rotation (rpm < 0)",
        ", ".join(f"{r} min {fmt(m['min_rpm'].get(r), 4)} rpm, first < 0 after {fmt(f, 3)} s"
                  for r, f in zip(pv.REVERSING_PAIR, first)) if known else "–",
        all(math.isfinite(f) and f <= pv.REVERSAL_WITHIN_S for f in first) if known else None,
        f"rpm of both RRU and RRL below 0 within {pv.REVERSAL_WITHIN_S:g} s of the stop", [unlimited]))
    out.append(qualitative("FLU-FLL stop, no limit: recovers [001 §4.3, Fig. 12]",
                           "attitude and altitude kept without crashing", attitude_text(m), m["recovered"],
                           recovered_rule, [unlimited]))
    captive = [c for c in cases if is_captive(c)]
    measured = [metrics[c.name] for c in captive if math.isfinite(metrics[c.name]["thrust"])]
    forward = [p["thrust"] for p in measured if p["rpm"] > 0]
    reverse = [p["thrust"] for p in measured if p["rpm"] < 0]
    known = bool(forward and reverse)
    row = qualitative(
        "reverse rotation gives negative lift [001 §4.3, Fig. 14]", "lift < 0 reversed, > 0 forward",
        f"forward {fmt(min(forward))}…{fmt(max(forward))} N, reversed {fmt(min(reverse))}…{fmt(max(reverse))} N"
        if known else "–", (all(f > 0 for f in forward) and all(r < 0 for r in reverse)) if known else None,
        "mean thrust over the last half of every captive run: > 0 at positive rpm, < 0 at negative rpm",
        captive)
    if not captive:
        row.verdict = f"not flown (no {pv.CAPTIVE_LIFT_PREFIX}* cases)"
    out.append(row)
    return out


def notes(cases):
    """Notes drawn from the runs themselves (none for this study)."""
    return []
