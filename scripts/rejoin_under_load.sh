#!/bin/bash
# SPDX-License-Identifier: MIT
# How often a rejoin falls back to the whole-run restart on a loaded machine (issue 22): runs
# the two rejoin kill tests (dynamics_svc, control_svc) N times beside BUSY busy loops and
# prints the counts as JSON. A fallback's run folder is copied to KEEP/fallback_<i> for its logs.
#   scripts/rejoin_under_load.sh [N=15] [BUSY=3] [KEEP=/tmp/rejoin-under-load]
set -u
n=${1:-15} busy=${2:-3} keep=${3:-/tmp/rejoin-under-load}
test_bin="$(dirname "$0")/../build/bin/test_restarts_integration"
[ -x "$test_bin" ] || { echo "no $test_bin: build first (scripts/build.sh)" >&2; exit 2; }
mkdir -p "$keep"
loops=()
for _ in $(seq 1 "$busy"); do sh -c 'while :; do :; done' & loops+=($!); done
trap 'kill "${loops[@]}" 2>/dev/null' EXIT
runs=0 fell_back=0 failed=0
for i in $(seq 1 "$n"); do
  log="$keep/iteration_$i.txt"
  "$test_bin" --gtest_filter='*KillAndRestart*/2:*KillAndRestart*/3' > "$log" 2>&1
  runs=$((runs + $(grep -cE '^\[ +(OK|FAILED) +\] Restarts.*\([0-9]+ ms\)$' "$log")))
  backs=$(grep -c 'did not bring the run back' "$log")
  fell_back=$((fell_back + backs))
  failed=$((failed + $(grep -cE '^\[ +FAILED +\] Restarts.*\([0-9]+ ms\)$' "$log")))
  if [ "$backs" -gt 0 ]; then
    folder=$(grep -o '/tmp/flightsim-test-[0-9]*' "$log" | head -1)
    [ -n "$folder" ] && cp -r "$folder" "$keep/fallback_$i"
  fi
done
printf '{"runs": %d, "fell_back_to_whole_restart": %d, "failed": %d, "busy_loops": %d}\n' "$runs" "$fell_back" "$failed" "$busy"
