#!/usr/bin/env python3
"""compare_runs.py RUN REF [RUN ...]: how far flights are from a reference flight, as JSON.

Reads each run folder's trajectory.csv and rotor_loads.csv (the same steps) and prints, per
run: the largest position and attitude differences over the flight, and the rotor thrust
and torque differences (largest over the rotors and steps, and the rms of the total thrust),
each relative to the reference's rms value. Used to judge an inner-solver setting against a
run with (more nearly) converged inner iterations (issue 25)."""
import csv
import json
import math
import sys


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def rms(v):
    return math.sqrt(sum(x * x for x in v) / len(v))


def compare(run, ref):
    t, r = read(f"{run}/trajectory.csv"), read(f"{ref}/trajectory.csv")
    n = min(len(t["step"]), len(r["step"]))
    pos = max(math.dist((t["x_m"][i], t["y_m"][i], t["z_m"][i]), (r["x_m"][i], r["y_m"][i], r["z_m"][i])) for i in range(n))
    att = max(max(abs(t[k][i] - r[k][i]) for k in ("roll_deg", "pitch_deg", "yaw_deg")) for i in range(n))
    lt, lr = read(f"{run}/rotor_loads.csv"), read(f"{ref}/rotor_loads.csv")
    n = min(n, len(lt["step"]), len(lr["step"]))
    rotors = sorted({k[: -len("_thrust_n")] for k in lr if k.endswith("_thrust_n")})
    out = {"steps": n, "max_position_diff_m": pos, "max_attitude_diff_deg": att}
    for quantity in ("thrust_n", "torque_nm"):
        keys = [f"{name}_{quantity}" for name in rotors]
        scale = rms([v for k in keys for v in lr[k][:n]])
        worst = max(abs(lt[k][i] - lr[k][i]) for k in keys for i in range(n))
        out[f"max_rotor_{quantity.split('_')[0]}_diff_rel"] = worst / scale
    total = lambda loads, i: sum(loads[f"{name}_thrust_n"][i] for name in rotors)
    out["rms_total_thrust_diff_rel"] = rms([total(lt, i) - total(lr, i) for i in range(n)]) / rms(
        [total(lr, i) for i in range(n)])
    return out


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    ref = sys.argv[2]
    runs = [sys.argv[1]] + sys.argv[3:]
    print(json.dumps({"reference": ref, "runs": {run: compare(run, ref) for run in runs}}, indent=1))
