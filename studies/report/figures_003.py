"""Figures of study 003, drawn like the paper's Figs. 8, 10, 11, 13 and 14 and Table 4."""
import math

import numpy as np

import paper_values as pv
from analysis_003 import by_wind, forward_speed_km_h
from content import Figure
from plotting import case_label, new_figure, no_data, save, wind_color
from runs import rpm_columns


def _label(case, wind):
    return case_label(case, f"{wind} km/h")


def speed(cases, metrics, out_dir):
    fig, axes = new_figure(1, 2, (12, 4.5), sharey=True)
    for ax, mode, title in zip(axes, ("accelerating", "constant_speed"),
                               ("(a) accelerating turn", "(b) constant-speed turn")):
        group = by_wind(cases, metrics, mode)
        drawn = False
        for w in sorted(group):
            case, m = group[w]
            if case.trajectory is None:
                continue
            ax.plot(case.trajectory["time_s"], forward_speed_km_h(case.trajectory), color=wind_color(w),
                    label=_label(case, w))
            if m["turn_start"] is not None:
                ax.plot(m["turn_start"], np.interp(m["turn_start"], case.trajectory["time_s"],
                                                   forward_speed_km_h(case.trajectory)), "o", color=wind_color(w), ms=4)
            drawn = True
        ax.axhline(pv.TARGET_SPEED_KM_H, color="0.4", ls="--", lw=0.8)
        ax.set(title=title, xlabel="time t [s]")
        if drawn:
            ax.legend(title="headwind", fontsize=8)
        else:
            no_data(ax)
    axes[0].set_ylabel("forward speed √(vx²+vz²) [km/h]")
    save(fig, out_dir, "fig8_forward_speed.png")
    return Figure("fig8_forward_speed.png",
                  "Forward speed vs time for the seven headwinds, (a) accelerating and (b) constant-speed turns "
                  "(paper Fig. 8). Forward speed = horizontal ground speed √(vx²+vz²) from trajectory.csv; dots "
                  "mark the start of the turn (within 2 km/h of 60 km/h, dashed).")


def fx(cases, metrics, out_dir):
    fig, (ax,) = new_figure(1, 1, (9, 4.5))
    group = by_wind(cases, metrics, "accelerating")
    drawn = False
    for w in sorted(group):
        case, m = group[w]
        if case.control is None:
            continue
        c = case.control
        # Forward flight, and at least the averaging window should the turn start within it.
        end = max(m["turn_start"] if m["turn_start"] is not None else c["time_s"][-1], pv.AVERAGE_WINDOW_S[1] + 0.5)
        keep = c["time_s"] <= end
        ax.plot(c["time_s"][keep], c["fx_n"][keep], color=wind_color(w), lw=0.8, label=_label(case, w))
        if m["turn_start"] is not None:
            ax.plot(m["turn_start"], np.interp(m["turn_start"], c["time_s"], c["fx_n"]), "o", color=wind_color(w))
        drawn = True
    ax.axvspan(*pv.AVERAGE_WINDOW_S, color="0.9", zorder=0, label="4–8 s (Table 4 means)")
    ax.set(xlabel="time t [s]", ylabel="Fx, inertial x [N]")
    if drawn:
        ax.legend(title="headwind", fontsize=8)
    else:
        no_data(ax)
    save(fig, out_dir, "fig10_fx.png")
    return Figure("fig10_fx.png",
                  "Force Fx along x during forward flight, accelerating runs, up to the start of the turn (dots) or "
                  "8.5 s if the turn starts earlier (paper Fig. 10). Fx is control.csv fx_n, the measured "
                  "aerodynamic force on the aircraft (body and rotors) in inertial axes; the grey band is the 4–8 s "
                  "window of Table 4.")


def track(cases, metrics, out_dir, mode, paper_fig):
    fig, (ax,) = new_figure(1, 1, (8, 6.5))
    group = by_wind(cases, metrics, mode)
    drawn = False
    for w in sorted(group):
        case, m = group[w]
        if case.trajectory is None:
            continue
        t, x, z = case.trajectory["time_s"], case.trajectory["x_m"], case.trajectory["z_m"]
        travel = m["z_travel"]
        extra = f", −z {travel:.1f} m" if math.isfinite(travel) else ""
        ax.plot(x, z, color=wind_color(w), label=_label(case, w) + extra)
        for when, marker in ((m["turn_start"], "o"), (m["turn_end"], "s")):
            if when is not None:
                ax.plot(np.interp(when, t, x), np.interp(when, t, z), marker, color=wind_color(w), ms=5)
        drawn = True
    ax.set(xlabel="x [m]", ylabel="z [m]", aspect="equal")
    if drawn:
        ax.legend(title="headwind", fontsize=8)
    else:
        no_data(ax)
    name = f"fig{paper_fig}_track_{mode}.png"
    save(fig, out_dir, name)
    label = "accelerating" if mode == "accelerating" else "constant-speed"
    return Figure(name, f"Flight path seen from above (x horizontal, z vertical), {label} turn, seven headwinds "
                        f"(paper Fig. {paper_fig}). Circles: turn start (30° roll commanded); squares: turn end "
                        "(yaw beyond 90°). −z travel = z at the turn start − z at the turn end.")


def rpm_turn(cases, metrics, out_dir):
    group = by_wind(cases, metrics, "constant_speed")
    winds = sorted(group)
    cols = 2
    nrows = max(1, math.ceil(len(winds) / cols))
    fig, axes = new_figure(nrows, cols, (12, 2.6 * nrows + 0.6), sharey=True)
    for ax in axes[len(winds):]:
        ax.set_visible(False)
    for ax, w in zip(axes, winds):
        case, m = group[w]
        c = case.control
        ax.set_title(_label(case, w), fontsize=9)
        if c is None or m["turn_start"] is None:
            no_data(ax, "not run" if case.status == "not_run" else "no turn in the data")
            continue
        end = m["turn_end"] if m["turn_end"] is not None else c["time_s"][-1]
        keep = (c["time_s"] >= m["turn_start"] - 0.5) & (c["time_s"] <= end + 0.5)
        for rotor, col in rpm_columns(c).items():
            ax.plot(c["time_s"][keep], c[col][keep], lw=0.8, label=rotor)
        ax.axvline(m["turn_start"], color="0.4", ls="--", lw=0.8)
        if m["turn_end"] is not None:
            ax.axvline(m["turn_end"], color="0.4", ls=":", lw=0.8)
        ax.set(xlabel="time t [s]", ylabel="rotor speed [rpm]")
    handles, labels = next((ax.get_legend_handles_labels() for ax in axes if ax.lines), ([], []))
    fig.legend(handles, labels, loc="upper center", ncol=len(labels) or 1, fontsize=8)
    save(fig, out_dir, "fig14_rpm_turn.png", top=1 - 0.5 / fig.get_figheight())
    return Figure("fig14_rpm_turn.png",
                  "Commanded rotor speeds of the eight rotors through the constant-speed turn, one panel per "
                  "headwind, from 0.5 s before the turn start (dashed) to 0.5 s after its end (dotted) "
                  "(paper Fig. 14; control.csv <ROTOR>.rpm).")


def forces_vs_wind(cases, metrics, out_dir):
    fig, (ax,) = new_figure(1, 1, (8, 4.5))
    group = by_wind(cases, metrics, "accelerating")
    winds = sorted(group)
    for key, table_key, label, color in (("T_sin_theta", "T_sin_theta_n", "T sin θ", "C0"),
                                         ("fx", "fx_n", "Fx", "C1"), ("drag", "drag_n", "F (eq. 6)", "C2")):
        paper = pv.TABLE4[table_key]
        ax.plot(list(paper), list(paper.values()), "o--", color=color, mfc="none", label=f"{label} paper")
        ax.plot(winds, [group[w][1][key] for w in winds], "s-", color=color, label=f"{label} flightsim")
    ax.set(xlabel="headwind [km/h]", ylabel="mean force over 4–8 s [N]")
    ax.legend(fontsize=8, ncol=3)
    save(fig, out_dir, "table4_forces_vs_wind.png")
    return Figure("table4_forces_vs_wind.png",
                  "Table 4 drawn: mean T sin θ, Fx and body drag F = T sin θ − Fx (eq. 6) over 4–8 s per headwind, "
                  "paper (open circles) and flightsim accelerating runs (squares). T is the sum of the rotor "
                  "thrusts in rotor_loads.csv, θ = −pitch_deg.")


def draw(cases, metrics, out_dir):
    return [speed(cases, metrics, out_dir), fx(cases, metrics, out_dir),
            track(cases, metrics, out_dir, "accelerating", 11), track(cases, metrics, out_dir, "constant_speed", 13),
            rpm_turn(cases, metrics, out_dir), forces_vs_wind(cases, metrics, out_dir)]
