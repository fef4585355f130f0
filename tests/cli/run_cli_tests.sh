#!/usr/bin/env bash
# Command-line tests of the pivot executable: exit codes, messages, and the subcommands' output.
# Usage: run_cli_tests.sh PIVOT SOURCE_DIR
set -u
pivot=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# expect CODE DESCRIPTION -- COMMAND...: runs the command, keeps its output in $out and $err.
expect() {
  local code=$1 what=$2
  shift 3
  "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  out=$(cat "$tmp/out")
  err=$(cat "$tmp/err")
  if [ "$got" != "$code" ]; then
    fail "$what: exit $got, expected $code"
    echo "  stdout: $out"
    echo "  stderr: $err"
  fi
}

contains() {  # contains DESCRIPTION HAYSTACK NEEDLE
  case "$2" in
    *"$3"*) ;;
    *) fail "$1: expected to find '$3' in: $2" ;;
  esac
}

cd "$src"

expect 0 "help" -- "$pivot" --help
for sub in demo check steer validate; do contains "help lists $sub" "$out" "$sub"; done
expect 2 "no subcommand" -- "$pivot"
expect 2 "unknown subcommand" -- "$pivot" frobnicate

for scene in open_room one_passage two_passages unreachable; do
  expect 0 "check $scene" -- "$pivot" check "scenes/$scene.json"
  contains "check $scene summary" "$out" "scene $scene"
done

expect 0 "demo" -- "$pivot" demo
contains "demo summary" "$out" "scene two_passages"
contains "demo verdict" "$out" "scene is valid"
# The demo finds its scene from any working directory.
(cd "$tmp" && "$pivot" demo >/dev/null 2>&1) || fail "demo from another directory"

printf '{"format": "pivot-scene/1", "bounds": [0, 0, 5, 5], "object": {"size": [0.5, -1, 0.7]}}' >"$tmp/bad.json"
expect 2 "bad scene" -- "$pivot" check "$tmp/bad.json"
contains "bad scene message" "$err" "$tmp/bad.json: object.size[1]: must be > 0, got -1"
[ "$(printf '%s\n' "$err" | wc -l)" = 1 ] || fail "bad scene: one line of error, got: $err"
expect 2 "missing scene" -- "$pivot" check "$tmp/none.json"
contains "missing scene message" "$err" "$tmp/none.json: cannot open file"

expect 0 "steer" -- sh -c "printf '0 0 0 1 0 0\n0 0 0 -2 0 0\n\n1 1 0 1 1 0\n' | '$pivot' steer --radius 0.5"
[ "$out" = "$(printf '1 S+\n2 S-\n0 -')" ] || fail "steer output: '$out'"
expect 0 "steer turn" -- sh -c "printf '0 0 0 0 1 3.141592653589793\n' | '$pivot' steer --radius 0.5"
contains "half circle" "$out" "1.57079632679 L+"
expect 2 "steer bad line" -- sh -c "printf '0 0 0 1 0 0\n1 2 x\n' | '$pivot' steer"
contains "steer bad line message" "$err" "stdin:2: expected six finite numbers"
expect 2 "steer bad radius" -- "$pivot" steer --radius -1

expect 0 "validate hand-made plan" -- "$pivot" validate tests/data/corridor.json tests/data/corridor_plan.json
contains "validate summary" "$out" "valid: 3 segments (2 transfers, 1 transits), 1 regrasps"
expect 1 "validate blocked plan" -- "$pivot" validate tests/data/corridor_blocked.json tests/data/corridor_plan.json
contains "validate violation" "$out" "not valid: segment 2"
contains "validate names the obstacle" "$out" "'post'"
sed 's/"status": "solved"/"status": "failed"/' tests/data/corridor_plan.json >"$tmp/failed.json"
expect 1 "validate failed plan" -- "$pivot" validate tests/data/corridor.json "$tmp/failed.json"
contains "validate failed plan message" "$out" "status is 'failed'"
head -c 300 tests/data/corridor_plan.json >"$tmp/truncated.json"
expect 2 "validate truncated plan" -- "$pivot" validate tests/data/corridor.json "$tmp/truncated.json"
contains "validate truncated message" "$err" "$tmp/truncated.json:"
contains "validate truncated message" "$err" "malformed JSON"

if [ "$failures" -ne 0 ]; then
  echo "$failures CLI check(s) failed"
  exit 1
fi
echo "all CLI checks passed"
