#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Caradonna & Tung's model rotor in hover against the experiment (issue 23, NASA TM-81232:
# 8 deg collective, 1250 rpm): flightsim_spin turns the resolved rotor captive on 2 ranks from
# the momentum-theory slipstream for 8 revolutions of 60 steps with the resolved-blade scheme
# (node gradients unlimited after a first-order revolution, the leading edge meshed to 0.02 c
# with 24 elements a turn, LU-SGS x 8). Over the last revolution: C_T within CT_TOL of the
# measured 0.00459, and each of Table 17's five stations' section normal-force coefficient
# within SECTION_TOL of the measured C_L (sections.csv's strips, interpolated to the station).
#   caradonna_tung_hover.sh SPIN_BIN AIRCRAFT DATA_JSON OUT_DIR PRESET CT_TOL SECTION_TOL
set -euo pipefail
spin=$1 aircraft=$2 data=$3 out=$4 preset=$5 ct_tol=$6 section_tol=$7
rm -rf "$out"
mpirun -np 2 --oversubscribe "$spin" "$aircraft" --rotor CT --preset "$preset" --start slipstream \
  --revolutions 8 --steps-per-rev 60 --output-every 100000 --inner-solver lusgs --inner 8 \
  --gradients nodes --reconstruction unlimited --first-order-revolutions 1 \
  --blade-min-size-m 0.0038 --blade-curvature-points 24 --out "$out" | tail -n 1 > "$out.json"
/usr/bin/python3 - "$out.json" "$out/sections.csv" "$data" "$ct_tol" "$section_tol" <<'PY'
import csv, json, math, sys
run = json.load(open(sys.argv[1]))
rows = list(csv.DictReader(open(sys.argv[2])))
ref = json.load(open(sys.argv[3]))
ct_tol, section_tol = float(sys.argv[4]), float(sys.argv[5])
# The radius from the strips (r over r/R); chord and blades as configs/aircraft/caradonna_tung.yaml
# has them; the solver's reference density.
R = float(rows[0]["r_m"]) / float(rows[0]["r_over_r"])
rho, c, blades = 1.247, 0.1905, 2
theta = math.radians(ref["condition"]["collective_deg"])
omega = ref["condition"]["rpm"] * math.pi / 30.0
area = math.pi * R * R
ct = run["last_revolution_thrust_n"] / (rho * area * (omega * R) ** 2)
cq = run["last_revolution_torque_nm"] / (rho * area * (omega * R) ** 2 * R)
ok = abs(ct / ref["thrust_coefficient"] - 1.0) <= ct_tol
print(f"C_T {ct:.5f} against the measured {ref['thrust_coefficient']} ({100 * (ct / ref['thrust_coefficient'] - 1):+.1f} %,"
      f" allowed {100 * ct_tol:.0f} %); C_Q {cq:.6f}, figure of merit {ct ** 1.5 / (math.sqrt(2.0) * cq):.3f};"
      f" {run['cells']} cells, {run['s_per_step']} s a step")
# A strip's force normal to the chord (pitched theta nose up): thrust cos theta plus the in-plane
# force (torque / r, against the rotation) sin theta, over the blades' local dynamic pressure.
def normal_coefficient(row):
    r = float(row["r_m"])
    normal = float(row["thrust_n_per_m"]) * math.cos(theta) + float(row["torque_nm_per_m"]) / r * math.sin(theta)
    return normal / (blades * 0.5 * rho * (omega * r) ** 2 * c)
x = [float(row["r_over_r"]) for row in rows]
for station in ref["sections"]:
    s = station["r_over_r"]
    j = max(i for i in range(len(x) - 1) if x[i] <= s)
    w = (s - x[j]) / (x[j + 1] - x[j])
    cn = (1.0 - w) * normal_coefficient(rows[j]) + w * normal_coefficient(rows[j + 1])
    dev = cn / station["c_l"] - 1.0
    ok = ok and abs(dev) <= section_tol
    print(f"  r/R {s:.2f}: c_n {cn:.4f} against the measured {station['c_l']:.4f} ({100 * dev:+.1f} %,"
          f" allowed {100 * section_tol:.0f} %)")
sys.exit(0 if ok else 1)
PY
