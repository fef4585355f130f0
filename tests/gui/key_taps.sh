#!/usr/bin/env bash
# A key chord tapped faster than a frame still counts: Ctrl+S pressed and released within a few
# milliseconds saves the scene, in the real window under a virtual X server.
# Usage (under xvfb-run): key_taps.sh PIVOT SOURCE_DIR
set -euo pipefail
pivot=$1
src=$2
tmp=$(mktemp -d)
export XDG_CONFIG_HOME="$tmp/config"  # the recent files, kept out of the home folder
trap 'kill "$gui" 2>/dev/null || true; rm -rf "$tmp"' EXIT
printf '{"format": "pivot-scene/1", "name": "taps", "bounds": [0, 0, 8, 5],
  "object": {"size": [0.5, 0.5, 0.7]}, "robot": {"model": "%s/assets/hrp2/hrp2.urdf"},
  "start": [1, 1, 0], "goal": [7, 4, 0], "obstacles": []}\n' "$src" >"$tmp/taps.json"
touch -d '2000-01-01' "$tmp/taps.json"
"$pivot" gui "$tmp/taps.json" >"$tmp/gui.log" 2>&1 &
gui=$!
window=$(xdotool search --sync --onlyvisible --name Pivot | head -n 1)
sleep 2  # the first frames: fonts, the robot model
for attempt in 1 2 3; do
  xdotool windowfocus --sync "$window" 2>/dev/null || true
  xdotool key --delay 0 ctrl+s
  for ((wait = 0; wait < 50; wait++)); do  # up to 5 s: slow frames under the sanitizers
    if [ "$(stat -c %Y "$tmp/taps.json")" -gt 946771200 ]; then
      echo "quick Ctrl+S saved the scene (attempt $attempt)"
      exit 0
    fi
    sleep 0.1
  done
done
echo "FAIL: three quick Ctrl+S taps did not save the scene" >&2
cat "$tmp/gui.log" >&2
exit 1
