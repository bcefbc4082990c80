#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Cyclic pitch on resolved blades (issue 20): one SD-03 rotor (FLU, spin +1 about +y) alone on a
# small mesh in hover, once with 3 deg of cyclic_longitudinal (theta = theta0 + 3 deg sin psi,
# psi 0 aft, growing with the rotation, as the actuator disk reads it) and once with 3 deg of
# cyclic_lateral (cos psi). The blades are rigid (no flapping), so the cyclic moves the thrust
# line off the hub rather than tilting the disk. Quasi-steady blade-element theory without the
# inflow's first harmonic gives the hub moment M = (B / 2) int r (rho / 2) (Omega r)^2 c a dr
# (spin theta1s e1 - theta1c e2), e1 aft, e2 = axis x e1, a = 2 pi. Measured (2 to 6 revolutions
# alike): 0.47 times that, turned 46 deg against the rotation (the lift peaks before the pitch:
# the swirling wake's downwash lags the load); a sign or a quarter-turn slip in the azimuth would
# turn it by 90 deg or more. Checked: each within 60 deg of the theory's direction, the two
# cases' turns within 15 deg of each other, 0.3 to 1.2 times the size.
#   resolved_cyclic_moment.sh SPIN_BIN AIRCRAFT OUT_DIR
set -euo pipefail
spin=$1 aircraft=$2 out=$3
rm -rf "$out" "$out"_*.json
for cyclic in longitudinal lateral; do
  mpirun -np 2 --oversubscribe "$spin" "$aircraft" --rotor FLU --pitch-zones --cyclic-$cyclic-deg 3 \
    --blade-size-m 0.025 --interface-size-m 0.14 --revolutions 2 --steps-per-rev 36 --output-every 100000 \
    --start slipstream --out "$out/$cyclic" | tail -n 1 > "$out"_$cyclic.json
done
/usr/bin/python3 - "$out"_longitudinal.json "$out"_lateral.json <<'PY'
import json, math, sys
B, R, cut, c0, c1, rpm, rho, a = 3, 0.8, 0.15, 0.10, 0.05, 1930.0, 1.225, 2 * math.pi  # configs/aircraft/sd03_octorotor.yaml
omega = rpm * 2 * math.pi / 60
n = 400
integral = 0.0
for i in range(n):
    s = (i + 0.5) / n
    rr = R * (cut + (1 - cut) * s)
    integral += rr * 0.5 * rho * (omega * rr) ** 2 * (c0 + (c1 - c0) * s) * a * R * (1 - cut) / n
spin, e1, e2 = 1, (-1.0, 0.0, 0.0), (0.0, 0.0, 1.0)  # FLU spins +1 about +y; e2 = y x e1
ok, turns = True, []
for path in sys.argv[1:]:
    r = json.load(open(path))
    th1c, th1s = math.radians(r["cyclic_lateral_deg"]), math.radians(r["cyclic_longitudinal_deg"])
    want = [B / 2 * integral * (spin * th1s * e1[k] - th1c * e2[k]) for k in range(3)]
    got = r["last_revolution_hub_moment_nm"]
    # Turn from the theory's direction to the measured one, positive with the rotation (about +y).
    turn = math.degrees(math.atan2(want[2] * got[0] - want[0] * got[2], want[0] * got[0] + want[2] * got[2]))
    ratio = math.hypot(got[0], got[2]) / math.hypot(want[0], want[2])
    turns.append(turn)
    print(f"theta1s {r['cyclic_longitudinal_deg']:.0f} deg, theta1c {r['cyclic_lateral_deg']:.0f} deg: hub moment "
          f"(x, z) = ({got[0]:.2f}, {got[2]:.2f}) N m; blade-element theory ({want[0]:.2f}, {want[2]:.2f}) N m: "
          f"turned {turn:+.1f} deg, {ratio:.2f} times its size (thrust {r['last_revolution_thrust_n']:.1f} N, thrust line "
          f"{100 * math.hypot(got[0], got[2]) / r['last_revolution_thrust_n']:.1f} cm off the hub)")
    ok = ok and abs(turn) < 60.0 and 0.3 <= ratio <= 1.2
ok = ok and abs(turns[0] - turns[1]) < 15.0
sys.exit(0 if ok else 1)
PY
