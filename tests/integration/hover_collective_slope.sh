#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Resolved blades that pitch (issue 20): one SD-03 rotor (FLU) alone, each blade in its pitch
# zone, in hover at two collectives through flightsim_spin (2 ranks, from the momentum-theory
# slipstream); the thrust's rise over the last revolution, (T(b) - T(a)), within 15 % of
# blade-element momentum theory's rise for the same blades.
#   hover_collective_slope.sh SPIN_BIN AIRCRAFT OUT_DIR [a_deg b_deg revolutions inner]
set -euo pipefail
spin=$1 aircraft=$2 out=$3 a=${4:-7} b=${5:-11} revs=${6:-12} inner=${7:-8}
rm -rf "$out"
mkdir -p "$out"
for c in "$a" "$b"; do
  mpirun -np 2 --oversubscribe "$spin" "$aircraft" --rotor FLU --pitch-zones --collective-deg "$c" \
    --out "$out/collective_$c" --revolutions "$revs" --steps-per-rev 60 --inner "$inner" --output-every 100000 \
    --start slipstream | tail -n 1 > "$out/collective_$c.json"
done
/usr/bin/python3 - "$out/collective_$a.json" "$out/collective_$b.json" "$a" "$b" <<'PY'
import json, sys
lo, hi = (json.load(open(p)) for p in sys.argv[1:3])
a, b = sys.argv[3:5]
rise = hi["last_revolution_thrust_n"] - lo["last_revolution_thrust_n"]
bemt = hi["bemt_thrust_n"] - lo["bemt_thrust_n"]
print(f"collective {a} -> {b} deg: resolved thrust {lo['last_revolution_thrust_n']:.1f} -> "
      f"{hi['last_revolution_thrust_n']:.1f} N (rise {rise:.1f} N), BEMT {lo['bemt_thrust_n']:.1f} -> "
      f"{hi['bemt_thrust_n']:.1f} N (rise {bemt:.1f} N): ratio {rise / bemt:.3f}")
sys.exit(0 if abs(rise / bemt - 1.0) <= 0.15 else 1)
PY
