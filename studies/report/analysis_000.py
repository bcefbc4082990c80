"""Study 000: V-22-like tiltrotor, captive trim, release, vertical descent at 0.02 and 0.04 c_inf.

Time is shown as the paper's t* = t c_inf / L, t from the start of the run (the paper's
t = 0 is the start of the computation, before spin-up and release). Pitch is trajectory.csv
pitch_deg; the disturbance is measured from the pitch at release (the start of the descent
phase). Descent rate is -vy (y up). The downwash is each disk's inflow (rotor_loads.csv
<ROTOR>_inflow_m_s, relative to the rotor, downwards through the disk) as a fraction of its mean
over the last second before release: kept while every disk's 1 s running mean stays above the
criterion's fraction through the last half of the descent (the paper sees it "constantly" from
both proprotors), gone when every disk's mean over that half is below it (from both).
"""
import math

import numpy as np

import paper_values as pv
from content import ReportTable
from runs import inflow_columns, mean_in, mean_inflow, total_thrust
from verdicts import fmt, numeric, qualitative


def reference_length(case):
    return float((case.scenario.get("aircraft") or {}).get("reference_length_m", pv.REFERENCE_LENGTH_M))


def t_star(case, t):
    return t * pv.C_INF_M_S / reference_length(case)


def release_s(case):
    """Start of the descent phase, or None when the run never got there."""
    return case.phase_start_s(case.phase_named(kind="descent") or "descent")


def measure(case):
    m = {"L": reference_length(case), "release": release_s(case), "target": pv.DESCENT_RATE_MACH.get(case.name, math.nan)
         * pv.C_INF_M_S}
    for key in ("rate", "onset_t_star", "max_dpitch", "growth", "thrust_mean", "thrust_std", "downwash_hover",
                "downwash_late", "downwash_ratio", "downwash_lowest", "downwash_highest"):
        m[key] = math.nan
    m["downwash_rotors"] = {}
    traj = case.trajectory
    if traj is None or m["release"] is None:
        return m
    t = traj["time_s"]
    after = t >= m["release"]
    if after.sum() < 4:
        return m
    t_d, rate = t[after], -traj["vy_m_s"][after]
    settled = t_d >= t_d[0] + (1 - pv.DESCENT_SETTLED_FRACTION) * (t_d[-1] - t_d[0])
    m["rate"] = float(np.mean(rate[settled]))
    dpitch = np.abs(traj["pitch_deg"][after] - traj["pitch_deg"][after][0])
    m["max_dpitch"] = float(np.max(dpitch))
    onset = np.nonzero(dpitch > pv.PITCH_ONSET_DEG)[0]
    m["onset_t_star"] = float(t_star(case, t_d[onset[0]])) if len(onset) else math.nan
    quarter = (t_d - t_d[0]) / max(t_d[-1] - t_d[0], 1e-12)
    last, third = dpitch[quarter >= 0.75], dpitch[(quarter >= 0.5) & (quarter < 0.75)]
    m["growth"] = float(np.max(last) - np.max(third)) if len(last) and len(third) else math.nan
    if case.loads is None:
        return m
    tl = case.loads["time_s"]
    late_from = m["release"] + 0.5 * (tl[-1] - m["release"])  # the last half of the descent
    thrust = total_thrust(case.loads)
    if thrust is not None:
        half = tl >= late_from
        if half.any():
            m["thrust_mean"], m["thrust_std"] = float(np.mean(thrust[half])), float(np.std(thrust[half]))
    inflow = mean_inflow(case.loads)
    if inflow is not None:
        m["downwash_hover"] = mean_in(tl, inflow, m["release"] - 1.0, m["release"])
        m["downwash_late"] = mean_in(tl, inflow, late_from, tl[-1])
        if m["downwash_hover"] > 0.0:
            m["downwash_ratio"] = m["downwash_late"] / m["downwash_hover"]
    measure_rotor_downwash(m, case.loads, late_from)
    return m


def running_mean(t, values, window_s):
    """Mean of values over the window_s before each sample (fewer samples at the start)."""
    total = np.concatenate(([0.0], np.cumsum(values)))
    first = np.searchsorted(t, t - window_s, side="left")
    last = np.arange(1, len(t) + 1)
    return (total[last] - total[first]) / (last - first)


def measure_rotor_downwash(m, loads, late_from):
    """Per disk over the last half of the descent, as fractions of its own inflow before release:
    its mean and the lowest 1 s running mean; then the lowest of those minima and the highest mean."""
    tl = loads["time_s"]
    half = tl >= late_from
    for rotor, col in inflow_columns(loads).items():
        hover = mean_in(tl, loads[col], m["release"] - 1.0, m["release"])
        if not (hover > 0.0) or not half.any():
            continue
        smooth = running_mean(tl, loads[col], pv.DOWNWASH_WINDOW_S)
        m["downwash_rotors"][rotor] = (float(np.mean(loads[col][half])) / hover, float(np.min(smooth[half])) / hover)
    if m["downwash_rotors"]:
        m["downwash_highest"] = max(mean for mean, _ in m["downwash_rotors"].values())
        m["downwash_lowest"] = min(low for _, low in m["downwash_rotors"].values())


def tables(cases, metrics):
    rows = []
    for c in cases:
        m = metrics[c.name]
        rows.append([c.name, pv.DESCENT_RATE_MACH.get(c.name), m["target"], m["rate"],
                     t_star(c, m["release"]) if m["release"] is not None else None,
                     m["onset_t_star"], m["max_dpitch"], m["growth"],
                     m["thrust_mean"], m["thrust_std"], m["downwash_hover"], m["downwash_late"],
                     m["downwash_ratio"], c.status])
    return [ReportTable(
        "descent", "Descent — rate, pitch disturbance and rotor thrust per case",
        ["case", "descent rate / c∞", "target m/s", "mean −vy, last half of descent m/s", "release t*",
         "pitch onset t*", "max |Δpitch| deg", "growth G deg", "mean total thrust, last half N",
         "thrust std, last half N", "downwash before release m/s", "downwash, last half m/s",
         "downwash ratio", "status"], rows,
        f"t* = t·c∞/L (c∞ = {pv.C_INF_M_S} m/s, L from scenario.yaml). Δpitch = pitch − pitch at release. "
        f"Onset = first t* with |Δpitch| > {pv.PITCH_ONSET_DEG}°. G = max |Δpitch| over the last quarter of "
        "the descent − max over its third quarter. Thrust = sum of rotor_loads.csv <ROTOR>_thrust_n. "
        "Downwash = mean over the rotors of rotor_loads.csv <ROTOR>_inflow_m_s (through the disk, relative to "
        "it, downwards): over the last second before release and over the last half of the descent; ratio = "
        "the second / the first.")]


def rows(cases, metrics):
    by_name = {c.name: c for c in cases}
    slow, fast = (by_name.get(n) for n in pv.CASES_000)
    ms, mf = metrics.get(slow.name, {}), metrics.get(fast.name, {})
    out = []
    for case, m in ((slow, ms), (fast, mf)):
        mach = pv.DESCENT_RATE_MACH[case.name]
        out.append(numeric(f"descent rate held at {mach} c∞, mean over the last half of the descent [000 §3.2]",
                           mach * pv.C_INF_M_S, m["rate"], "m/s", [case], "no descent phase"))
    for case, m in ((slow, ms), (fast, mf)):
        out.append(numeric(f"pitch disturbance onset t*, {pv.DESCENT_RATE_MACH[case.name]} c∞ [000 §4.1, Fig. 9]",
                           pv.PITCH_ONSET_T_STAR, m["onset_t_star"], "", [case],
                           f"|Δpitch| never exceeded {pv.PITCH_ONSET_DEG}°"))
    known = math.isfinite(ms["max_dpitch"]) and math.isfinite(ms["growth"])
    out.append(qualitative(
        "0.02 c∞: stable descent, small disturbance that does not grow [000 §4.1, Fig. 8 left, Fig. 9]",
        "slight disturbance, no further change", f"max |Δpitch| {fmt(ms['max_dpitch'])}°, G {fmt(ms['growth'])}°"
        if known else "–", (ms["max_dpitch"] < pv.STABLE_MAX_PITCH_DEG and ms["growth"] <= pv.GROWTH_DEG)
        if known else None,
        f"max |Δpitch| < {pv.STABLE_MAX_PITCH_DEG}° over the descent and G ≤ {pv.GROWTH_DEG}°", [slow]))
    known = math.isfinite(mf["growth"])
    out.append(qualitative(
        "0.04 c∞: pitch disturbance grows (vortex ring state) [000 §4.1, Fig. 8 right, Fig. 9]",
        "pitch gradually increases", f"G {fmt(mf['growth'])}°, max |Δpitch| {fmt(mf['max_dpitch'])}°"
        if known else "–", mf["growth"] > pv.GROWTH_DEG if known else None,
        f"G > {pv.GROWTH_DEG}° (still growing at the end of the run)", [fast]))
    known = math.isfinite(ms["max_dpitch"]) and math.isfinite(mf["max_dpitch"])
    out.append(qualitative(
        "orientation more disturbed at the higher descent rate [000 §4.1, §5]", "0.04 more disturbed than 0.02",
        f"max |Δpitch| {fmt(mf['max_dpitch'])}° vs {fmt(ms['max_dpitch'])}°" if known else "–",
        mf["max_dpitch"] > ms["max_dpitch"] if known else None,
        "max |Δpitch| over the descent larger at 0.04 c∞ than at 0.02 c∞", [slow, fast]))
    known = math.isfinite(ms["thrust_std"]) and math.isfinite(mf["thrust_std"])
    out.append(qualitative(
        "vortex ring state disturbs the rotor lift at 0.04 c∞ [000 §4.2, Figs. 11 and 13]",
        "lift lost and disturbed in VRS", f"thrust std {fmt(mf['thrust_std'])} N vs {fmt(ms['thrust_std'])} N"
        if known else "–", mf["thrust_std"] > ms["thrust_std"] if known else None,
        "std of total rotor thrust over the last half of the descent larger at 0.04 c∞ than at 0.02 c∞ "
        "(the paper shows this by flow pictures only; this is flightsim's measurable stand-in)", [slow, fast]))
    f, w = pv.DOWNWASH_KEPT_FRACTION, pv.DOWNWASH_WINDOW_S
    for case, m, kept in ((slow, ms, True), (fast, mf, False)):
        mach = pv.DESCENT_RATE_MACH[case.name]
        known = bool(m["downwash_rotors"])
        text = "; ".join(f"{r}: mean {fmt(mean)}, lowest {fmt(low)}" for r, (mean, low) in m["downwash_rotors"].items())
        out.append(qualitative(
            f"{mach} c∞: downwash {'kept' if kept else 'gone (vortex ring state)'} [000 §4.2, Fig. {10 if kept else 11}]",
            "blown down from both proprotors throughout" if kept else "disappeared from both proprotors after a while",
            f"inflow over the last half of the descent, of each disk's before release: {text}" if known else "–",
            (m["downwash_lowest"] >= f if kept else m["downwash_highest"] < f) if known else None,
            f"every disk's {w:g} s running mean of its inflow ≥ {f} × its mean over the last second before release "
            "throughout the last half of the descent" if kept else
            f"every disk's mean inflow over the last half of the descent < {f} × its mean over the last second "
            "before release", [case]))
    return out


def notes(cases):
    """The horizontal drift of each descent, from trajectory.csv: the law holds attitude and descent
    rate, not position, so whatever horizontal force the air puts on the airframe moves it."""
    out = []
    for case in cases:
        traj, release = case.trajectory, release_s(case)
        if traj is None or release is None:
            continue
        after = traj["time_s"] >= release
        if after.sum() < 4:
            continue
        t = traj["time_s"][after]
        speed = np.hypot(traj["vx_m_s"][after], traj["vz_m_s"][after])
        upset = np.nonzero((np.abs(traj["roll_deg"][after]) > pv.DRIFT_UPSET_DEG)
                           | (np.abs(traj["pitch_deg"][after]) > pv.DRIFT_UPSET_DEG))[0]
        end = upset[0] if len(upset) else len(t) - 1
        when = f" (when roll or pitch first passed {pv.DRIFT_UPSET_DEG:.0f}°)" if len(upset) else " (the end)"
        out.append(f"{case.name}: horizontal speed {speed[end]:.1f} m/s at t* {t_star(case, float(t[end])):.0f}{when}")
    notes_out = []
    if out:
        notes_out.append("Horizontal drift in the descent (the paper's law holds attitude and descent rate, not "
                         "position): " + "; ".join(out) + ".")
    parts = [text for text in (airframe_before_release(case) for case in cases) if text]
    if parts:
        notes_out.append("The air's load on the airframe's parts over the last second before release "
                         "(airframe_loads.csv; body axes, x forward, y up): " + "; ".join(parts) + ".")
    return notes_out


def airframe_before_release(case):
    """Each airframe part's mean force over the last second of the captive trim, largest first:
    what pushes the released aircraft (a forward force moves it; the download is thrust lost)."""
    a, release = case.airframe, release_s(case)
    if a is None or release is None or "time_s" not in a:
        return ""
    window = (a["time_s"] >= release - 1.0) & (a["time_s"] < release)
    if window.sum() < 2:
        return ""
    names = [n[: -len("_fx_body_n")] for n in a.names() if n.endswith("_fx_body_n")]
    mean = {p: (float(np.mean(a[p + "_fx_body_n"][window])), float(np.mean(a[p + "_fy_body_n"][window])))
            for p in names}
    shown = sorted(names, key=lambda p: -math.hypot(*mean[p]))
    fx, fy = sum(v[0] for v in mean.values()), sum(v[1] for v in mean.values())
    each = ", ".join(f"{p} {mean[p][0] / 1e3:+.1f} kN along x, {mean[p][1] / 1e3:+.1f} kN along y" for p in shown)
    return f"{case.name}: {each}; the whole airframe {fx / 1e3:+.1f} kN along x, {fy / 1e3:+.1f} kN along y"
