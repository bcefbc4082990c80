#!/usr/bin/env bash
# Watches the Foxglove bridge with clients the project did not write (Foxglove's
# @foxglove/ws-protocol client over `ws`, Foxglove's OMG IDL deserializer), from the npm
# registry into a cache folder (not a build dependency; needs nodejs and npm from Debian).
#   scripts/foxglove_client.sh --url ws://127.0.0.1:8765 [--expect-steps N] ...   (foxglove_check.mjs)
#   scripts/foxglove_client.sh --bench --url ws://127.0.0.1:8765 --clients 4 --seconds 10
#   scripts/foxglove_client.sh --fixture [--port 8765] [--steps 500] ...         (a stand-in server)
#   scripts/foxglove_client.sh --misbehave --url ws://127.0.0.1:8765             (protocol breakers)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
src="$here/../tests/recorder/foxglove"
tool=foxglove_check.mjs
case "${1:-}" in
  --bench) tool=bench.mjs; shift ;;
  --misbehave) tool=misbehave.mjs; shift ;;
  --fixture) tool=fixture_server.mjs; shift; set -- --idl-dir "$(cd "$here/../idl" && pwd)" "$@" ;;
esac
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  { $SUDO apt-get update -qq && $SUDO apt-get install -y -qq nodejs npm; } >/dev/null 2>&1 ||
    { echo "foxglove_client: nodejs and npm are missing and apt-get could not install them" >&2; exit 2; }
fi
# The pins: a change here reinstalls (the stamp file records what is installed).
packages="@foxglove/ws-protocol@0.8.0 ws@8.18.0 @foxglove/omgidl-parser@1.1.0 @foxglove/omgidl-serialization@1.0.3"
cache="${XDG_CACHE_HOME:-$HOME/.cache}/flightsim/foxglove-client"
mkdir -p "$cache"
# Several clients start at once in the tests: one installs, the others wait for it.
exec 9>"$cache/.lock"
flock 9
if [ "$(cat "$cache/.installed" 2>/dev/null)" != "$packages" ]; then
  # shellcheck disable=SC2086
  if ! (cd "$cache" && { [ -f package.json ] || npm init -y >/dev/null; } &&
        npm install --no-audit --no-fund --loglevel=error $packages >"$cache/npm.log" 2>&1); then
    echo "foxglove_client: npm could not install $packages into $cache (see $cache/npm.log):" >&2
    tail -n 5 "$cache/npm.log" >&2
    exit 2
  fi
  echo "$packages" >"$cache/.installed"
fi
cp "$src"/*.mjs "$cache/"
flock -u 9
exec node "$cache/$tool" "$@"
