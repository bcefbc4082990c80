#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `flightsim bench foxglove` (issue 24): what the Foxglove bridge serves, and what it costs a flight.
#  - the flight's slowdown: the demo (Euler solver, actuator disks, 2 ranks, field slices every
#    5 steps; shortened to 4 s, videos off) in turn without the bridge, with `--foxglove` and no
#    client, and with one of Foxglove's clients reading and decoding everything (scene
#    included; on this machine, so it takes cores from the flight as a local viewer would),
#    and with a client that stops reading after 100 messages (the bridge drops it), `repeats`
#    times each after one flight to warm up; the flight's time is dynamics_svc's, from
#    the state of step 0 to the last (no start-up); medians. --quick: the fixture loop instead
#    (all bus, no solver: the worst case);
#  - throughput: the first flight's recording served unpaced (`recorder serve --speed 1e9`,
#    queues unbounded) to 1 and to 4 clients (bench.mjs): messages and MB per second.
# Last line: one JSON object.   scripts/bench_foxglove.sh BIN_DIR [--quick]
set -euo pipefail
bin="$(cd "${1:?usage: bench_foxglove.sh BIN_DIR [--quick]}" && pwd)"; shift
here="$(cd "$(dirname "$0")" && pwd)"
repeats=3; seconds=30
scenario="$here/../configs/demo.yaml"; sets=(--set time.duration_s=4 --set output.video=false)
if [ "${1:-}" = "--quick" ]; then
  repeats=1; seconds=5
  scenario="$here/../tests/integration/loop_100.yaml"; sets=(--set time.steps=1000 --set output.record=true)
fi
client="$here/foxglove_client.sh"
work="$(mktemp -d /tmp/flightsim-bench-foxglove-XXXXXX)"
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; rm -rf "$work"; }
trap cleanup EXIT
free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
flight_s() {  # the flight's seconds in a run folder: dynamics_svc from step 0's state to the end
  python3 - "$1/logs/dynamics_svc.log" <<'PY'
import datetime, sys
lines = open(sys.argv[1]).read().splitlines()
at = lambda l: datetime.datetime.fromisoformat(l.split(" ")[0])
first = next(l for l in lines if "published state of step 0" in l)
last = next(l for l in lines if "flight done" in l)
print(round((at(last) - at(first)).total_seconds(), 3))
PY
}
fly() {  # fly NAME [ARGS...]
  (cd "$work" && "$bin/flightsim" run "$scenario" --out "$work/$1" --quiet "${sets[@]}" "${@:2}" >"$work/$1.log" 2>&1) ||
    { cat "$work/$1.log" >&2; exit 1; }
}
"$client" --url ws://127.0.0.1:1 --timeout 1 >/dev/null 2>&1 || true  # the npm packages, once

without=(); idle=(); with=(); stalled=()
[ "$repeats" -gt 1 ] && fly warm_up
for ((i = 0; i < repeats; ++i)); do
  fly "plain_$i"
  without+=("$(flight_s "$work/plain_$i")")
  fly "idle_$i" --foxglove "$(free_port)"
  idle+=("$(flight_s "$work/idle_$i")")
  port=$(free_port)
  "$client" --url "ws://127.0.0.1:$port" --connect-timeout 600 --timeout 900 --out "$work/reader_$i.json" \
    >"$work/reader_$i.out" 2>&1 &
  reader=$!
  fly "bridged_$i" --foxglove "$port"
  wait "$reader" || { tail -n 5 "$work/reader_$i.out" >&2; echo "bench_foxglove: the reading client failed" >&2; exit 1; }
  with+=("$(flight_s "$work/bridged_$i")")
  port=$(free_port)
  "$client" --url "ws://127.0.0.1:$port" --connect-timeout 600 --timeout 900 --stall-after 100 --no-scene \
    --out "$work/stalled_$i.json" >"$work/stalled_$i.out" 2>&1 &
  reader=$!
  fly "stalled_$i" --foxglove "$port"
  wait "$reader" || true  # dropped or not, it is the flight's time that is measured
  stalled+=("$(flight_s "$work/stalled_$i")")
done

recording="$work/plain_0/recording.mcap"
throughput=()
for n in 1 4; do
  port=$(free_port)
  "$bin/recorder" --log-file "$work/serve_$n.log" serve "$recording" --port "$port" --speed 1e9 --max-queue-mb 100000 \
    >/dev/null 2>&1 &
  pids+=($!)
  line="$("$client" --bench --url "ws://127.0.0.1:$port" --connect-timeout 60 --clients "$n" --seconds "$seconds" | tail -n 1)" ||
    { echo "bench_foxglove: serving $recording to $n clients failed: $line" >&2; exit 1; }
  throughput+=("$line")
  kill "${pids[-1]}" 2>/dev/null || true
done
python3 - "$scenario" "$(du -b "$recording" | cut -f1)" "${throughput[0]}" "${throughput[1]}" "${without[*]}" "${with[*]}" \
  "$work/reader_0.json" "${idle[*]}" "${stalled[*]}" "$work/stalled_0.json" <<'PY'
import json, statistics, sys
scenario, size, one, four, without, with_, reader, idle_, stalled_, stall_report = sys.argv[1:11]
stalled = [float(x) for x in stalled_.split()]
ms = statistics.median(stalled)
try:
    dropped = json.load(open(stall_report)).get("stall", {}).get("dropped_by_server")
except (OSError, ValueError):
    dropped = None
plain = [float(x) for x in without.split()]
bridged = [float(x) for x in with_.split()]
idle = [float(x) for x in idle_.split()]
m0, m1, mi = statistics.median(plain), statistics.median(bridged), statistics.median(idle)
r = json.load(open(reader))
print(json.dumps({
    "bench": "foxglove", "flight": scenario, "recording_bytes": int(size),
    "one_client": json.loads(one), "four_clients": json.loads(four),
    "flight_s_without_bridge": plain, "flight_s_with_bridge_no_client": idle, "flight_s_with_bridge_and_a_client": bridged,
    "flight_s_with_a_stalled_client": stalled, "stalled_client_dropped": dropped,
    "flight_slowdown_bridge_alone": round(mi / m0 - 1.0, 4), "flight_slowdown_with_a_client": round(m1 / m0 - 1.0, 4),
    "flight_slowdown_with_a_stalled_client": round(ms / m0 - 1.0, 4),
    "client_during_flight": {"messages": r.get("messages"), "mb": round(r.get("bytes", 0) / 1e6, 3),
                             "states": r.get("states", {}).get("count"), "scene_messages": r.get("scene", {}).get("scene_messages")},
}))
PY
