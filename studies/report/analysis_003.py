"""Study 003: octorotor forward flight to 60 km/h and 30° roll turns in headwinds of 0-60 km/h.

Definitions (the captions and table notes repeat them):
  forward speed  horizontal ground speed sqrt(vx² + vz²) from trajectory.csv, in km/h
  Fx             control.csv fx_n: the measured aerodynamic force along inertial x (body and rotors)
  T              total rotor thrust: the sum of rotor_loads.csv <ROTOR>_thrust_n (each along its
                 rotor axis, body y); where rotor_loads.csv is absent, A Σn² (paper eq. 7)
  θ              nose-down pitch, -pitch_deg of control.csv (flightsim's pitch is negative nose down)
  F              body drag by eq. 6: F = mean(T sin θ) - mean(Fx) over 4-8 s
  F_wind         eq. 8: F_i - F_0; rate of increase (F_wind,i - F_wind,10) / F_wind,10
  -z travel      z at the turn's start (first control.csv row in the turn phase) minus z where
                 the turn phase ends (yaw beyond 90°), from trajectory.csv
  yaw at end     trajectory.csv yaw_deg where the turn ends: +90° is the nose turned with the
                 track toward -z (the paper's turn), -90° the nose turned out of it
"""
import math
import re

import numpy as np

import paper_values as pv
from content import ReportTable
from runs import mean_in, rpm_columns, total_thrust
from verdicts import fmt, numeric, qualitative

KM_H = 3.6


def wind_km_h(case):
    m = re.search(r"(\d+)kmh", case.name)
    if m:
        return int(m.group(1))
    v = (case.scenario.get("wind") or {}).get("velocity_m_s")
    return round(float(np.linalg.norm(v)) * KM_H) if v else None


def mode_of(case):
    return "constant_speed" if "constant_speed" in case.name else "accelerating"


def forward_speed_km_h(traj):
    return np.hypot(traj["vx_m_s"], traj["vz_m_s"]) * KM_H


def turn_phase(case):
    return case.phase_named(kind="turn") or "turn"


def measure(case):
    """Every number the report needs from one case, computed from its full-rate CSVs."""
    m = {"wind": wind_km_h(case), "mode": mode_of(case), "flown": case.flown}
    c, traj, loads = case.control, case.trajectory, case.loads
    t0, t1 = pv.AVERAGE_WINDOW_S
    m["fx"] = m["T_sin_theta"] = m["T_sin_theta_eq7"] = math.nan
    m["thrust_source"] = "–"
    if c is not None:
        theta = np.radians(-c["pitch_deg"])
        m["fx"] = mean_in(c["time_s"], c["fx_n"], t0, t1)
        a = float((case.scenario.get("aircraft") or {}).get("thrust_coefficient_n_per_rpm2", math.nan))
        rpm = rpm_columns(c)
        if rpm:
            t_eq7 = a * sum(c[col] ** 2 for col in rpm.values())
            m["T_sin_theta_eq7"] = mean_in(c["time_s"], t_eq7 * np.sin(theta), t0, t1)
        thrust = total_thrust(loads)
        if thrust is not None:
            theta_at_loads = np.interp(loads["time_s"], c["time_s"], theta)
            m["T_sin_theta"] = mean_in(loads["time_s"], thrust * np.sin(theta_at_loads), t0, t1)
            m["thrust_source"] = "rotor_loads.csv"
        elif rpm:
            m["T_sin_theta"] = m["T_sin_theta_eq7"]
            m["thrust_source"] = "eq. 7 (A n²)"
    m["drag"] = m["T_sin_theta"] - m["fx"]
    m["drag_eq7"] = m["T_sin_theta_eq7"] - m["fx"]

    phase = turn_phase(case)
    m["turn_start"], m["turn_end"] = case.phase_start_s(phase), case.phase_end_s(phase)
    m["z_travel"] = m["t_reach"] = m["speed_err_turn"] = m["rpm_amplitude"] = m["yaw_end"] = math.nan
    if traj is not None:
        t, speed = traj["time_s"], forward_speed_km_h(traj)
        near = np.nonzero(np.abs(speed - pv.TARGET_SPEED_KM_H) < pv.SPEED_WITHIN_KM_H)[0]
        m["t_reach"] = float(t[near[0]]) if len(near) else math.nan
        if m["turn_start"] is not None and m["turn_end"] is not None:
            z = traj["z_m"]
            m["z_travel"] = float(np.interp(m["turn_start"], t, z) - np.interp(m["turn_end"], t, z))
            m["yaw_end"] = float(traj["yaw_deg"][np.searchsorted(t, m["turn_end"] - 1e-9)])
            in_turn = (t >= m["turn_start"]) & (t <= m["turn_end"])
            m["speed_err_turn"] = float(np.max(np.abs(speed[in_turn] - pv.TARGET_SPEED_KM_H)))
    if c is not None and "phase" in c:
        in_turn = c["phase"].astype(str) == phase
        rpm = rpm_columns(c)
        if in_turn.any() and rpm:
            m["rpm_amplitude"] = max(float(np.ptp(c[col][in_turn])) for col in rpm.values())
    return m


def turn_yaw(case):
    """The turn's yaw law as flown (scenario.yaml's turn phase; held when absent)."""
    for p in case.phases():
        if p.get("kind") == "turn":
            return str(p.get("turn_yaw", "held"))
    return None


def notes(cases):
    """What the runs' turns did with the yaw target, from their scenario.yaml."""
    laws = sorted({law for law in (turn_yaw(c) for c in cases if c.flown) if law})
    if not laws:
        return []
    meaning = {"held": "held at the turn phase's attitude yaw (the paper's law: only the roll target changes)",
               "free": "free (the yaw loop damps the yaw rate only)",
               "coordinated": "coordinated (turned at g tan φ / V: flightsim's, not the paper's)"}
    return ["Turn yaw target: " + "; ".join(meaning.get(law, law) for law in laws) + "."]


def by_wind(cases, metrics, mode):
    """{wind: (case, metrics)} of one turn mode."""
    return {metrics[c.name]["wind"]: (c, metrics[c.name]) for c in cases if mode_of(c) == mode}


def wind_force(group):
    """{wind: (F_wind, rate %)} by eq. 8 from a mode's drag F (rate relative to 10 km/h)."""
    f0 = group[0][1]["drag"] if 0 in group else math.nan
    f10 = group[10][1]["drag"] - f0 if 10 in group else math.nan
    out = {}
    for w, (_, m) in group.items():
        if w == 0:
            continue
        fw = m["drag"] - f0
        out[w] = (fw, (fw - f10) / f10 * 100.0 if f10 else math.nan)
    return out


def tables(cases, metrics):
    out = []
    for mode in ("accelerating", "constant_speed"):
        group = by_wind(cases, metrics, mode)
        rows4, rows5 = [], []
        wf = wind_force(group)
        for w in sorted(group):
            case, m = group[w]
            rows4.append([w, pv.TABLE4["T_sin_theta_n"].get(w, ""), m["T_sin_theta"],
                          pv.TABLE4["fx_n"].get(w, ""), m["fx"], pv.TABLE4["drag_n"].get(w, ""),
                          m["drag"], m["T_sin_theta_eq7"], m["drag_eq7"],
                          m["thrust_source"], m["turn_start"], case.status])
            if w in wf:
                rows5.append([w, pv.TABLE5_WIND_FORCE_N.get(w, ""), wf[w][0],
                              0.0 if w == 10 else pv.TABLE5_RATE_PCT.get(w, ""), wf[w][1]])
        label = mode.replace("_", "-")
        out.append(ReportTable(
            f"table4_forces_{mode}", f"Table 4 — mean forces over 4–8 s, {label} runs",
            ["headwind km/h", "T sin θ paper N", "T sin θ flightsim N", "Fx paper N", "Fx flightsim N",
             "F paper N", "F flightsim N", "T sin θ by eq. 7 N", "F with eq. 7 N", "T from", "turn start s",
             "status"], rows4,
            "Means over 4 ≤ t ≤ 8 s. Fx: control.csv fx_n (aerodynamic force on the whole aircraft, inertial x). "
            "T: sum of the rotor thrusts in rotor_loads.csv (each along its rotor axis), θ = −pitch_deg "
            "(nose down positive), T sin θ averaged sample by sample. F = mean(T sin θ) − mean(Fx) (eq. 6). "
            "The eq. 7 columns use T = A Σn² with the aircraft's A and the commanded rpm instead. A turn "
            "starting before 8 s puts part of the turn into the means (see 'turn start')."))
        out.append(ReportTable(
            f"table5_wind_force_{mode}", f"Table 5 — wind force F_wind = F_i − F_0 (eq. 8), {label} runs",
            ["headwind km/h", "F_wind paper N", "F_wind flightsim N", "rate paper %", "rate flightsim %"], rows5,
            "Rate of increase = (F_wind,i − F_wind,10) / F_wind,10 × 100."))
    acc, con = by_wind(cases, metrics, "accelerating"), by_wind(cases, metrics, "constant_speed")
    rows = []
    for w in sorted(set(acc) | set(con)):
        a = acc.get(w, (None, {}))[1]
        k = con.get(w, (None, {}))[1]
        rows.append([w, pv.Z_TRAVEL_M.get(w, ""), a.get("z_travel"), k.get("z_travel"),
                     a.get("turn_start"), a.get("turn_end"), k.get("turn_start"),
                     k.get("turn_end"), a.get("t_reach"), k.get("t_reach"),
                     a.get("speed_err_turn"), k.get("speed_err_turn"),
                     a.get("rpm_amplitude"), k.get("rpm_amplitude"), a.get("yaw_end"), k.get("yaw_end")])
    out.append(ReportTable(
        "turns", "Turns — −z travel, timing, speed and rotor-speed amplitude per headwind",
        ["headwind km/h", "−z travel paper (acc.) m", "−z travel acc. m", "−z travel const. m",
         "turn start acc. s", "turn end acc. s", "turn start const. s", "turn end const. s",
         "60±2 km/h reached acc. s", "60±2 km/h reached const. s", "max |v−60| in turn acc. km/h",
         "max |v−60| in turn const. km/h", "rpm amplitude in turn acc.", "rpm amplitude in turn const.",
         "yaw at turn end acc. deg", "yaw at turn end const. deg"], rows,
        "−z travel = z at the turn's start (the 30° roll command) − z where the turn ends (yaw beyond 90°). "
        "v = horizontal ground speed √(vx²+vz²). rpm amplitude = max over the eight rotors of "
        "(max − min commanded rpm) during the turn phase. Yaw at turn end: +90° the nose turned with the "
        "track toward −z, −90° out of it."))
    return out


def _series_ok(group, key, winds):
    return all(w in group and math.isfinite(group[w][1][key]) for w in winds)


def rows(cases, metrics):
    acc, con = by_wind(cases, metrics, "accelerating"), by_wind(cases, metrics, "constant_speed")
    out = []

    def cases_at(group, *winds):
        return [group[w][0] for w in winds if w in group]

    def value(group, w, key):
        return group[w][1][key] if w in group else None

    names = {"T_sin_theta_n": ("T sin θ", "T_sin_theta"), "fx_n": ("Fx", "fx"), "drag_n": ("body drag F (eq. 6)", "drag")}
    for table_key, (label, key) in names.items():
        for w, paper in pv.TABLE4[table_key].items():
            out.append(numeric(f"{label}, mean 4–8 s, headwind {w} km/h [003 Table 4]", paper,
                               value(acc, w, key), "N", cases_at(acc, w)))
    fx0, fx60 = value(acc, 0, "fx"), value(acc, 60, "fx")
    change = (fx60 - fx0) / fx0 * 100.0 if fx0 and fx60 is not None else None
    out.append(numeric("Fx change at 60 km/h vs no wind [003 §4.1]", pv.FX_CHANGE_60_PCT, change, "%",
                       cases_at(acc, 0, 60)))
    wf = wind_force(acc)
    for w, paper in pv.TABLE5_WIND_FORCE_N.items():
        out.append(numeric(f"wind force F_wind (eq. 8), headwind {w} km/h [003 Table 5]", paper,
                           wf.get(w, (None,))[0], "N", cases_at(acc, 0, w)))
    for w, paper in pv.TABLE5_RATE_PCT.items():
        out.append(numeric(f"rate of increase of F_wind from 10 km/h, headwind {w} km/h [003 Table 5]", paper,
                           wf.get(w, (None, None))[1], "%", cases_at(acc, 0, 10, w)))
    f60 = wf.get(60, (None,))[0]
    out.append(numeric(f"wind pressure F_wind,60 / {pv.PROJECTED_AREA_M2} m² [003 §4.1]", pv.WIND_PRESSURE_60_PA,
                       f60 / pv.PROJECTED_AREA_M2 if f60 is not None else None, "Pa", cases_at(acc, 0, 60)))

    winds = pv.WINDS_KM_H
    fx = [value(acc, w, "fx") for w in winds]
    ok = _series_ok(acc, "fx", winds)
    out.append(qualitative(
        "Fx falls as the headwind grows [003 Fig. 10, §4.1]", "decreases with headwind",
        ", ".join(fmt(v, 3) for v in fx) + " N" if ok else "–",
        bool(np.all(np.diff(fx) < 0)) if ok else None,
        "mean Fx over 4–8 s strictly decreasing from 0 to 60 km/h (accelerating runs)", cases_at(acc, *winds)))
    for group, label in ((acc, "accelerating"), (con, "constant-speed")):
        ok = _series_ok(group, "t_reach", winds)
        t = [value(group, w, "t_reach") for w in winds]
        out.append(qualitative(
            f"time to reach 60 km/h grows with headwind, {label} [003 Fig. 8, §4.1]", "slower with more headwind",
            ", ".join(fmt(v, 3) for v in t) + " s" if ok else "–", bool(np.all(np.diff(t) >= 0)) if ok else None,
            "first time |v − 60| < 2 km/h, non-decreasing from 0 to 60 km/h", cases_at(group, *winds)))
    ok = _series_ok(acc, "speed_err_turn", winds) and _series_ok(con, "speed_err_turn", winds)
    worse = [w for w in winds if ok and value(con, w, "speed_err_turn") >= value(acc, w, "speed_err_turn")]
    out.append(qualitative(
        "constant-speed turn holds 60 km/h better than the accelerating one [003 Fig. 8(b), §4.1]",
        "speed kept near 60 km/h",
        (f"max |v−60| in turn: const. {', '.join(fmt(value(con, w, 'speed_err_turn'), 2) for w in winds)}; "
         f"acc. {', '.join(fmt(value(acc, w, 'speed_err_turn'), 2) for w in winds)} km/h") if ok else "–",
        (not worse) if ok else None,
        "max |v − 60 km/h| during the turn smaller in the constant-speed run, at every headwind",
        cases_at(acc, *winds) + cases_at(con, *winds), f"not at {worse} km/h"))

    for group, label in ((acc, "accelerating"), (con, "constant-speed")):
        # One turn that ends with its nose swung out (−90°) contradicts the paper whatever the
        # other winds do, so the flown turns are judged even when one is missing.
        ended = {w: value(group, w, "yaw_end") for w in winds if w in group}
        ended = {w: y for w, y in ended.items() if y is not None and math.isfinite(y)}
        out_of_turn = [w for w, y in ended.items() if y < 0]
        passed = False if out_of_turn else (True if len(ended) == len(winds) else None)
        out.append(qualitative(
            f"the nose turns with the track toward −z, {label} turn [003 §3.1, Figs. 11 and 13]",
            "turns toward −z until the yaw passes 90°",
            ("yaw at the turn's end " + ", ".join(f"{w} km/h: {fmt(y, 3)}°" for w, y in ended.items()))
            if ended else "–", passed,
            "yaw where the turn ends is +90° (toward −z), not −90°, at every headwind",
            cases_at(group, *(ended if passed is False else winds)),
            f"nose out of the turn at {out_of_turn} km/h" if out_of_turn else ""))
    for w, paper in pv.Z_TRAVEL_M.items():
        out.append(numeric(f"−z travel in the accelerating turn, headwind {w} km/h [003 Fig. 11, §4.2]", paper,
                           value(acc, w, "z_travel"), "m", cases_at(acc, w), "the turn did not end (yaw < 90°)"))
    z0, z60 = value(acc, 0, "z_travel"), value(acc, 60, "z_travel")
    reduction = (z0 - z60) / z0 * 100.0 if z0 and z60 is not None and math.isfinite(z0 * z60) else None
    out.append(numeric("−z travel reduction at 60 km/h vs no wind [003 §4.2]", pv.Z_TRAVEL_REDUCTION_60_PCT,
                       reduction, "%", cases_at(acc, 0, 60)))
    ok = _series_ok(acc, "z_travel", winds)
    z = [value(acc, w, "z_travel") for w in winds]
    out.append(qualitative(
        "turn shrinks as the headwind grows [003 Fig. 11, §4.2]", "turn diameter and −z travel decrease",
        ", ".join(fmt(v, 3) for v in z) + " m" if ok else "–", bool(np.all(np.diff(z) < 0)) if ok else None,
        "−z travel strictly decreasing from 0 to 60 km/h (accelerating runs)", cases_at(acc, *winds)))
    ok = ok and _series_ok(con, "z_travel", winds)
    diffs = [(value(con, w, "z_travel") - value(acc, w, "z_travel")) / value(acc, w, "z_travel")
             for w in winds] if ok else []
    out.append(qualitative(
        "constant-speed turn: same −z travel as the accelerating turn [003 §4.3, Fig. 13]", "no difference",
        "largest difference " + fmt(max(abs(d) for d in diffs) * 100, 3) + " %" if ok else "–",
        bool(max(abs(d) for d in diffs) <= pv.RELATIVE_TOLERANCE) if ok else None,
        f"|−z travel const. − acc.| / acc. ≤ {pv.RELATIVE_TOLERANCE:.0%} at every headwind",
        cases_at(acc, *winds) + cases_at(con, *winds)))

    amp0 = value(con, 0, "rpm_amplitude")
    for winds_, relation, paper in ((pv.RPM_AMPLITUDE_SMALLER_KM_H, "<", "smaller than without wind"),
                                    (pv.RPM_AMPLITUDE_LARGER_KM_H, ">", "larger than without wind")):
        ok = _series_ok(con, "rpm_amplitude", [0] + winds_)
        amps = [value(con, w, "rpm_amplitude") for w in winds_]
        passed = all((a < amp0) if relation == "<" else (a > amp0) for a in amps) if ok else None
        out.append(qualitative(
            f"rpm amplitude through the constant-speed turn at {', '.join(map(str, winds_))} km/h [003 Fig. 14, §4.3]",
            paper, (f"no wind {fmt(amp0, 4)}; " + ", ".join(f"{w}: {fmt(a, 4)}" for w, a in zip(winds_, amps)) +
                    " rpm") if ok else "–", passed,
            f"max over rotors of (max − min rpm) in the turn phase {relation} that of the no-wind run",
            cases_at(con, 0, *winds_)))
    return out
