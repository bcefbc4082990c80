"""The reference papers' numbers and the rules that judge flightsim against them.

Every number a report compares with a paper lives here, with the section, figure or table
it comes from. The papers are /work/shared/reference/000_*.txt (tiltrotor descent),
001_*.txt (octorotor rotor stop) and 003_*.txt (octorotor forward flight and turns in wind).
"""

# --- Verdict rules (all studies) -----------------------------------------------------------
# A number is "reproduced" when flightsim is within 10 % of the paper's value (relative to
# the paper's value, also for numbers that are themselves percentages); otherwise the verdict
# says by how much it differs. Qualitative outcomes are judged by the measurable criterion
# written into their row (thresholds below, per study).
RELATIVE_TOLERANCE = 0.10

C_INF_M_S = 340.29  # characteristic velocity, the speed of sound (000 §3.2, 001 Table 2, 003 Table 1)

# --- 000: V-22-like tiltrotor, vertical descent at 0.02 and 0.04 c_inf -----------------------
PAPER_000 = "Descending Flight Simulation of Tiltrotor Aircraft at Different Descent Rates (ICCS 2020)"
CASES_000 = ["000_descent_002", "000_descent_004"]
DESCENT_RATE_MACH = {"000_descent_002": 0.02, "000_descent_004": 0.04}  # §3.2 (1340 and 2680 ft/min)
REFERENCE_LENGTH_M = 17.48  # §3.1, L of t* = t c_inf / L; the scenario's value is used when present
PITCH_ONSET_T_STAR = 300.0  # §4.1 / Fig. 9: "in both cases, pitch angles start to change around t = 300"
# §4.1 gives no pitch magnitudes (Fig. 9 is not in the extracted text); the outcomes are
# judged by these thresholds on the pitch history of the descent (from release to the end):
PITCH_ONSET_DEG = 1.0     # onset: first time |pitch - pitch at release| exceeds this
DRIFT_UPSET_DEG = 5.0     # the drift note: the horizontal speed when |roll| or |pitch| first passes this
STABLE_MAX_PITCH_DEG = 5.0  # 0.02: "slightly disturbs ... no significant change overall"
GROWTH_DEG = 0.5          # growth G = max |dpitch| over the last quarter of the descent minus
                          # that over the third quarter; G > this means "still increasing"
DESCENT_SETTLED_FRACTION = 0.5  # descent rate judged over the last half of the descent phase
# §4.2, Figs. 10-11: at 0.02 "downwash is blown down from left and right proprotors" throughout;
# at 0.04 "the downwash ... disappeared". Measured as the disks' mean inflow (rotor_loads.csv,
# relative to the rotor, downwards) over the last half of the descent against its mean over
# the last second before release (the trimmed hover): kept at or above this fraction, gone below.
DOWNWASH_KEPT_FRACTION = 0.5
DOWNWASH_WINDOW_S = 1.0  # running mean of a disk's inflow for 'kept throughout' (smooths the ring's fluctuation)

# --- 001: SD-03-like octorotor, sudden rotor stop ----------------------------------------------
PAPER_001 = "Numerical simulation of the octorotor flying car in sudden rotor stop"
CASES_001 = ["001_flu_stop", "001_flu_fll_stop_limited", "001_flu_fll_stop_unlimited"]
CAPTIVE_LIFT_PREFIX = "001_captive_rotor_lift_"  # optional cases for Fig. 14
ROTORS_001 = ["FLU", "FLL", "FRU", "FRL", "RLU", "RLL", "RRU", "RRL"]  # §4, Fig. 7
FLU_PITCH_TILT_DEG = 4.0  # §4.1 / Fig. 8: "there is a 4[deg] tilt of the pitch angle"
# §4.1: after the FLU stop "FLL ... increasing its rotation speed ... the rotor speeds of FRL
# and RLL increased, and the rotor speed of RRL decreased" (+1 up, -1 down).
FLU_STOP_RPM_CHANGES = {"FLL": +1, "FRL": +1, "RLL": +1, "RRL": -1}
REVERSING_PAIR = ["RRU", "RRL"]  # §4.3 / Fig. 12: the diagonal pair turns in reverse
REVERSAL_WITHIN_S = 0.5   # "as soon as the rotation of FLU-FLL stops": first rpm < 0 within this
RPM_LIMITS = (0.0, 4000.0)  # §4.3: the limited case keeps 0-4000 rpm
# Recovered / crashed (§4.1-4.3 "maintain ... attitude and altitude without crashing",
# "could not maintain altitude ... crashed while rotating"): the altitude is y (m, up).
SETTLE_S = 0.5            # "at the end" = the last 0.5 s of the run
RECOVERED_ATTITUDE_DEG = 15.0  # recovered: altitude > 0 throughout and |roll|,|pitch| < this at the end
DIVERGED_ATTITUDE_DEG = 60.0   # crashed: altitude reaches 0, or |roll| or |pitch| exceeds this
RPM_BEFORE_STOP_S = 0.2   # rotor speed before the stop: mean over the last 0.2 s of hover

# --- 003: SD-03-like octorotor, forward flight and turns in headwind ---------------------------
PAPER_003 = "Effects of wind on forward and turning flight of flying cars using computational fluid dynamics"
WINDS_KM_H = [0, 10, 20, 30, 40, 50, 60]  # §3.1, Table 2
CASES_003 = [f"003_{mode}_turn_headwind_{w:02d}kmh" for mode in ("accelerating", "constant_speed")
             for w in WINDS_KM_H]
TARGET_SPEED_KM_H = 60.0  # §3.1 (2)
SPEED_WITHIN_KM_H = 2.0   # §3.1 (3): the turn starts within 2 km/h of the target speed
AVERAGE_WINDOW_S = (4.0, 8.0)  # §4.1: Table 4 averages over 4-8 s
# Table 4: means over 4-8 s per headwind v [km/h]: T sin(theta), Fx and F = T sin(theta) - Fx (eq. 6).
TABLE4 = {
    "T_sin_theta_n": {0: 1115, 10: 1101, 20: 1086, 30: 1070, 40: 1057, 50: 1046, 60: 1039},
    "fx_n": {0: 766, 10: 723, 20: 684, 30: 652, 40: 620, 50: 587, 60: 552},
    "drag_n": {0: 349, 10: 378, 20: 402, 30: 419, 40: 436, 50: 459, 60: 487},
}
# Table 5: wind force F_wind,i = F_i - F_0 (eq. 8; the table's header says F_x) and its rate of
# increase from F_wind,10 [%]. The 0.0 % at 10 km/h is 0 by definition and is not compared.
TABLE5_WIND_FORCE_N = {10: 28.9, 20: 52.2, 30: 69.4, 40: 87.1, 50: 110, 60: 137}
TABLE5_RATE_PCT = {20: 80.6, 30: 140, 40: 201, 50: 281, 60: 374}
FX_CHANGE_60_PCT = -26.8  # §4.1: "Fx ... is reduced by 26.8 % due to the headwind" (Table 4's
                          # rounded values give -27.9 %; the text's number is compared)
WIND_PRESSURE_60_PA = 56.6  # §4.1: F_wind,60 on "a projected area of 2.42 m^2"
PROJECTED_AREA_M2 = 2.42
# §4.2 / Fig. 11: travel along -z "after turning": 120 m without wind, 72.4 m at 60 km/h, 39.7 % less.
# Measured as z at the turn's start (the roll command) minus z where the turn ends (yaw > 90 deg).
Z_TRAVEL_M = {0: 120.0, 60: 72.4}
Z_TRAVEL_REDUCTION_60_PCT = 39.7
# §4.3: the constant-speed turn shows "no difference in the distance traveled in the negative
# direction of the z-axis" from the accelerating one: judged as within RELATIVE_TOLERANCE per wind.
# §4.3 / Fig. 14 (constant-speed turn): rpm amplitude through the turn smaller than without wind
# at 20-60 km/h, larger at 10 km/h. Amplitude = max over rotors of (max - min rpm) in the turn phase.
RPM_AMPLITUDE_SMALLER_KM_H = [20, 30, 40, 50, 60]
RPM_AMPLITUDE_LARGER_KM_H = [10]
