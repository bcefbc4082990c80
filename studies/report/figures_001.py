"""Figures of study 001, drawn like the paper's Figs. 8, 10, 12 and 14."""
import math

import numpy as np

import paper_values as pv
from analysis_001 import is_captive
from content import Figure
from plotting import case_label, new_figure, no_data, save, stop_line
from runs import rpm_columns

PAPER_FIGURE = {"001_flu_stop": "Fig. 8 (FLU stop)",
                "001_flu_fll_stop_limited": "the 0-4000 rpm counterpart of Fig. 12 (FLU-FLL stop, limited; "
                                            "the paper shows its path in Fig. 10)",
                "001_flu_fll_stop_unlimited": "Fig. 12 (FLU-FLL stop, no limit)"}
CASE_COLOR = {"001_flu_stop": "C0", "001_flu_fll_stop_limited": "C3", "001_flu_fll_stop_unlimited": "C2"}
ROTOR_STYLE = {r: (f"C{i // 2}", "-" if i % 2 == 0 else "--") for i, r in enumerate(pv.ROTORS_001)}


def rpm_attitude(case, m, out_dir):
    fig, (top, bottom) = new_figure(2, 1, (10, 7), sharex=True)
    c, traj = case.control, case.trajectory
    if c is None:
        no_data(top)
    else:
        for rotor, col in rpm_columns(c).items():
            color, ls = ROTOR_STYLE.get(rotor, ("k", "-"))
            top.plot(c["time_s"], c[col], color=color, ls=ls, lw=1, label=rotor)
        top.legend(ncol=4, fontsize=8)
    if traj is None:
        no_data(bottom)
    else:
        for key, label in (("roll_deg", "roll"), ("pitch_deg", "pitch"), ("yaw_deg", "yaw")):
            bottom.plot(traj["time_s"], traj[key], lw=1, label=label)
        bottom.legend(fontsize=8)
    for ax in (top, bottom):
        stop_line(ax, m["stop"])
    top.set(ylabel="rotor speed [rpm]", title=case_label(case, case.name))
    bottom.set(xlabel="time t [s]", ylabel="angle [deg]")
    name = f"fig_rpm_attitude_{case.name}.png"
    save(fig, out_dir, name)
    return Figure(name, f"{case.name}: commanded speeds of the eight rotors (control.csv) and roll, pitch and yaw "
                        "(trajectory.csv) vs time; dashed: the stop. Corresponds to paper "
                        f"{PAPER_FIGURE.get(case.name, 'Figs. 8 and 12')}. "
                        "Rotors of one coaxial pair share a colour (upper solid, lower dashed).")


def paths(cases, metrics, out_dir):
    fig, (ax,) = new_figure(1, 1, (8, 5.5))
    drawn = False
    for case in cases:
        traj, m = case.trajectory, metrics[case.name]
        if traj is None:
            continue
        color = CASE_COLOR.get(case.name, "k")
        ax.plot(traj["z_m"], traj["y_m"], color=color, label=case_label(case, case.name))
        if m["stop"] is not None:
            t = traj["time_s"]
            ax.plot(np.interp(m["stop"], t, traj["z_m"]), np.interp(m["stop"], t, traj["y_m"]), "o", color=color)
        ax.plot(traj["z_m"][-1], traj["y_m"][-1], "x", color=color)
        drawn = True
    ax.axhline(0, color="0.3", lw=0.8)
    ax.set(xlabel="z [m] (starboard)", ylabel="altitude y [m]")
    if drawn:
        ax.legend(fontsize=8)
    else:
        no_data(ax)
    save(fig, out_dir, "fig10_yz_path.png")
    return Figure("fig10_yz_path.png", "Path in the y-z plane (z starboard, y up) of the three stop cases (paper "
                                       "Fig. 10 shows it for the limited FLU-FLL stop); circles: the stop; crosses: "
                                       "the end of the run; the line y = 0 is the ground.")


def altitude(cases, metrics, out_dir):
    fig, (ax,) = new_figure(1, 1, (9, 4.5))
    for case in cases:
        if case.trajectory is None:
            continue
        color = CASE_COLOR.get(case.name, "k")
        ax.plot(case.trajectory["time_s"], case.trajectory["y_m"], color=color, label=case_label(case, case.name))
        stop = metrics[case.name]["stop"]
        if stop is not None:
            ax.axvline(stop, color=color, ls="--", lw=0.8)
    ax.axhline(0, color="0.3", lw=0.8)
    ax.set(xlabel="time t [s]", ylabel="altitude y [m]")
    ax.legend(fontsize=8)
    save(fig, out_dir, "altitude.png")
    return Figure("altitude.png", "Altitude vs time of the three stop cases (target 0.5 m, 001 §3.3); dashed: the "
                                  "stop. The altitude reaching 0 m counts as a crash.")


def lift_vs_rpm(cases, metrics, out_dir):
    points = sorted((metrics[c.name]["rpm"], metrics[c.name]["thrust"]) for c in cases
                    if is_captive(c) and math.isfinite(metrics[c.name]["thrust"]))
    if not points:
        return None
    rpm, lift = np.array(points).T
    fig, (ax,) = new_figure(1, 1, (8, 5))
    for mask, label, color in ((rpm >= 0, "forward rotation", "C0"), (rpm < 0, "reverse rotation", "C3")):
        if mask.any():
            ax.plot(rpm[mask], lift[mask], "o-", color=color, label=label)
    ax.axhline(0, color="0.3", lw=0.8)
    ax.axvline(0, color="0.3", lw=0.8)
    ax.set(xlabel="rotor speed [rpm]", ylabel="lift (rotor thrust) [N]", xlim=(-4200, 4200))
    ax.legend()
    save(fig, out_dir, "fig14_lift_vs_rpm.png")
    return Figure("fig14_lift_vs_rpm.png", "Lift of one captive rotor vs rotor speed, forward and reversed "
                                           "(paper Fig. 14): per 001_captive_rotor_lift_* case the mean thrust of the "
                                           "spinning rotor (rotor_loads.csv) and its mean rpm (control.csv) over the "
                                           "last half of the run.")


def draw(cases, metrics, out_dir):
    stops = [c for c in cases if not is_captive(c)]
    figures = [rpm_attitude(c, metrics[c.name], out_dir) for c in stops]
    figures += [paths(stops, metrics, out_dir), altitude(stops, metrics, out_dir),
                lift_vs_rpm(cases, metrics, out_dir)]
    return [f for f in figures if f is not None]
