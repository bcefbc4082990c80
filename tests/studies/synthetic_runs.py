"""Synthetic flightsim run folders for the report builder's tests.

The files have the writers' real layouts (control_svc/node/control_csv.cpp,
dynamics_svc/node/dynamics_node.cpp, solver_ranks/src/bridge/rotor_loads_csv.cpp and the
launcher's summary.json); the flights are smooth made-up histories, not physics.
"""
import json
from pathlib import Path

import numpy as np

OCTO = ["FLU", "FLL", "FRU", "FRL", "RLU", "RLL", "RRU", "RRL"]
A_OCTO = 1.3163641976965824e-4  # N/rpm², configs/aircraft/sd03_octorotor.yaml
KM_H = 3.6


def _num(v):
    return repr(float(v))


def write_csv(path, header, columns, truncate=False):
    """Write columns (equal-length sequences) as CSV; truncate cuts the last line in half."""
    lines = [",".join(header)]
    for row in zip(*columns):
        lines.append(",".join(v if isinstance(v, str) else _num(v) for v in row))
    text = "\n".join(lines) + "\n"
    if truncate:
        text = text[: len(text) - len(lines[-1]) // 2 - 1]  # a writer killed mid-line
    Path(path).write_text(text)


def write_trajectory(folder, t, s, truncate=False):
    n = len(t)
    zeros, ones = np.zeros(n), np.ones(n)
    header = ["step", "time_s", "x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s", "qw", "qx", "qy", "qz",
              "p_rad_s", "r_rad_s", "q_rad_s", "roll_deg", "pitch_deg", "yaw_deg"]
    cols = [[str(i) for i in range(n)], t, s["x"], s["y"], s["z"], s["vx"], s["vy"], s["vz"], ones, zeros, zeros,
            zeros, zeros, zeros, zeros, s["roll"], s["pitch"], s["yaw"]]
    write_csv(folder / "trajectory.csv", header, cols, truncate)


def write_control(folder, t, s, phases, phase_names, law, rpm, force, truncate=False):
    """control.csv: targets, errors, the law's variables, <ROTOR>.rpm, collective/cyclic, force, state."""
    n = len(t)
    header = ["step", "time_s", "phase_index", "phase", "target.roll_rad", "error.roll_rad"]
    cols = [[str(i) for i in range(n)], t, [str(int(p)) for p in phases], [phase_names[int(p)] for p in phases],
            np.zeros(n), np.zeros(n)]
    for name, values in law.items():
        header.append(name)
        cols.append(values)
    for rotor, values in rpm.items():
        header.append(f"{rotor}.rpm")
        cols.append(values)
    for rotor in rpm:
        header += [f"{rotor}.collective_rad", f"{rotor}.cyclic_lon_rad"]
        cols += [np.full(n, 0.2), np.zeros(n)]
    header += ["fx_n", "fy_n", "fz_n", "mx_nm", "my_nm", "mz_nm", "x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s",
               "roll_deg", "pitch_deg", "yaw_deg"]
    cols += [force[0], force[1], force[2], np.zeros(n), np.zeros(n), np.zeros(n), s["x"], s["y"], s["z"], s["vx"],
             s["vy"], s["vz"], s["roll"], s["pitch"], s["yaw"]]
    write_csv(folder / "control.csv", header, cols, truncate)


def write_loads(folder, t, thrust, inflow=None, truncate=False):
    """rotor_loads.csv; a rotor without inflow gets nan there, as resolved rotors do."""
    n = len(t)
    header, cols = ["step", "time_s"], [[str(i) for i in range(n)], t]
    for rotor, values in thrust.items():
        header += [f"{rotor}_angle_deg", f"{rotor}_tilt_deg", f"{rotor}_thrust_n", f"{rotor}_torque_nm",
                   f"{rotor}_fx_body_n", f"{rotor}_fy_body_n", f"{rotor}_fz_body_n", f"{rotor}_inflow_m_s"]
        cols += [np.zeros(n), np.zeros(n), values, 0.01 * values, np.zeros(n), values, np.zeros(n),
                 (inflow or {}).get(rotor, np.full(n, np.nan))]
    write_csv(folder / "rotor_loads.csv", header, cols, truncate)


def write_airframe(folder, t, parts):
    """airframe_loads.csv: per part (fx, fy) in N, the other components zero."""
    n = len(t)
    header, cols = ["step", "time_s"], [[str(i) for i in range(n)], t]
    for part, (fx, fy) in parts.items():
        header += [f"{part}_{c}" for c in ("fx_body_n", "fy_body_n", "fz_body_n", "mx_body_nm", "my_body_nm",
                                            "mz_body_nm")]
        cols += [np.broadcast_to(fx, (n,)), np.broadcast_to(fy, (n,)), np.zeros(n), np.zeros(n), np.zeros(n),
                 np.zeros(n)]
    write_csv(folder / "airframe_loads.csv", header, cols)


def write_meta(folder, name, scenario, outcome, t):
    (folder / "scenario.yaml").write_text(json.dumps(scenario, indent=1))  # JSON is YAML
    (folder / "summary.json").write_text(json.dumps(
        {"scenario": f"configs/studies/{name}.yaml", "run_id": name, "outcome": outcome, "steps": len(t) - 1,
         "sim_s": float(t[-1]), "wall_s": 12.5, "ranks": 2}))


def octo_scenario(name, phases, wind_m_s=(0.0, 0.0, 0.0)):
    return {"name": name, "aircraft": {"name": "SD-03-like octorotor", "reference_length_m": 4.0, "mass_kg": 400.0,
                                        "thrust_coefficient_n_per_rpm2": A_OCTO},
            "time": {"dt_s": 0.01}, "mission": {"phases": phases}, "wind": {"velocity_m_s": list(wind_m_s)}}


def integrate(t, v):
    """Positions from velocities (trapezoid), starting at 0."""
    out = np.zeros_like(v)
    out[1:] = np.cumsum(0.5 * (v[1:] + v[:-1]) * np.diff(t))
    return out


# --- 003 -----------------------------------------------------------------------------------
SPIN_UP_003_S = 1.5  # the captive spin-up before forward flight, as the study files fly it


def case_003(root, mode, wind, dt=0.01, duration=17.5):
    name = f"003_{mode}_turn_headwind_{wind:02d}kmh"
    folder = root / name
    folder.mkdir(parents=True)
    rng = np.random.default_rng(wind + (100 if mode == "constant_speed" else 0))
    t = np.round(np.arange(0.0, duration + dt / 2, dt), 10)
    tau = 2.0 + wind / 60.0
    t_f = np.clip(t - SPIN_UP_003_S, 0.0, None)  # time since forward flight began
    speed = 60.0 * (1.0 - np.exp(-t_f / tau))  # km/h
    t_turn = t[np.nonzero(np.abs(speed - 60.0) < 2.0)[0][0]]
    yaw_rate = 30.0 * (1.0 + wind / 60.0)  # deg/s
    yaw = np.clip((t - t_turn) * yaw_rate, 0.0, None)
    in_turn = (t >= t_turn) & (yaw <= 90.0)
    phases = np.where(t < SPIN_UP_003_S, 0, np.where(t < t_turn, 1, np.where(in_turn, 2, 3)))
    yaw = np.where(phases == 3, np.minimum(yaw, 95.0), yaw)
    if mode == "accelerating":
        speed = speed + np.where(t >= t_turn, 3.0 * (t - t_turn), 0.0)
    else:
        speed = np.where(t >= t_turn, 60.0 + 1.5 * np.sin(3 * (t - t_turn)), speed)
    v = speed / KM_H
    psi = np.radians(yaw)
    s = {"vx": v * np.cos(psi), "vy": np.zeros_like(t), "vz": -v * np.sin(psi)}
    s.update(x=integrate(t, s["vx"]), y=10.0 + np.zeros_like(t), z=integrate(t, s["vz"]),
             roll=np.where(phases == 2, -30.0, 0.0), pitch=-15.0 * (1.0 - np.exp(-t_f)), yaw=yaw)
    amplitude = 200.0 - 2.0 * wind
    rpm = {r: 1930.0 + 10.0 * rng.standard_normal(len(t)) + np.where(phases == 2, amplitude * np.sin(5 * t + i), 0.0)
           for i, r in enumerate(OCTO)}
    fx = 760.0 - 3.5 * wind + 25.0 * np.sin(2.0 * t) + 5.0 * rng.standard_normal(len(t))
    force = (fx, 3900.0 + rng.standard_normal(len(t)), np.zeros_like(t))
    law = {"throttle_rpm": np.full(len(t), 1930.0), "aileron_rpm": np.zeros_like(t), "elevator_rpm": np.zeros_like(t),
           "rudder_rpm": np.zeros_like(t), "trim_rpm": np.full(len(t), 1930.0)}
    names = ["spin_up", "forward", "turn", "level"]
    write_trajectory(folder, t, s)
    write_control(folder, t, s, phases, names, law, rpm, force)
    write_loads(folder, t, {r: 0.9 * A_OCTO * rpm[r] ** 2 for r in OCTO})
    scenario = octo_scenario(name, [{"name": "spin_up", "kind": "captive_trim", "stop_rotors": []},
                                    {"name": "forward", "kind": "forward", "stop_rotors": []},
                                    {"name": "turn", "kind": "turn", "stop_rotors": [], "turn_mode": mode},
                                    {"name": "level", "kind": "forward", "stop_rotors": []}],
                             (-wind / KM_H, 0.0, 0.0))
    write_meta(folder, name, scenario, "completed", t)
    return name


def set_003(root, winds=(0, 60)):
    cases = []
    for mode in ("accelerating", "constant_speed"):
        for w in (0, 10, 20, 30, 40, 50, 60):
            name = f"003_{mode}_turn_headwind_{w:02d}kmh"
            if w in winds:
                case_003(root, mode, w)
                cases.append({"name": name, "file": f"configs/studies/{name}.yaml", "status": "completed",
                              "outcome": "completed", "wall_s": 30.0})
            else:
                cases.append({"name": name, "file": f"configs/studies/{name}.yaml", "status": "not_run",
                              "outcome": "not run", "wall_s": None})
    (root / "cases.json").write_text(json.dumps({"study": "003", "cases": cases}))


# --- 001 -----------------------------------------------------------------------------------
FAILED_CAUSE = "solver_rank_1 exited with status 1 (segmentation fault)"


def stop_case(root, name, kind, dt=0.005, duration=4.0, t_stop=1.0, fail_at=None):
    folder = root / name
    folder.mkdir(parents=True)
    end = fail_at if fail_at is not None else duration
    t = np.round(np.arange(0.0, end + dt / 2, dt), 10)
    after = np.clip(t - t_stop, 0.0, None)
    on = t >= t_stop
    k = 1.0 - np.exp(-after / 0.2)
    rpm = {r: np.full(len(t), 1930.0) for r in OCTO}
    stopped = ["FLU"] if kind == "flu" else ["FLU", "FLL"]
    for r in stopped:
        rpm[r] = np.where(on, 0.0, 1930.0)
    zero = np.zeros_like(t)
    if kind == "flu":
        rpm["FLL"] = rpm["FLL"] + 400.0 * k
        rpm["FRL"] = rpm["FRL"] + 150.0 * k
        rpm["RLL"] = rpm["RLL"] + 150.0 * k
        rpm["RRL"] = rpm["RRL"] - 200.0 * k
        s = {"roll": 8.0 * k * np.exp(-after), "pitch": 4.0 * k, "yaw": -5.0 * k, "y": 0.5 - 0.05 * k}
    elif kind == "limited":
        s = {"roll": 80.0 * after ** 2, "pitch": 20.0 * after, "yaw": 90.0 * after, "y": 0.5 - 0.6 * after ** 2}
    else:
        for r in ("RRU", "RRL"):
            rpm[r] = np.where(on, 1930.0 - 2700.0 * (1.0 - np.exp(-after / 0.03)), 1930.0)
        s = {"roll": 6.0 * k * np.exp(-2 * after), "pitch": 5.0 * k * np.exp(-2 * after), "yaw": 3.0 * k,
             "y": 0.5 - 0.1 * k * np.exp(-after)}
    s.update(x=zero, z=0.05 * after, vx=zero, vy=np.gradient(s["y"], t), vz=np.where(on, 0.05, 0.0))
    phases = np.where(on, 1, 0)
    failed = fail_at is not None
    write_trajectory(folder, t, s, truncate=failed)
    write_control(folder, t, s, phases, ["hover", "stop"], {"throttle_rpm": np.full(len(t), 1930.0)}, rpm,
                  (zero, np.full(len(t), 3923.0), zero), truncate=failed)
    write_loads(folder, t, {r: A_OCTO * rpm[r] * np.abs(rpm[r]) for r in OCTO}, truncate=failed)
    scenario = octo_scenario(name, [{"name": "hover", "kind": "hover", "stop_rotors": []},
                                    {"name": "stop", "kind": "hover", "stop_rotors": stopped}])
    write_meta(folder, name, scenario, f"failed: {FAILED_CAUSE}" if failed else "completed", t)


def captive_case(root, name, flu_rpm, dt=0.01, duration=2.0):
    folder = root / name
    folder.mkdir(parents=True)
    t = np.round(np.arange(0.0, duration + dt / 2, dt), 10)
    ramp = np.minimum(t / 0.5, 1.0)
    rpm = {r: np.zeros_like(t) for r in OCTO}
    rpm["FLU"] = flu_rpm * ramp + 3.0 * np.sin(40 * t)
    factor = 1.0 if flu_rpm > 0 else 0.6  # the blades make less lift turning backwards
    thrust = {r: factor * A_OCTO * rpm[r] * np.abs(rpm[r]) for r in OCTO}
    zero = np.zeros_like(t)
    s = {k: zero for k in ("x", "z", "vx", "vy", "vz", "roll", "pitch", "yaw")} | {"y": np.full(len(t), 2.0)}
    write_trajectory(folder, t, s)
    write_control(folder, t, s, np.zeros_like(t), ["captive"], {}, rpm, (zero, zero, zero))
    write_loads(folder, t, thrust)
    write_meta(folder, name, octo_scenario(name, [{"name": "captive", "kind": "captive_trim", "stop_rotors": []}]),
               "completed", t)


def set_001(root):
    stop_case(root, "001_flu_stop", "flu")
    stop_case(root, "001_flu_fll_stop_limited", "limited", fail_at=2.2)
    stop_case(root, "001_flu_fll_stop_unlimited", "unlimited")
    captive_case(root, "001_captive_rotor_lift_p2000", 2000.0)
    captive_case(root, "001_captive_rotor_lift_m2000", -2000.0)
    names = ["001_flu_stop", "001_flu_fll_stop_limited", "001_flu_fll_stop_unlimited",
             "001_captive_rotor_lift_p2000", "001_captive_rotor_lift_m2000"]
    cases = [{"name": n, "file": f"configs/studies/{n}.yaml",
              "status": "failed" if n == "001_flu_fll_stop_limited" else "completed",
              "outcome": f"failed: {FAILED_CAUSE}" if n == "001_flu_fll_stop_limited" else "completed", "wall_s": 20.0}
             for n in names]
    (root / "cases.json").write_text(json.dumps({"study": "001", "cases": cases}))


# --- 000 (no cases.json: the builder finds the cases from their summary.json) -------------
def descent_case(root, name, mach, dt=0.01, duration=25.0, t_release=5.0):
    folder = root / name
    folder.mkdir(parents=True)
    t = np.round(np.arange(0.0, duration + dt / 2, dt), 10)
    target = mach * 340.29
    after = np.clip(t - t_release, 0.0, None)
    vy = -target * (1.0 - np.exp(-after / 1.0))
    onset = 300.0 * 17.48 / 340.29
    late = np.clip(t - onset, 0.0, None)
    pitch = 1.5 * (1 - np.exp(-late)) if mach < 0.03 else 0.8 * late
    zero = np.zeros_like(t)
    s = {"x": 0.1 * after, "y": integrate(t, vy), "z": zero, "vx": np.where(t > t_release, 0.1, 0.0), "vy": vy,
         "vz": zero, "roll": zero, "pitch": pitch, "yaw": zero}
    phases = np.where(t >= t_release, 1, 0)
    rpm = {r: np.full(len(t), 397.0) for r in ("left", "right")}
    write_trajectory(folder, t, s)
    write_control(folder, t, s, phases, ["captive", "descent"], {"collective_rad": np.full(len(t), 0.26)}, rpm,
                  (zero, np.full(len(t), 211000.0), zero))
    wiggle = (500.0 if mach < 0.03 else 4000.0) * np.sin(3.0 * t)
    thrust = {"left": 105600.0 + wiggle, "right": 105600.0 - 0.5 * wiggle}
    write_loads(folder, t, thrust, {"left": 20.0 - 0.3 * after, "right": 20.0 - 0.3 * after})
    write_airframe(folder, t, {"wing": (8000.0 + 100.0 * np.sin(t), -28000.0), "fuselage": (200.0, -300.0)})
    scenario = {"name": name, "aircraft": {"reference_length_m": 17.48, "mass_kg": 21545.0},
                "dynamics": {"gravity_m_s2": 9.80665},
                "mission": {"phases": [{"name": "captive", "kind": "captive_trim", "stop_rotors": []},
                                       {"name": "descent", "kind": "descent", "stop_rotors": [],
                                        "descent_rate_m_s": target}]}}
    write_meta(folder, name, scenario, "completed", t)


def set_000(root):
    descent_case(root, "000_descent_002", 0.02)
    descent_case(root, "000_descent_004", 0.04)
