"""Figures of study 000, drawn like the paper's Figs. 8 and 9, plus thrust, inflow and descent rate."""
import numpy as np

import paper_values as pv
from analysis_000 import t_star
from content import Figure
from plotting import case_label, new_figure, no_data, save
from runs import inflow_columns, thrust_columns

STYLE = {"000_descent_002": "C0", "000_descent_004": "C3"}


def _label(case):
    return case_label(case, f"V = {pv.DESCENT_RATE_MACH.get(case.name, '?')} c∞")


def _release_line(ax, case, m):
    if m["release"] is not None:
        ax.axvline(t_star(case, m["release"]), color=STYLE.get(case.name, "k"), ls=":", lw=0.8)


def pitch(cases, metrics, out_dir):
    fig, (ax,) = new_figure(1, 1, (9, 4.5))
    drawn = False
    for case in cases:
        if case.trajectory is None:
            continue
        t = case.trajectory["time_s"]
        ax.plot(t_star(case, t), case.trajectory["pitch_deg"], color=STYLE.get(case.name, "k"), label=_label(case))
        _release_line(ax, case, metrics[case.name])
        drawn = True
    ax.axvline(pv.PITCH_ONSET_T_STAR, color="0.5", ls="--", lw=0.8, label="paper: pitch starts to change")
    ax.set(xlabel="t* = t c∞ / L [–]", ylabel="pitch angle [deg]")
    ax.legend(fontsize=8)
    if not drawn:
        no_data(ax)
    save(fig, out_dir, "fig9_pitch.png")
    return Figure("fig9_pitch.png",
                  "Pitch angle vs non-dimensional time t* = t c∞/L for both descent rates (paper Fig. 9). Dotted: "
                  "release (start of the descent); dashed: t* = 300, where the paper sees both pitch histories "
                  "begin to change.")


def trajectory(cases, metrics, out_dir):
    fig, axes = new_figure(1, len(cases), (5 * len(cases), 7), sharey=True)
    for ax, case in zip(axes, cases):
        ax.set_title(_label(case))
        traj = case.trajectory
        if traj is None:
            no_data(ax)
            continue
        m = metrics[case.name]
        x, y, p = traj["x_m"], traj["y_m"], np.radians(traj["pitch_deg"])
        ax.plot(x, y, color=STYLE.get(case.name, "k"), lw=1)
        # Fuselage marks: a bar of length L along the body x axis, at ten instants of the descent.
        half = 0.5 * m["L"]
        first = int(np.searchsorted(traj["time_s"], m["release"])) if m["release"] is not None else 0
        for i in np.linspace(first, len(x) - 1, 10).astype(int):
            ax.plot([x[i] - half * np.cos(p[i]), x[i] + half * np.cos(p[i])],
                    [y[i] - half * np.sin(p[i]), y[i] + half * np.sin(p[i])], color="k", lw=2)
            ax.annotate(f"t*={t_star(case, traj['time_s'][i]):.0f}, θ={traj['pitch_deg'][i]:.1f}°",
                        (x[i] + half * 1.1, y[i]), fontsize=7, va="center")
        ax.set(xlabel="x [m]", aspect="equal")
        ax.set_xlim(x.min() - 2 * m["L"], x.max() + 4 * m["L"])
    axes[0].set_ylabel("altitude y [m]")
    save(fig, out_dir, "fig8_trajectory.png")
    return Figure("fig8_trajectory.png",
                  "Descent trajectory in the x-y plane, 0.02 c∞ (left) and 0.04 c∞ (right) (paper Fig. 8). The black "
                  "bars show the fuselage (length L along the body x axis) at ten instants from the release to the end, "
                  "labelled with t* and the pitch angle θ.")


def thrust(cases, metrics, out_dir):
    fig, axes = new_figure(1, len(cases), (6 * len(cases), 4.2), sharey=True)
    for ax, case in zip(axes, cases):
        ax.set_title(_label(case))
        loads = case.loads
        if loads is None:
            no_data(ax)
            continue
        ts = t_star(case, loads["time_s"])
        total = 0
        for rotor, col in thrust_columns(loads).items():
            ax.plot(ts, loads[col] / 1000, lw=0.8, label=rotor)
            total = total + loads[col]
        ax.plot(ts, total / 1000, color="k", lw=1, label="total")
        aircraft = case.scenario.get("aircraft") or {}
        if "mass_kg" in aircraft:
            g = float((case.scenario.get("dynamics") or {}).get("gravity_m_s2", 9.80665))
            ax.axhline(float(aircraft["mass_kg"]) * g / 1000, color="0.5", ls="--", lw=0.8, label="weight")
        _release_line(ax, case, metrics[case.name])
        ax.set(xlabel="t* [–]")
        ax.legend(fontsize=8)
    axes[0].set_ylabel("rotor thrust [kN]")
    save(fig, out_dir, "thrust.png")
    return Figure("thrust.png", "Rotor thrust (rotor_loads.csv <ROTOR>_thrust_n, along each rotor axis) and their "
                                "total vs t* for both descent rates, with the aircraft's weight (dashed) and the "
                                "release (dotted). The paper shows the lift only through the flow pictures of "
                                "Figs. 10-13.")


def inflow(cases, metrics, out_dir):
    """Inflow through the disks, where rotor_loads.csv has <ROTOR>_inflow_m_s values (actuator
    disks; resolved rotors write nan)."""
    columns = {c.name: inflow_columns(c.loads) for c in cases}
    if not any(columns.values()):
        return None
    fig, (ax,) = new_figure(1, 1, (9, 4.5))
    for case in cases:
        for rotor, col in columns[case.name].items():
            ax.plot(t_star(case, case.loads["time_s"]), case.loads[col], color=STYLE.get(case.name, "k"),
                    ls="-" if rotor == "left" else "--", lw=0.8, label=f"{_label(case)}, {rotor}")
    ax.set(xlabel="t* [–]", ylabel="inflow through the disk [m/s]")
    ax.legend(fontsize=8)
    save(fig, out_dir, "inflow.png")
    return Figure("inflow.png", "The downwash: area-mean inflow through each rotor disk, against the rotor axis, "
                                "relative to the rotor (rotor_loads.csv <ROTOR>_inflow_m_s) vs t*. Positive: the air "
                                "leaves the disk downwards, the downwash of the paper's Figs. 10 and 11 (induced "
                                "velocity = this + the descent rate). The vortex ring state sets in as the descent "
                                "rate approaches the wake speed and this falls towards zero (000 §1).")


def descent_rate(cases, metrics, out_dir):
    fig, (ax,) = new_figure(1, 1, (9, 4.5))
    for case in cases:
        m = metrics[case.name]
        color = STYLE.get(case.name, "k")
        if case.trajectory is not None:
            ax.plot(t_star(case, case.trajectory["time_s"]), -case.trajectory["vy_m_s"], color=color,
                    label=_label(case))
        ax.axhline(m["target"], color=color, ls="--", lw=0.8)
        _release_line(ax, case, m)
    ax.set(xlabel="t* [–]", ylabel="descent rate −vy [m/s]")
    ax.legend(fontsize=8)
    save(fig, out_dir, "descent_rate.png")
    return Figure("descent_rate.png", "Descent rate −vy vs t* for both cases, with the targets 0.02 c∞ = 6.81 m/s "
                                      "and 0.04 c∞ = 13.6 m/s (dashed) of 000 §3.2.")


def draw(cases, metrics, out_dir):
    figures = [pitch(cases, metrics, out_dir), trajectory(cases, metrics, out_dir),
               thrust(cases, metrics, out_dir), inflow(cases, metrics, out_dir), descent_rate(cases, metrics, out_dir)]
    return [f for f in figures if f is not None]
