#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The tiltrotor's 000 descent with resolved blades that pitch (issue 20), as a user flies it:
# configs/studies/000_descent_004.yaml at its resolved tier (V-22-like, coarse, blades in pitch
# zones, 4e-4 s steps, 8 inner iterations), on 2 ranks, released already descending at
# 0.04 x the speed of sound (the captive trim before it takes thousands of steps), for STEPS
# steps: the descent rate holds within 5 % over every step and the tiltrotor law's collective,
# acting on the blades, falls by more than 0.3 deg as the aircraft slows. Measured over 100 steps: the rate 3.1 %
# slow by the end, collective 13.60 -> 12.93 deg. Released into still air, the rotors see the
# whole descent speed as upflow (no wake has built up its induced velocity yet): 180 kN each
# against the 106 kN of half the weight, which slows the descent; flown from a trimmed hover,
# as the study does, the rate would be held from a developed wake.
#   resolved_descent_start.sh FLIGHTSIM_BIN STUDY_FILE OUT_DIR [STEPS]
set -euo pipefail
flightsim=$1 study=$2 out=$3 steps=${4:-100}
rm -rf "$out"
"$flightsim" run "$study" --tier resolved --set solver.ranks=2 --set 'initial.velocity_m_s=[0, -13.6116, 0]' \
  --set 'mission.phases=[{name: descent, kind: descent, descent_rate_mach: 0.04, attitude_deg: {roll: 0, yaw: 0, pitch: 0}}]' \
  --set "time.duration_s=$(/usr/bin/python3 -c "print($steps * 4e-4)")" --set output.video=false --quiet --out "$out"
/usr/bin/python3 - "$out" <<'PY'
import csv, sys
out = sys.argv[1]
rows = list(csv.DictReader(open(f"{out}/trajectory.csv")))
control = list(csv.DictReader(open(f"{out}/control.csv")))
want = -0.04 * 340.29
worst = max(abs(float(r["vy_m_s"]) / want - 1.0) for r in rows)
collective = [float(c["left.collective_rad"]) for c in control]
print(f"{len(rows) - 1} steps of descent with resolved blades: descent rate within {100 * worst:.2f} % of "
      f"{-want:.2f} m/s; collective {collective[0] * 57.29578:.3f} -> {collective[-1] * 57.29578:.3f} deg")
falls = collective[-1] < collective[0] - 0.3 / 57.29578
sys.exit(0 if worst <= 0.05 and len(rows) > 1 and falls else 1)
PY
