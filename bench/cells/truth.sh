#!/usr/bin/env bash
# Writes each benchmark cell's ground truth, CELL/truth.json, by exhaustive grid (bench/grid_truth,
# built with -DWORKCELL_BUILD_BENCHMARKS=ON): `bench/cells/truth.sh [BUILD_DIR] [CELL ...]`.
# The grids (NAME=LO:HI:STEPS, m and deg) are kept here with the cells; door_panel_kr16 needs
# make_cells.py's door.stl first.
set -euo pipefail
cd "$(dirname "$0")"
build=${1:-../../build}
shift || true
grid() {
  local cell=$1
  shift
  if [[ -n "${only:-}" && " $only " != *" $cell "* ]]; then return; fi
  echo "== $cell: $*" >&2
  "$build/bench/grid_truth" "$cell/scene.yaml" "$@" > "$cell/truth.json"
}
only="$*"
grid pocket_kr16 robot.x=-0.05:0.05:21 robot.y=-0.05:0.05:21
grid pedestal_mh12 robot.x=7 robot.y=7 robot.z=11
grid unreachable_ur5 workpiece.x=5 workpiece.y=7 workpiece.yaw=13
grid ur5_weld_bracket workpiece.x=9 workpiece.y=7 workpiece.yaw=13
grid weld_rack_500 workpiece.x=9 workpiece.y=7 workpiece.yaw=13
grid cone_glue_irb2400 workpiece.x=7 workpiece.y=7 workpiece.yaw=13
grid glue_both_irb2400 workpiece.x=5 workpiece.y=5 workpiece.yaw=7 robot.x=3 robot.y=3 robot.yaw=3
grid door_panel_kr16 workpiece.x=7 workpiece.y=7 workpiece.yaw=7
grid door_pedestal_kr16 workpiece.x=7 workpiece.y=7 workpiece.yaw=7 robot.z=9
