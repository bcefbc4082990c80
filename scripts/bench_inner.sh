#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `flightsim bench inner` (issue 25): the demo flight's wall time and accuracy per inner-solver
# setting, against a flight whose inner iterations are converged.
#  - flown one after another (2 ranks, videos and recording off): the reference, LU-SGS with
#    up to 20 iterations a step (flown again with 40, to show that 20 are converged: what the
#    flight's outcome does when the iterations double), then LU-SGS x2 (the demo's file until
#    2026-12-25),
#    LU-SGS x4, rk2 x4 at CFL 2.5 (the demo's file when issue 25 was filed), LU-SGS x1 with one
#    level of multigrid correction (the demo's file), x1 and x2 with three levels (001's files:
#    x1);
#  - accuracy by scripts/compare_runs.py --phase flu_stop: the demo's phases end on events (the
#    captive trim ends when lift balances weight), so the runs are compared from the rotor
#    stop on, each from its own position there; beside it the trimmed rotor speed, when each
#    phase began, and the stop's outcome (largest roll and pitch, lowest height);
#    every run over the same span after the stop, the shortest any has (the one that stops
#    last: drift grows with the span);
#  - wall time: the launcher's own (summary.json, start-up and meshing excluded);
#  - against the filed setting (rk2 x4), per setting: its wall time as a fraction of rk2 x4's
#    and whether it is at least as near the reference by every measure (position, attitude,
#    largest rotor thrust and total thrust differences, roll and pitch peaks; not the lowest
#    height, which follows where the trim ended in its lift band): issue 25's "the demo in
#    half the time at equal accuracy".
# --quick: 1 s of flight, the reference LU-SGS x4 against the demo file's own setting and x1
# with three multigrid levels (001's files' setting, which broke down by step 19 before the
# levels' smoothing), compared from the start.
# Last line: one JSON object.   scripts/bench_inner.sh BIN_DIR [--quick]
set -euo pipefail
bin="$(cd "${1:?usage: bench_inner.sh BIN_DIR [--quick]}" && pwd)"; shift
here="$(cd "$(dirname "$0")" && pwd)"
scenario="$here/../configs/demo.yaml"
common=(--set output.video=false --set output.record=false)
phase=flu_stop
lusgs="--set solver.euler.inner=lusgs --set solver.euler.cfl=1000 --set solver.euler.multigrid_levels=0"
all_iterations="--set solver.euler.tolerance=1e-6"  # never reached: every iteration flown
settings=(
  "reference_lusgs_20|$lusgs $all_iterations --set solver.euler.max_inner=20"
  "check_lusgs_40|$lusgs $all_iterations --set solver.euler.max_inner=40"
  "lusgs_2|$lusgs --set solver.euler.max_inner=2 --set solver.euler.tolerance=1e-2"
  "lusgs_4|$lusgs --set solver.euler.max_inner=4 --set solver.euler.tolerance=1e-2"
  "rk2_4|--set solver.euler.multigrid_levels=0 --set solver.euler.inner=rk2 --set solver.euler.cfl=2.5 --set solver.euler.max_inner=4 --set solver.euler.tolerance=1e-2"
  "lusgs_1_multigrid_1|$lusgs --set solver.euler.max_inner=1 --set solver.euler.tolerance=1e-2 --set solver.euler.multigrid_levels=1"
  "lusgs_1_multigrid_3|$lusgs --set solver.euler.max_inner=1 --set solver.euler.tolerance=1e-2 --set solver.euler.multigrid_levels=3"
  "lusgs_2_multigrid_3|$lusgs --set solver.euler.max_inner=2 --set solver.euler.tolerance=1e-2 --set solver.euler.multigrid_levels=3"
)
if [ "${1:-}" = "--quick" ]; then
  common+=(--set time.duration_s=1.0)
  phase=spin_up
  settings=("reference_lusgs_4|$lusgs $all_iterations --set solver.euler.max_inner=4"
            "demo_file|--set solver.euler.max_inner=1" "${settings[6]}")
fi
work="$(mktemp -d /tmp/flightsim-bench-inner-XXXXXX)"
trap 'rm -rf "$work"' EXIT
names=()
for entry in "${settings[@]}"; do
  name="${entry%%|*}"; read -r -a sets <<< "${entry#*|}"
  echo "bench inner: flying $name (${sets[*]})" >&2
  if ! "$bin/flightsim" run "$scenario" --quiet --out "$work/$name" "${common[@]}" "${sets[@]}" > "$work/$name.log" 2>&1; then
    echo "bench inner: the $name flight failed; its log:" >&2; tail -20 "$work/$name.log" >&2; exit 1
  fi
  names+=("$name")
done
runs=(); for n in "${names[@]:1}"; do runs+=("$work/$n"); done
python3 "$here/compare_runs.py" --phase "$phase" "${runs[0]}" "$work/${names[0]}" "${runs[@]:1}" > "$work/compare.json"
python3 - "$work" "$phase" "${names[@]}" <<'PY'
import json, sys
work, phase, names = sys.argv[1], sys.argv[2], sys.argv[3:]
compared = json.load(open(f"{work}/compare.json"))["runs"]
summary = lambda n: json.load(open(f"{work}/{n}/summary.json"))
timing = lambda n: json.load(open(f"{work}/{n}/solver_timing.json"))
out = {"benchmark": "inner", "scenario": "configs/demo.yaml", "compared_from_phase": phase, "reference": names[0],
       "settings": {}}
for n in names:
    s, t = summary(n), timing(n)
    entry = {"wall_s": s["wall_s"], "sim_s": s["sim_s"], "inner_iterations_per_step": t["inner_iterations_per_step"],
             "solver_s_per_step": t["solver_s_per_step"]}
    if n != names[0]:
        c = compared[f"{work}/{n}"]
        entry.update({k: c[k] for k in ("max_position_diff_m", "max_attitude_diff_deg", "max_rotor_thrust_diff_rel",
                                        "rms_total_thrust_diff_rel", "trim_rpm_at_phase", "outcome")})
        entry["phase_start_s"] = c["phase_start_s"][phase]
        ref = c["reference_outcome"]
        entry["outcome_diff"] = {k: c["outcome"][k] - ref[k] for k in ref}
        entry["trim_rpm_diff"] = c["trim_rpm_at_phase"] - c["reference_trim_rpm_at_phase"]
    else:  # the reference's own figures, as every comparison carries them
        c = compared[f"{work}/{names[1]}"]
        entry.update({"phase_start_s": c["reference_phase_start_s"][phase], "outcome": c["reference_outcome"],
                      "trim_rpm_at_phase": c["reference_trim_rpm_at_phase"]})
    out["settings"][n] = entry
filed = "rk2_4"
if filed in out["settings"]:
    measures = ("max_position_diff_m", "max_attitude_diff_deg", "max_rotor_thrust_diff_rel", "rms_total_thrust_diff_rel")
    peaks = ("max_abs_roll_deg", "max_abs_pitch_deg")
    def errors(e):
        return [e[k] for k in measures] + [abs(e["outcome_diff"][k]) for k in peaks]
    base = out["settings"][filed]
    for n, e in out["settings"].items():
        if n in (names[0], filed):
            continue
        e["against_rk2_4"] = {"wall_fraction": e["wall_s"] / base["wall_s"],
                              "as_accurate_by_every_measure": all(a <= b for a, b in zip(errors(e), errors(base)))}
print(json.dumps(out))
PY
