#!/usr/bin/env bash
# The window sleeps when nothing moves: left alone for 4 s, the GUI draws its first frames and
# then no more until an event comes (drawing continuously it would draw dozens); a key then
# wakes it. Usage (under xvfb-run): idle.sh PIVOT SOURCE_DIR
set -euo pipefail
pivot=$1
src=$2
XDG_CONFIG_HOME=$(mktemp -d)  # the recent files, kept out of the home folder
export XDG_CONFIG_HOME
trap 'rm -rf "$XDG_CONFIG_HOME"' EXIT
out=$("$pivot" gui --quit-after 4 "$src/scenes/one_passage.json" 2>&1 >/dev/null)
frames=$(printf '%s\n' "$out" | sed -n 's/^pivot gui: drew \([0-9]*\) frames in .*/\1/p')
[ -n "$frames" ] || { echo "FAIL: no frame count in: $out" >&2; exit 1; }
echo "left alone: $frames frames in 4 s"
[ "$frames" -le 10 ] || { echo "FAIL: $frames frames in 4 s with no input: the window never sleeps" >&2; exit 1; }

# Woken by input: key presses sent while it runs are drawn.
"$pivot" gui --quit-after 6 "$src/scenes/one_passage.json" >/dev/null 2>"${TMPDIR:-/tmp}/idle.$$" &
gui=$!
window=$(xdotool search --sync --onlyvisible --name Pivot | head -n 1)
sleep 2
for i in 1 2 3 4 5; do xdotool key --window "$window" shift; sleep 0.3; done
wait "$gui"
out=$(cat "${TMPDIR:-/tmp}/idle.$$")
rm -f "${TMPDIR:-/tmp}/idle.$$"
woken=$(printf '%s\n' "$out" | sed -n 's/^pivot gui: drew \([0-9]*\) frames in .*/\1/p')
echo "with 5 key presses: $woken frames in 6 s"
[ "$woken" -gt "$frames" ] || { echo "FAIL: key presses did not wake the window" >&2; exit 1; }
