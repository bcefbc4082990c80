#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The Foxglove bridge against Foxglove's own protocol client (issue 24), on loopback:
#  1. live: `recorder bridge` on a run's partition, clients connected before the flight: one
#     reads everything (every state step in order, every message decoded by Foxglove's OMG
#     IDL/CDR reader, the scene and the transforms), one stops reading after 300 messages and
#     must be dropped by the bridge, one vanishes mid-flight (kill -9), and protocol breakers
#     must each be closed while the others go on; the bridge's log must count them;
#  2. the recording of that flight by `recorder serve`: seek, pause and resume, all steps
#     decoded;
#  3. `flightsim run --foxglove PORT` with the port taken: exit 2, nothing written; with it
#     free: the bridge starts with the run and a client that connects sees it;
#  4. the same under bus.security (a test PKI): the bridge reads with the recorder's identity.
#   bridge_with_foxglove_client.sh BIN_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
bin="$1"; src="$2"; work="$3"
client="$src/scripts/foxglove_client.sh"
scenario="$src/tests/integration/loop_100.yaml"
rm -rf "$work"; mkdir -p "$work"
pids=()
cleanup() { for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true; }
trap cleanup EXIT
free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
fail() { echo "FAIL: $*" >&2; exit 1; }
field() { python3 -c "import json, sys; d = json.load(open(sys.argv[1])); print(eval(sys.argv[2], {}, {'d': d}))" "$@"; }

# The npm packages once, before clients start side by side (the script also locks).
"$client" --url ws://127.0.0.1:1 --timeout 1 >/dev/null 2>&1 || true

# ---- 1. live ----
port=$(free_port); run_id="fgx-$$"; steps=3000
"$bin/recorder" --log-file "$work/bridge.log" bridge --partition "run/$run_id" --port "$port" \
  --info dt_s=0.01 --info steps=$steps --max-queue-mb 2 >"$work/bridge.out" 2>&1 &
pids+=($!)
"$client" --url "ws://127.0.0.1:$port" --connect-timeout 30 --expect-steps $steps --timeout 150 \
  --out "$work/good.json" --svg "$work/scene.svg" \
  --require-topics rt/flightsim/state,rt/flightsim/forces,rt/flightsim/rotor_cmd,rt/flightsim/run_info,flightsim/scene,flightsim/tf \
  >"$work/good.out" 2>&1 &
good=$!
"$client" --url "ws://127.0.0.1:$port" --connect-timeout 30 --stall-after 300 --timeout 120 --no-scene \
  --out "$work/stalled.json" >"$work/stalled.out" 2>&1 &
stalled=$!
# The breakers once the good client is in: every one closed, the good one unaffected.
(sleep 2; "$client" --misbehave --url "ws://127.0.0.1:$port" >"$work/misbehave.json" 2>&1) &
breakers=$!
# One that vanishes without a word, a second into the flight.
"$client" --url "ws://127.0.0.1:$port" --connect-timeout 30 --timeout 120 --no-scene --out "$work/vanished.json" \
  >"$work/vanished.out" 2>&1 &
vanishing=$!
(sleep 4; pkill -KILL -P "$vanishing" node 2>/dev/null; kill -KILL "$vanishing" 2>/dev/null) &
sleep 3  # the clients connect and subscribe before the flight's first step
(cd "$work" && "$bin/flightsim" run "$scenario" --out "$work/run" --run-id "$run_id" --quiet \
  --set time.steps=$steps --set output.record=true >"$work/run.log" 2>&1) || { cat "$work/run.log"; fail "the flight failed"; }
wait "$good" || { tail -n 20 "$work/good.out"; fail "the reading client did not see the whole flight"; }
wait "$stalled" || { tail -n 20 "$work/stalled.out"; fail "the stalled client was not dropped"; }
wait "$breakers" || { cat "$work/misbehave.json"; fail "a protocol breaker was not closed"; }
kill "${pids[0]}"; wait "${pids[0]}" || true
[ "$(field "$work/good.json" "d['states']['count']")" = "$steps" ] || fail "states seen: $(field "$work/good.json" "d['states']['count']")"
[ "$(field "$work/good.json" "d['states']['steps_in_order']")" = "True" ] || fail "steps out of order"
[ "$(field "$work/good.json" "d['decode_failures']")" = "0" ] || fail "decode failures"
[ "$(field "$work/stalled.json" "d['stall']['dropped_by_server']")" = "True" ] || fail "stalled client not dropped"
grep -q "dropped slow 1, closed for oversized 1 and malformed 3 requests" "$work/bridge.log" ||
  { tail -n 5 "$work/bridge.log"; fail "the bridge's log does not count 1 dropped, 1 oversized and 3 malformed"; }
grep -q "(7 in all, 0 refused)" "$work/bridge.log" || { tail -n 3 "$work/bridge.log"; fail "the bridge did not see 7 clients"; }
echo "live: $steps states in order, stalled client dropped after $(field "$work/stalled.json" "d['stall']['stall_to_close_s']") s, a vanished one let go, 4 breakers closed"

# ---- 2. the recording ----
port=$(free_port)
"$bin/recorder" --log-file "$work/serve.log" serve "$work/run/recording.mcap" --port "$port" --speed 4 >"$work/serve.out" 2>&1 &
pids+=($!)
"$client" --url "ws://127.0.0.1:$port" --connect-timeout 30 --seek 20 --pause-test --timeout 120 \
  --out "$work/served.json" >"$work/served.out" 2>&1 || { tail -n 20 "$work/served.out"; fail "serving the recording"; }
[ "$(field "$work/served.json" "d['seek']['landing_ok']")" = "True" ] || fail "the seek did not land at 20 s"
[ "$(field "$work/served.json" "d['pause']['states_while_paused']")" = "0" ] || fail "states came while paused"
echo "recording: seek to 20 s landed at step $(field "$work/served.json" "d['seek']['landing_step']"), pause held"

# ---- 3. the launcher's --foxglove ----
port=$(free_port)
python3 -c "import socket, time; s = socket.socket(); s.bind(('127.0.0.1', $port)); s.listen(); time.sleep(60)" &
pids+=($!)
sleep 0.5
set +e
(cd "$work" && "$bin/flightsim" run "$scenario" --out "$work/taken" --quiet --foxglove "$port" >"$work/taken.log" 2>&1)
code=$?
set -e
[ "$code" = 2 ] || { cat "$work/taken.log"; fail "a port in use gave exit $code, expected 2"; }
grep -q "port $port on 127.0.0.1 is in use" "$work/taken.log" || { cat "$work/taken.log"; fail "the message does not name the port"; }
[ ! -e "$work/taken" ] || fail "a run folder was written for a refused run"
port=$(free_port)
"$client" --url "ws://127.0.0.1:$port" --connect-timeout 60 --expect-steps 100 --timeout 90 --no-scene \
  --out "$work/launched.json" >"$work/launched.out" 2>&1 &
launched=$!
(cd "$work" && "$bin/flightsim" run "$scenario" --out "$work/launched" --quiet --foxglove "$port" --set time.steps=2000 \
  >"$work/launched.log" 2>&1) || { cat "$work/launched.log"; fail "the flight with --foxglove failed"; }
wait "$launched" || { tail -n 20 "$work/launched.out"; fail "no client saw the launched run's bridge"; }
grep -q "foxglove_port: $port" "$work/launched/scenario.yaml" || fail "scenario.yaml does not hold output.foxglove_port"
[ -s "$work/launched/logs/foxglove_bridge.log" ] || fail "no logs/foxglove_bridge.log"
echo "launcher: port in use refused (exit 2, nothing written); --foxglove $port served the run"

# ---- 4. under DDS Security ----
"$src/scripts/make_test_pki.sh" "$work/pki" flightsim recorder dynamics_svc control_svc solver_rank_0 solver_rank_1 \
  >"$work/pki.log" 2>&1 || { cat "$work/pki.log"; fail "could not make a test PKI"; }
port=$(free_port)
"$client" --url "ws://127.0.0.1:$port" --connect-timeout 60 --expect-steps 300 --timeout 90 --no-scene \
  --out "$work/secured.json" >"$work/secured.out" 2>&1 &
secured=$!
(cd "$work" && "$bin/flightsim" run "$scenario" --out "$work/secured" --quiet --foxglove "$port" --set time.steps=300 \
  --set bus.security="$work/pki" >"$work/secured.log" 2>&1) || { cat "$work/secured.log"; fail "the secured flight failed"; }
wait "$secured" || { tail -n 20 "$work/secured.out"; fail "no client saw the secured run through the bridge"; }
echo "security: the bridge served a bus.security run (300 states)"
