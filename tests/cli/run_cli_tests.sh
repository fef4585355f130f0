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
for sub in demo check plan bench steer validate render gui; do contains "help lists $sub" "$out" "$sub"; done
contains "help lists motion" "$out" "motion"
contains "help lists export" "$out" "export"
contains "help lists simulate" "$out" "simulate"
expect 2 "no subcommand" -- "$pivot"
expect 2 "unknown subcommand" -- "$pivot" frobnicate

for scene in open_room one_passage two_passages unreachable; do
  expect 0 "check $scene" -- "$pivot" check "scenes/$scene.json"
  contains "check $scene summary" "$out" "scene $scene"
done

# The demo plans, makes the motion, simulates it and draws the contact sheet; it finds its scene from any
# working directory and writes into the folder it is given.
(cd "$tmp" && "$pivot" demo --out demo >"$tmp/out" 2>"$tmp/err") || fail "demo from another directory: $(cat "$tmp/err")"
out=$(cat "$tmp/out")
contains "demo summary" "$out" "scene two_passages"
contains "demo planned" "$out" "planned: "
contains "demo motion" "$out" "motion: "
contains "demo physics" "$out" "physics: "
for f in plan.json trace.json motion.json simulation.json contact_sheet.png; do
  [ -s "$tmp/demo/$f" ] || fail "demo did not write $f"
done
# A second humanoid from its files alone: the TALOS-like robot's volumes come from its profile,
# and its motion passes every check and runs in MuJoCo to the goal.
expect 0 "demo of the TALOS-like robot" -- "$pivot" demo scenes/talos_open_room.json --out "$tmp/demo_talos"
contains "TALOS-like footprint from its profile" "$out" "footprint 0.40 x 0.84 m, height 1.75 m"
contains "TALOS-like motion" "$out" "motion: "
contains "TALOS-like physics" "$out" "physics: upright, box at its goal"
[ -s "$tmp/demo_talos/contact_sheet.png" ] || fail "the TALOS-like demo drew no contact sheet"
expect 0 "render a motion frame" -- "$pivot" render scenes/two_passages.json --plan "$tmp/demo/plan.json" --motion "$tmp/demo/motion.json" --time 96 --camera perspective --size 160x120 --out "$tmp/motion_frame.png"
expect 2 "render a motion past its end" -- "$pivot" render scenes/two_passages.json --motion "$tmp/demo/motion.json" --time 100000 --out "$tmp/x.png"
contains "motion past its end message" "$err" "lasts"
expect 2 "render a plan given as the motion" -- "$pivot" render scenes/two_passages.json --motion "$tmp/demo/plan.json" --time 1 --out "$tmp/x.png"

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
expect 2 "steer radius nan" -- "$pivot" steer --radius nan
expect 2 "steer numbers that overflow apart" -- sh -c "printf '1e308 0 0 -1e308 0 0\n' | '$pivot' steer"
contains "steer overflow message" "$err" "stdin:1: expected six finite numbers"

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

# pivot plan: exit codes, files, reproducibility.
expect 0 "plan open room" -- "$pivot" plan scenes/open_room.json --seed 2 --out "$tmp/open.plan.json" --trace "$tmp/open.trace.json" --quiet
contains "plan summary" "$out" "open_room: solved with 0 regrasps"
expect 0 "validate the planned open room" -- "$pivot" validate scenes/open_room.json "$tmp/open.plan.json"
contains "trace format" "$(head -c 200 "$tmp/open.trace.json")" '"format": "pivot-trace/1"'
expect 0 "plan again" -- "$pivot" plan scenes/open_room.json --seed 2 --out "$tmp/a.json" --trace "$tmp/a.trace" --quiet --no-timings
expect 0 "plan once more" -- "$pivot" plan scenes/open_room.json --seed 2 --out "$tmp/b.json" --trace "$tmp/b.trace" --quiet --no-timings
cmp -s "$tmp/a.json" "$tmp/b.json" || fail "same seed, different plan files"
cmp -s "$tmp/a.trace" "$tmp/b.trace" || fail "same seed, different trace files"
cmp -s "$tmp/a.trace" "$tmp/open.trace.json" || fail "--no-timings changed the trace"
expect 1 "plan unreachable" -- "$pivot" plan scenes/unreachable.json --out "$tmp/u.json" --quiet
contains "unreachable reason" "$out" "failed: unreachable: the box cannot get from start to goal"
contains "unreachable plan file" "$(cat "$tmp/u.json")" '"status": "failed"'
expect 1 "validate a failed plan" -- "$pivot" validate scenes/unreachable.json "$tmp/u.json"
expect 2 "plan bad scene" -- "$pivot" plan "$tmp/bad.json" --quiet
contains "plan bad scene message" "$err" "object.size[1]: must be > 0"
expect 2 "plan unknown method" -- "$pivot" plan scenes/open_room.json --planner astar
contains "unknown method lists the methods" "$err" "the planners are full, paper, diffusion-only, prm-only"
expect 0 "planner list" -- "$pivot" plan --planner list
contains "planner list: paper" "$out" "paper: the paper's method"
contains "planner list: additions" "$out" "drop-regrasps: "
expect 2 "plan unknown addition" -- "$pivot" plan scenes/open_room.json --without gap-crossings,teleport
contains "unknown addition message" "$err" "unknown addition 'teleport'"
expect 0 "plan without two additions" -- "$pivot" plan scenes/open_room.json --without walk-round,drop-regrasps --out "$tmp/w.json" --quiet
contains "plan records the additions off" "$(cat "$tmp/w.json")" '"walk-round"'
expect 2 "plan unwritable output" -- "$pivot" plan scenes/open_room.json --out "$tmp/no/such/dir/p.json" --quiet
contains "unwritable message" "$err" "cannot write"
expect 0 "plan prm-only" -- "$pivot" plan scenes/open_room.json --planner prm-only --out "$tmp/prm.json" --quiet

# pivot bench: summary, JSON and OMPL's log format.
expect 0 "bench" -- "$pivot" bench scenes/open_room.json scenes/unreachable.json --runs 2 --threads 2 --json "$tmp/bench.json" --ompl-log "$tmp/bench.log"
contains "bench solved" "$out" "solved    2/2"
contains "bench unreachable" "$out" "solved    0/2"
contains "bench json" "$(cat "$tmp/bench.json")" '"format": "pivot-bench/1"'
contains "ompl log header" "$(head -n 2 "$tmp/bench.log")" "Experiment pivot"
contains "ompl log planners" "$(cat "$tmp/bench.log")" "2 planners"
[ "$(grep -c '^\.$' "$tmp/bench.log")" = 2 ] || fail "ompl log: one '.' line per planner"

expect 0 "bench ablation" -- "$pivot" bench scenes/open_room.json --runs 1 --ablation --json "$tmp/ablation.json"
contains "ablation table" "$out" "open_room ablation, 1 runs each"
contains "ablation row" "$out" "without motion-time"
contains "ablation json" "$(cat "$tmp/ablation.json")" '"variant": "without walk-round"'
expect 2 "bench ablation of another method" -- "$pivot" bench scenes/open_room.json --ablation --planner paper

# pivot render: a PNG headless (EGL on Mesa), exit 2 for bad input, 3 without an EGL display.
expect 0 "render" -- "$pivot" render scenes/one_passage.json --size 320x240 --out "$tmp/one.png"
[ "$(head -c 8 "$tmp/one.png" | od -An -tx1 | tr -d ' ')" = 89504e470d0a1a0a ] ||
  fail "render: $tmp/one.png does not start with the PNG signature"
expect 0 "render a plan" -- "$pivot" render tests/data/corridor.json --plan tests/data/corridor_plan.json --size 200x100 --out "$tmp/corridor.png"
expect 2 "render size 0x10" -- "$pivot" render scenes/one_passage.json --size 0x10 --out "$tmp/zero.png"
contains "render size message" "$err" "--size: expected WxH"
[ ! -e "$tmp/zero.png" ] || fail "render size 0x10 wrote a file"
expect 2 "render missing plan" -- "$pivot" render scenes/one_passage.json --plan "$tmp/none.json" --out "$tmp/x.png"
contains "render missing plan message" "$err" "$tmp/none.json: cannot open file"
expect 3 "render without EGL" -- env __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json "$pivot" render scenes/one_passage.json --out "$tmp/x.png"
contains "render without EGL message" "$err" "libegl1 libegl-mesa0 libgl1-mesa-dri libopengl0"

# Trace steps, phases, playback times, cameras and layers.
expect 0 "plan one_passage with a trace" -- "$pivot" plan scenes/one_passage.json --seed 1 --out "$tmp/op.json" --trace "$tmp/op_trace.json" --quiet
events=$(grep -c '"type":' "$tmp/op_trace.json")
expect 0 "render a trace step" -- "$pivot" render scenes/one_passage.json --trace "$tmp/op_trace.json" --step 200 --size 160x120 --out "$tmp/step.png"
expect 0 "render the last step" -- "$pivot" render scenes/one_passage.json --trace "$tmp/op_trace.json" --step "$events" --size 160x120 --out "$tmp/last.png"
expect 2 "render a step past the end" -- "$pivot" render scenes/one_passage.json --trace "$tmp/op_trace.json" --step $((events + 1)) --out "$tmp/past.png"
contains "step past the end message" "$err" "has $events events, so steps run from 0 to $events"
[ ! -e "$tmp/past.png" ] || fail "render a step past the end wrote a file"
expect 0 "render a phase" -- "$pivot" render scenes/one_passage.json --trace "$tmp/op_trace.json" --phase visibility --layers object,legend --size 160x120 --out "$tmp/vis.png"
expect 2 "render an unknown phase" -- "$pivot" render scenes/one_passage.json --trace "$tmp/op_trace.json" --phase nap --out "$tmp/x.png"
contains "unknown phase message" "$err" "--phase nap: the trace $tmp/op_trace.json has no such phase; its phases are walk visibility"
expect 2 "render a step without a trace" -- "$pivot" render scenes/one_passage.json --step 3 --out "$tmp/x.png"
contains "step without trace message" "$err" "--step and --phase need --trace"
expect 2 "render a scene given as the trace" -- "$pivot" render tests/data/corridor.json --trace tests/data/corridor.json --out "$tmp/x.png"
contains "trace that is a scene message" "$err" "tests/data/corridor.json: format: unknown format"
expect 0 "render perspective at a time" -- "$pivot" render scenes/one_passage.json --plan "$tmp/op.json" --time 20 --camera perspective --size 160x120 --out "$tmp/persp.png"
expect 2 "render a time past the plan" -- "$pivot" render scenes/one_passage.json --plan "$tmp/op.json" --time 100000 --out "$tmp/x.png"
contains "time past the plan message" "$err" "s at the playback speeds, so times run from 0 to"
expect 2 "render a time without a plan" -- "$pivot" render scenes/one_passage.json --time 1 --out "$tmp/x.png"
expect 2 "render an unknown camera" -- "$pivot" render scenes/one_passage.json --camera side --out "$tmp/x.png"
contains "unknown camera message" "$err" "--camera: expected top or perspective, got 'side'"
expect 2 "render an unknown layer" -- "$pivot" render scenes/one_passage.json --layers object,roof --out "$tmp/x.png"
contains "unknown layer message" "$err" "--layers: unknown layer 'roof'"
expect 2 "render a bad grasp layer" -- "$pivot" render scenes/one_passage.json --layers grasp:x --out "$tmp/x.png"

# pivot motion: a planned one_passage becomes a checked whole-body motion; bad input and plans
# that cannot be executed.
expect 0 "plan one_passage for a motion" -- "$pivot" plan scenes/one_passage.json --seed 1 --out "$tmp/motion.plan.json" --quiet
expect 0 "motion one_passage" -- "$pivot" motion scenes/one_passage.json "$tmp/motion.plan.json" --out "$tmp/one.motion.json"
contains "motion summary" "$out" "one_passage: "
contains "motion summary figures" "$out" " pivots, "
[ "$(printf '%s\n' "$out" | wc -l)" = 1 ] || fail "motion: one line of summary, got: $out"
contains "motion file format" "$(head -c 100 "$tmp/one.motion.json")" '"format": "pivot-motion/1"'
contains "motion file summary" "$(tail -c 300 "$tmp/one.motion.json")" '"joint_limit_violations": 0'
[ -z "$err" ] || fail "motion one_passage: nothing on stderr expected, got: $err"
contains "motion file contacts" "$(tail -c 400 "$tmp/one.motion.json")" '"link_obstacle_contact_frames": 0'
# A post put beside the corridor's first transfer after planning, clear of the planar robot
# (the plan stays valid) but not of the right elbow, which swings wider while pivoting.
sed 's/"obstacles": \[/"obstacles": [{"name": "post", "box": {"center": [1.6, 1.65], "size": [0.04, 0.04], "height": 1.5}}, /' tests/data/corridor.json >"$tmp/post.json"
expect 0 "the plan stays valid beside the post" -- "$pivot" validate "$tmp/post.json" tests/data/corridor_plan.json
expect 1 "motion refusing link contacts" -- "$pivot" motion "$tmp/post.json" tests/data/corridor_plan.json --out "$tmp/strict.motion.json"
contains "refused motion names the link" "$out" " touches post"
[ ! -e "$tmp/strict.motion.json" ] || fail "a refused motion wrote a file"
expect 0 "motion allowing link contacts" -- "$pivot" motion "$tmp/post.json" tests/data/corridor_plan.json --allow-contacts --out "$tmp/allowed.motion.json"
contains "motion warns of link contacts" "$err" "warning: links touch obstacles in "
expect 0 "motion again" -- "$pivot" motion tests/data/corridor.json tests/data/corridor_plan.json --out "$tmp/c1.json" --no-timings
expect 0 "motion once more" -- "$pivot" motion tests/data/corridor.json tests/data/corridor_plan.json --out "$tmp/c2.json" --no-timings
cmp -s "$tmp/c1.json" "$tmp/c2.json" || fail "same plan, different motion files"
# A URDF without a profile beside it can be drawn, not moved.
sed "s|\"robot\": {|\"robot\": {\"model\": \"$src/assets/robots/test_arm.urdf\", |" tests/data/corridor.json >"$tmp/arm.json"
grep -q test_arm "$tmp/arm.json" || fail "the arm scene names no test_arm"
expect 2 "motion for a robot without a profile" -- "$pivot" motion "$tmp/arm.json" tests/data/corridor_plan.json --out "$tmp/arm.motion.json"
contains "no profile message" "$err" "test_arm.urdf: the robot has no profile: expected "
contains "no profile names the file" "$err" "test_arm.profile.json"
# The scene can name the profile: the same one from elsewhere makes the same motion.
cp assets/hrp2/hrp2.profile.json "$tmp/same.profile.json"
sed "s|\"robot\": {|\"robot\": {\"profile\": \"$tmp/same.profile.json\", |" tests/data/corridor.json >"$tmp/profiled.json"
expect 0 "motion with the scene's profile" -- "$pivot" motion "$tmp/profiled.json" tests/data/corridor_plan.json --out "$tmp/profiled.motion.json" --no-timings
grep -v '^  "profile": ' "$tmp/profiled.motion.json" | cmp -s "$tmp/c1.json" - || fail "the same profile named by the scene made another motion"
contains "the motion records the scene's profile" "$(head -4 "$tmp/profiled.motion.json")" "\"profile\": \"$tmp/same.profile.json\""
# What reads the motion back finds its robot by the profile it records: here a URDF with no
# profile beside it.
mkdir -p "$tmp/bare" && cp assets/hrp2/hrp2.urdf "$tmp/bare/r.urdf"
sed "s|\"robot\": {|\"robot\": {\"profile\": \"$tmp/same.profile.json\", \"model\": \"$tmp/bare/r.urdf\", |" tests/data/corridor.json >"$tmp/bare.json"
grep -q '"model"' tests/data/corridor.json && fail "tests/data/corridor.json names a model: the bare URDF would not be used"
expect 0 "motion of a URDF with the scene's profile" -- "$pivot" motion "$tmp/bare.json" tests/data/corridor_plan.json --out "$tmp/bare.motion.json"
expect 0 "draw the contacts of a motion whose profile is not beside its URDF" -- "$pivot" render "$tmp/bare.json" --motion "$tmp/bare.motion.json" --time 50 --layers robot,contacts --size 160x120 --out "$tmp/bare.png"
[ -z "$err" ] || fail "the motion's recorded profile was not used: $err"
grep -v '^  "profile": ' "$tmp/bare.motion.json" >"$tmp/bare_noprofile.motion.json"
expect 0 "the same motion without its profile" -- "$pivot" render "$tmp/bare.json" --motion "$tmp/bare_noprofile.motion.json" --time 50 --layers robot,contacts --size 160x120 --out "$tmp/bare.png"
contains "no profile warning" "$err" "the robot has no profile: links in contact are not drawn"
sed "s|\"robot\": {|\"robot\": {\"profile\": \"nowhere.profile.json\", |" tests/data/corridor.json >"$tmp/unprofiled.json"
expect 2 "motion with a missing profile" -- "$pivot" motion "$tmp/unprofiled.json" tests/data/corridor_plan.json --out "$tmp/x.motion.json"
contains "missing profile message" "$err" "robot.profile: file 'nowhere.profile.json' not found"
# pivot render --video: the playback of a motion through ffmpeg, whole and in place; without
# ffmpeg a clear refusal and no file.
expect 0 "video of a motion" -- "$pivot" render tests/data/corridor.json --plan tests/data/corridor_plan.json --motion "$tmp/c1.json" --video "$tmp/c1.mp4" --size 160x96 --speed 40 --fps 10
contains "video summary" "$out" "frames at 10 fps"
frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$tmp/c1.mp4")
[ "$frames" -ge 28 ] && [ "$frames" -le 30 ] || fail "video of a 111.6 s motion at 40x, 10 fps: $frames frames, expected 29"
expect 2 "video needs ffmpeg" -- env PATH=/nonexistent "$pivot" render tests/data/corridor.json --plan tests/data/corridor_plan.json --video "$tmp/none.mp4" --size 160x96
contains "video without ffmpeg message" "$err" "ffmpeg is not installed; install Debian's package ffmpeg"
[ ! -e "$tmp/none.mp4" ] || fail "a video without ffmpeg left a file"
expect 2 "video with a time" -- "$pivot" render tests/data/corridor.json --plan tests/data/corridor_plan.json --video "$tmp/x.mp4" --time 3
expect 2 "picture and video" -- "$pivot" render tests/data/corridor.json --plan tests/data/corridor_plan.json --video "$tmp/x.mp4" --out "$tmp/x.png"

# pivot simulate: the corridor's motion in MuJoCo; the report, the simulated motion and the one
# line agree; the exit code is the verdict; bad input is refused before anything is written.
expect_any() {  # expect_any DESCRIPTION -- COMMAND...: exit 0 or 1, output in $out and $err
  local what=$1
  shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"
  code=$?
  out=$(cat "$tmp/out")
  err=$(cat "$tmp/err")
  [ "$code" = 0 ] || [ "$code" = 1 ] || fail "$what: exit $code, expected 0 or 1; stderr: $err"
}
# The corridor's transfer, its release and the walk alone after it.
expect 0 "simulate the corridor" -- "$pivot" simulate tests/data/corridor.json "$tmp/c1.json" --out "$tmp/sim.json" --motion-out "$tmp/sim.motion.json" --quiet
contains "simulate line" "$out" "corridor: upright, box at its goal"
contains "simulate line speed" "$out" "x real time"
case "$err" in *warning:*) fail "simulate warned: $err" ;; esac
contains "the mesh column is simulated" "$(cat "$tmp/sim.json")" '"left_out": []'
contains "simulation report format" "$(head -c 200 "$tmp/sim.json")" '"format": "pivot-simulation/1"'
contains "passing report" "$(cat "$tmp/sim.json")" '"ok": true'
contains "closed loop by default" "$(cat "$tmp/sim.json")" '"closed_loop": true'
contains "stabilizer by default" "$(cat "$tmp/sim.json")" '"stabilize": true'
expect 1 "simulate without the stabilizer" -- "$pivot" simulate tests/data/corridor.json "$tmp/c1.json" --no-stabilizer --out "$tmp/sim_stiff.json" --quiet
contains "without the stabilizer it fails" "$out" "FAILED: t = "
contains "without the stabilizer it falls" "$out" " s: fell: "
contains "failing report" "$(cat "$tmp/sim_stiff.json")" '"ok": false'
expect_any "simulate open loop" -- "$pivot" simulate tests/data/corridor.json "$tmp/c1.json" --open-loop --out "$tmp/sim_open.json" --quiet
contains "open loop report" "$(cat "$tmp/sim_open.json")" '"closed_loop": false'
expect 0 "render the simulated motion" -- "$pivot" render tests/data/corridor.json --motion "$tmp/sim.motion.json" --time 5 --size 160x120 --out "$tmp/sim.png"
expect 0 "render the simulation over the motion" -- "$pivot" render tests/data/corridor.json --motion "$tmp/c1.json" --simulation "$tmp/sim.motion.json" --time 5 --camera perspective --size 160x120 --out "$tmp/ghost.png"
expect 2 "render a simulation without its motion" -- "$pivot" render tests/data/corridor.json --simulation "$tmp/sim.motion.json" --time 5 --out "$tmp/x.png"
contains "simulation needs motion message" "$err" "--simulation needs --motion"
expect 1 "simulate with a grip too weak" -- "$pivot" simulate tests/data/corridor.json "$tmp/c1.json" --grip 5 --grip-torque 1 --quiet
contains "weak grip fails" "$out" "FAILED: t = "
expect 1 "simulate open loop with a grip too weak" -- "$pivot" simulate tests/data/corridor.json "$tmp/c1.json" --grip 5 --grip-torque 1 --open-loop --quiet
contains "weak grip loses the box" "$out" "the box is lost"
expect 2 "simulate a plan given as the motion" -- "$pivot" simulate tests/data/corridor.json tests/data/corridor_plan.json --out "$tmp/nosim.json"
contains "simulate plan message" "$err" "corridor_plan.json"
[ ! -e "$tmp/nosim.json" ] || fail "a refused simulation wrote a report"
expect 2 "simulate a missing motion" -- "$pivot" simulate tests/data/corridor.json "$tmp/none.json"
contains "simulate missing motion message" "$err" "$tmp/none.json: cannot open file"
expect 2 "simulate with a negative box mass" -- "$pivot" simulate tests/data/corridor.json "$tmp/c1.json" --box-mass -1
expect 2 "simulate into a missing folder" -- "$pivot" simulate tests/data/corridor.json "$tmp/c1.json" --out "$tmp/no/such/report.json"

# Every GUI shortcut the F1 overlay lists is in docs/gui.md's table, word for word.
expect 0 "gui shortcuts" -- "$pivot" gui --shortcuts
contains "shortcuts list F1" "$out" "F1 | anywhere"
while IFS= read -r line; do
  row=$(printf '%s\n' "$line" | awk -F' \\| ' '{printf "| `%s` | %s | %s |", $1, $2, $3}')
  grep -qF -- "$row" docs/gui.md || fail "docs/gui.md lacks the shortcut row: $row"
done <<<"$out"

# pivot export: a motion into CSV tables beside a robot found through the motion's own path;
# refusals name the file and what is wrong.
expect 0 "export a motion" -- "$pivot" export "$tmp/c1.json" --out "$tmp/tables"
contains "export motion summary" "$out" " footsteps, "
for f in frames footsteps support events; do [ -s "$tmp/tables/$f.csv" ] || fail "export wrote no $f.csv"; done
expect 0 "export a plan" -- "$pivot" export tests/data/corridor_plan.json --out "$tmp/plan.csv"
contains "export plan csv header" "$(head -1 "$tmp/plan.csv")" "segment,type,grasp"
expect 2 "export a scene" -- "$pivot" export scenes/one_passage.json --out "$tmp/x.csv"
contains "export scene message" "$err" 'cannot export a "pivot-scene/1" file'
expect 2 "export a plan's events" -- "$pivot" export tests/data/corridor_plan.json --out "$tmp/x.csv" --events 3
contains "export events message" "$err" "--events: only a trace has events"
sed 's|"robot": "[^"]*"|"robot": "nowhere/robot.urdf"|' "$tmp/c1.json" >"$tmp/lost.motion.json"
expect 2 "export a motion without its robot" -- "$pivot" export "$tmp/lost.motion.json" --out "$tmp/lost"
contains "export robot message" "$err" "robot: file 'nowhere/robot.urdf' not found"
expect 2 "export into a missing folder" -- "$pivot" export tests/data/corridor_plan.json --out "$tmp/no/such/plan.csv"
expect 2 "motion missing plan" -- "$pivot" motion scenes/one_passage.json "$tmp/none.json" --out "$tmp/nomotion.json"
contains "motion missing plan message" "$err" "$tmp/none.json: cannot open file"
[ ! -e "$tmp/nomotion.json" ] || fail "motion with a missing plan wrote a file"
expect 2 "motion without --out" -- "$pivot" motion scenes/one_passage.json "$tmp/motion.plan.json"
expect 2 "motion bad dt" -- "$pivot" motion scenes/one_passage.json "$tmp/motion.plan.json" --dt 0 --out "$tmp/nomotion.json"
expect 2 "motion of a scene given as the plan" -- "$pivot" motion tests/data/corridor.json tests/data/corridor.json --out "$tmp/nomotion.json"
contains "motion scene as plan message" "$err" "tests/data/corridor.json: format: unknown format"
# A crate on the first transfer's path: the plan is not valid there, so no motion is tried.
sed 's/"obstacles": \[/"obstacles": [{"name": "crate", "box": {"center": [2.7, 2.0], "size": [0.2, 0.2], "height": 0.5}}, /' tests/data/corridor.json >"$tmp/crate.json"
expect 1 "motion of a blocked plan" -- "$pivot" motion "$tmp/crate.json" tests/data/corridor_plan.json --out "$tmp/nomotion.json"
contains "blocked motion names the segment" "$out" "cannot be executed: not valid: segment 0, sample "
[ ! -e "$tmp/nomotion.json" ] || fail "motion of a blocked plan wrote a file"
expect 1 "motion of an unsolved plan" -- "$pivot" motion scenes/unreachable.json "$tmp/u.json" --out "$tmp/nomotion.json"
contains "unsolved plan message" "$out" "cannot be executed: not valid: the plan's status is 'failed'"

# Hostile input and output places: clear refusals, exit 2, before any long work.
expect 2 "time limit nan" -- "$pivot" plan scenes/open_room.json --time-limit nan --out "$tmp/h.json"
contains "time limit nan message" "$err" "--time-limit: must be a number in (0, 86400], got 'nan'"
expect 2 "negative seed" -- "$pivot" plan scenes/open_room.json --seed -1 --out "$tmp/h.json"
contains "negative seed message" "$err" "--seed: must be a whole number in [0, 18446744073709551615], got '-1'"
expect 2 "motion dt nan" -- "$pivot" motion tests/data/corridor.json tests/data/corridor_plan.json --dt nan --out "$tmp/h.json"
expect 2 "no runs" -- "$pivot" bench scenes/open_room.json --runs 0
contains "no runs message" "$err" "--runs: must be a whole number in [1, 1000000], got '0'"
expect 2 "huge runs, briefly named" -- "$pivot" bench scenes/open_room.json --runs "1$(printf '0%.0s' $(seq 1 308))"
[ "${#err}" -lt 200 ] || fail "a range error repeats the whole number: $err"
expect 2 "plan into a folder" -- "$pivot" plan scenes/open_room.json --out "$tmp"
contains "plan into a folder message" "$err" "$tmp: cannot write: is a directory"
[ -z "$out" ] || fail "plan into a folder planned first: $out"
expect 2 "trace into a missing folder" -- "$pivot" plan scenes/open_room.json --out "$tmp/h.json" --trace "$tmp/no/t.json"
ln -s target.plan.json "$tmp/link.plan.json"
expect 0 "plan through a symbolic link" -- "$pivot" plan scenes/open_room.json --out "$tmp/link.plan.json" --quiet
[ -L "$tmp/link.plan.json" ] && [ -s "$tmp/target.plan.json" ] || fail "the link was replaced or its target not written"
if [ -c /dev/null ] && [ -w /dev/null ]; then
  expect 0 "plan into /dev/null" -- "$pivot" plan scenes/open_room.json --out /dev/null --quiet
  [ -c /dev/null ] || fail "/dev/null is no longer a device"
fi
mkdir -p "$tmp/names"
sed 's/"name": "open_room"/"name": "..\/..\/escaped"/' scenes/open_room.json >"$tmp/names/scene.json"
(cd "$tmp/names" && "$pivot" plan scene.json --quiet >/dev/null 2>&1)
[ -e "$tmp/names/_._.._escaped.plan.json" ] || fail "a scene name with slashes: plan not in the working folder: $(ls "$tmp/names")"
[ ! -e "$tmp/../escaped.plan.json" ] || fail "a scene name chose where the plan went"
sed 's/"grasp": 2/"grasp": 4/' tests/data/corridor_plan.json >"$tmp/grasp4.json"
expect 2 "render a plan with a grasp the scene lacks" -- "$pivot" render tests/data/corridor.json --plan "$tmp/grasp4.json" --size 200x100 --out "$tmp/g4.png"
contains "grasp the scene lacks message" "$err" "segments[0] uses grasp 4 but the scene has 4 grasps"
sed 's/"grasp": 2/"grasp": 9/' tests/data/corridor_plan.json >"$tmp/grasp9.json"
expect 1 "motion of a plan with grasp 9 of 4" -- "$pivot" motion tests/data/corridor.json "$tmp/grasp9.json" --out "$tmp/g9.motion.json"
contains "grasp 9 message" "$out" "cannot be executed: not valid: "
[ ! -e "$tmp/g9.motion.json" ] || fail "a motion of an invalid plan was written"
sed 's/"scene": "corridor"/"scene": "elsewhere"/' tests/data/corridor_plan.json >"$tmp/other.json"
expect 0 "validate a plan made for another scene name" -- "$pivot" validate tests/data/corridor.json "$tmp/other.json"
contains "other scene warning" "$err" "was made for the scene 'elsewhere', not 'corridor'"

if [ "$failures" -ne 0 ]; then
  echo "$failures CLI check(s) failed"
  exit 1
fi
echo "all CLI checks passed"
