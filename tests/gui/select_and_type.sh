#!/usr/bin/env bash
# Characters typed right after a quick Ctrl+A in a text field all arrive: Ctrl+A, then the
# Save As path typed at once, then Enter saves the file at that path, in the real window under
# a virtual X server.
# Usage (under xvfb-run): select_and_type.sh PIVOT SOURCE_DIR
set -euo pipefail
pivot=$1
src=$2
tmp=$(mktemp -d)
export XDG_CONFIG_HOME="$tmp/config"  # the recent files, kept out of the home folder
trap 'kill "$gui" 2>/dev/null || true; rm -rf "$tmp"' EXIT
printf '{"format": "pivot-scene/1", "name": "typing", "bounds": [0, 0, 8, 5],
  "object": {"size": [0.5, 0.5, 0.7]}, "robot": {"model": "%s/assets/hrp2/hrp2.urdf"},
  "start": [1, 1, 0], "goal": [7, 4, 0], "obstacles": []}\n' "$src" >"$tmp/typing.json"
"$pivot" gui --size 1600x1000 "$tmp/typing.json" >"$tmp/gui.log" 2>&1 &
gui=$!
window=$(xdotool search --sync --onlyvisible --name Pivot | head -n 1)
sleep 2  # the first frames: fonts, the robot model
xdotool windowfocus --sync "$window" 2>/dev/null || true
for attempt in 1 2 3; do
  target="$tmp/typed_$attempt.json"
  # The Save As field, at the top of the Scene tab.
  xdotool mousemove --window "$window" 150 59 sleep 0.4 click 1 sleep 0.4
  # One command, so the first character follows Ctrl's release within a frame.
  xdotool key --delay 0 ctrl+a type --delay 15 "$target"
  sleep 0.4
  xdotool key Return  # Enter in the field saves there
  for ((wait = 0; wait < 50; wait++)); do  # up to 5 s: slow frames under the sanitizers
    if [ -f "$target" ]; then
      echo "typed right after Ctrl+A: saved to the whole path (attempt $attempt)"
      # The saved scene is the first of the recent files, kept for the next run.
      for ((wait = 0; wait < 20; wait++)); do
        grep -q "\"$target\"" "$XDG_CONFIG_HOME/pivot/recent.json" 2>/dev/null && exit 0
        sleep 0.1
      done
      echo "FAIL: $target is not among the recent files:" >&2
      cat "$XDG_CONFIG_HOME/pivot/recent.json" >&2 || true
      exit 1
    fi
    sleep 0.1
  done
  echo "attempt $attempt: nothing at $target; files: $(ls "$tmp" | tr '\n' ' ')" >&2
done
echo "FAIL: characters typed right after Ctrl+A were lost" >&2
cat "$tmp/gui.log" >&2
exit 1
