#!/bin/bash
# Open a study report in Debian's headless Chromium: take a screenshot and check that every
# <img> on the page loaded (index.html sets <body data-images="all"> once they have).
#   tests/studies/screenshot_report.sh REPORT_DIR OUT.png
# Exit status: 0 fine, 1 a check failed, 2 bad arguments.
set -euo pipefail

if [[ $# -ne 2 || ! -f $1/index.html ]]; then
  echo "usage: $0 REPORT_DIR OUT.png (REPORT_DIR must hold index.html)" >&2
  exit 2
fi
page="file://$(cd "$1" && pwd)/index.html"
out="$(cd "$(dirname "$2")" && pwd)/$(basename "$2")"
chromium=/usr/bin/chromium
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking
       --disable-component-update --disable-sync --user-data-dir="$profile")

rm -f "$out"
timeout 120 "$chromium" "${flags[@]}" --screenshot="$out" --window-size=1280,2000 "$page" >/dev/null 2>&1 || true
size=$(stat -c %s "$out" 2>/dev/null || echo 0)
if (( size <= 10240 )); then
  echo "screenshot_report: $out missing or too small ($size bytes)" >&2
  exit 1
fi
echo "screenshot_report: $out ($size bytes)"

# The page's inline script runs on 'load'; the virtual time budget lets it finish before the dump.
dom=$(timeout 120 "$chromium" "${flags[@]}" --virtual-time-budget=10000 --dump-dom "$page" 2>/dev/null || true)
images=$(grep -o 'data-images="[^"]*"' <<<"$dom" || true)
if [[ $images != 'data-images="all"' ]]; then
  echo "screenshot_report: not every image loaded: ${images:-no data-images attribute (script did not run)}" >&2
  exit 1
fi
echo "screenshot_report: all $(grep -o '<img ' <<<"$dom" | wc -l) images loaded"
