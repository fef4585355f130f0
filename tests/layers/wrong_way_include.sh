#!/usr/bin/env bash
# The pipeline's layers hold at build time: a stage compiles against its own include root
# (build/.../planner/stages/NAME), which holds the stages it uses and no others. A header of a
# stage it uses compiles there; one of a later stage does not.
# Usage: wrong_way_include.sh CXX STAGE_ROOTS EIGEN_INCLUDE_DIR
set -u
cxx=$1
roots=$2
eigen=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
compiles() {  # compiles STAGE HEADER: exit 0 when a file of STAGE may include HEADER
  printf '#include "%s"\n' "$2" >"$tmp/probe.cpp"
  "$cxx" -std=c++20 -fsyntax-only -I"$roots/$1" -I"$eigen" "$tmp/probe.cpp" 2>"$tmp/err"
}
for pair in "collision scene/Scene.h" "motion plan/Plan.h" "motion robot/RobotModel.h" \
            "optimize regrasp/RegraspPlanner.h" "simulate motion/Motion.h" "scene scene/Scene.h" \
            "pipeline optimize/PlanOptimizer.h" "motion settings/SettingsTable.h"; do
  set -- $pair
  compiles "$1" "$2" || { echo "FAIL: $1 cannot include $2: $(head -3 "$tmp/err")"; failures=$((failures + 1)); }
done
for pair in "scene motion/Motion.h" "geometry scene/Scene.h" "collision plan/Plan.h" \
            "motion optimize/PlanOptimizer.h" "robot motion/Motion.h" "plan regrasp/RegraspPlanner.h" \
            "trace collision/CollisionWorld.h" "optimize pipeline/PlanningRun.h" \
            "motion pipeline/PlanningRun.h" "scene settings/SettingsTable.h"; do
  set -- $pair
  if compiles "$1" "$2"; then
    echo "FAIL: $1 includes $2, a later stage, and it compiled"
    failures=$((failures + 1))
  elif ! grep -qE "$2: No such file|'$2' file not found" "$tmp/err"; then  # GCC, clang
    echo "FAIL: $1 including $2 failed, but not for the missing header: $(head -3 "$tmp/err")"
    failures=$((failures + 1))
  fi
done
[ -d "$roots/motion" ] || { echo "FAIL: no stage roots in $roots"; failures=$((failures + 1)); }
if [ "$failures" -ne 0 ]; then
  echo "$failures layering checks failed"
  exit 1
fi
echo "layers hold"
