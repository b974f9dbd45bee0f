#!/usr/bin/env bash
# The placement benchmark of docs/benchmarks.md: `workcell place` on the sample scenes and every
# cell of bench/cells/ with seeds 1, 2 and 3, as a Markdown table of the status line, the wall
# time and the peak memory (/usr/bin/time) of each run.
#
#   scripts/bench.sh [BUILD_DIR] [CELL_FOLDER ...]     (default: build, every cell)
#
# The door cells need bench/cells/door_panel_kr16/door.stl, which
# `/usr/bin/python3 bench/cells/make_cells.py` writes; without it they are listed as skipped.
# Run it on an otherwise idle machine: the times are wall-clock.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
workcell=$build/apps/workcell
if [ ! -x "$workcell" ]; then
  echo "bench.sh: $workcell not found: build it first (cmake -S . -B $build && cmake --build $build)" >&2
  exit 2
fi
if [ ! -x /usr/bin/time ]; then
  echo "bench.sh: /usr/bin/time not found (Debian: apt-get install time)" >&2
  exit 2
fi
cells=("$@")
if [ ${#cells[@]} -eq 0 ]; then
  cells=(scenes/*/ bench/cells/*/)
fi
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

echo "| cell | seed | result | time | peak memory |"
echo "|---|---|---|---|---|"
for cell in "${cells[@]}"; do
  cell=${cell%/}
  [ -f "$cell/scene.yaml" ] || continue
  if grep -q 'door\.stl' "$cell/scene.yaml" && [ ! -f bench/cells/door_panel_kr16/door.stl ]; then
    echo "| \`$cell\` | | skipped: no door.stl (/usr/bin/python3 bench/cells/make_cells.py writes it) | | |"
    continue
  fi
  for seed in 1 2 3; do
    /usr/bin/time -f "%e %M" -o "$scratch/time" "$workcell" place "$cell/scene.yaml" --seed "$seed" \
      --quiet --out "$scratch/out" > "$scratch/log" 2>&1 || true
    result=$(grep -m1 -oE '^(feasible|infeasible|not executable|fixed collision)[^,;]*' "$scratch/log" ||
             echo "error: $(tail -n 1 "$scratch/log")")
    read -r seconds kilobytes < <(tail -n 1 "$scratch/time")
    printf '| `%s` | %d | %s | %s s | %d MB |\n' "$cell" "$seed" "$result" "$seconds" \
      "$((kilobytes / 1024))"
    rm -rf "$scratch/out"
  done
done
