#!/usr/bin/env bash
# Cancel answers within 100 ms on a scene of 10,000 posts, whose world takes longer to build
# than that: the run still building is let go. Usage: cancel_crowded.sh PIVOT SOURCE_DIR
set -euo pipefail
pivot=$1
src=$2
tmp=$(mktemp -d)
export XDG_CONFIG_HOME="$tmp/config"  # the recent files, kept out of the home folder
trap 'rm -rf "$tmp"' EXIT
{
  printf '{"format": "pivot-scene/1", "name": "posts", "bounds": [0, 0, 155, 155],'
  printf ' "object": {"size": [0.5, 0.5, 0.7]}, "robot": {"model": "%s/assets/hrp2/hrp2.urdf"},' "$src"
  printf ' "start": [1, 1, 0], "goal": [154, 154, 0], "obstacles": ['
  for ((i = 0; i < 10000; i++)); do
    ((i > 0)) && printf ','
    printf '{"box": {"center": [%d.75, %d.75], "size": [0.2, 0.2]}}' $((2 + i % 100 * 3 / 2)) $((2 + i / 100 * 3 / 2))
  done
  printf ']}\n'
} >"$tmp/posts.json"
cat >"$tmp/cancel.json" <<'JSON'
{"format": "pivot-gui-script/1", "actions": [
  {"do": "press", "label": "Plan"},
  {"do": "set", "label": "time limit (s)", "value": 300},
  {"do": "press", "label": "Plan"},
  {"do": "wait", "frames": 2},
  {"do": "press", "label": "Cancel"},
  {"do": "wait_planner", "timeout_s": 10},
  {"do": "expect", "cancelled_within_s": 0.1},
  {"do": "expect", "plan": "none"}
]}
JSON
"$pivot" gui --headless --size 640x480 --script "$tmp/cancel.json" --out "$tmp/out" "$tmp/posts.json"
