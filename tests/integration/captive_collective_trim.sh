#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# A captive trim by collective with resolved blades that pitch (issue 20): one SD-03 rotor
# (FLU) alone on a small mesh, started at 7 deg collective and trimmed each step to 280 N
# (flightsim_spin --trim-thrust-n, 2 ranks, 4 revolutions): over the last revolution the thrust
# is within 3 % of the target and the collective moves by less than 0.25 deg.
#   captive_collective_trim.sh SPIN_BIN AIRCRAFT OUT_DIR
set -euo pipefail
spin=$1 aircraft=$2 out=$3
rm -rf "$out"
mpirun -np 2 --oversubscribe "$spin" "$aircraft" --rotor FLU --pitch-zones --collective-deg 7 --trim-thrust-n 280 \
  --blade-size-m 0.025 --interface-size-m 0.14 --revolutions 4 --steps-per-rev 36 --output-every 100000 \
  --start slipstream --out "$out" | tail -n 1 > "$out.json"
/usr/bin/python3 - "$out.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
t, target, dth = r["last_revolution_thrust_n"], r["trim_thrust_n"], r["collective_change_last_revolution_deg"]
print(f"trimmed to {target:.0f} N: {t:.1f} N over the last revolution ({100 * (t / target - 1):+.2f} %), "
      f"collective {r['collective_deg']:.3f} deg, moved {dth:+.3f} deg in the last revolution")
sys.exit(0 if abs(t / target - 1.0) <= 0.03 and abs(dth) < 0.25 else 1)
PY
