#!/usr/bin/env bash
# Fuzzes every file reader with libFuzzer, one harness at a time:
#
#   scripts/fuzz.sh [SECONDS_PER_READER] [RUNS]
#
# SECONDS_PER_READER (default 60) bounds each harness's time (-max_total_time; 0: no bound),
# RUNS (default: none) its number of inputs (-runs); given both, whichever comes first ends it.
# FUZZ_READERS="csv model_yaml ..." picks some of the readers (default: all eight).
# FUZZ_JOBS (default 1) runs that many harness processes of each reader side by side, each with
# its own random seed and RUNS/FUZZ_JOBS of the inputs, sharing the corpus folder; the figures
# printed are their sums. A million-input campaign on a reader that loads meshes needs both cores.
# FUZZ_TIMEOUT (default 10) is libFuzzer's -timeout: the wall-clock seconds one input may take
# before it counts as a hang. Raise it for a long campaign on a machine busy with other work,
# where a starved process can stall that long between two inputs.
#
# Installs clang and its libFuzzer runtime when missing (scripts/install-deps.sh --fuzz),
# configures and builds build-fuzz/ (CC=clang CXX=clang++, -DWORKCELL_FUZZ=ON: every library
# with -fsanitize=address,undefined, the readers (io) with -fsanitize=fuzzer-no-link too, the
# harnesses of fuzz/ with
# -fsanitize=fuzzer,address,undefined), prepares each reader's corpus in build-fuzz/corpus/NAME/
# from the repository's sample files (models, scenes, their DXF, CSV and OBJ paths, the URDFs in
# ../shared/data/robots when present, an hpa.json and a capability map computed by this build's
# workcell), reads the
# small committed seeds of fuzz/corpus/NAME/ beside it and the dictionary fuzz/dict/*.dict, and
# runs each harness with -timeout=10 (FUZZ_TIMEOUT) -rss_limit_mb=2048. The corpus folders keep what libFuzzer
# adds, for the next run. Prints per reader the inputs run, the seconds, inputs per second and
# the crashes, leaks, timeouts and out-of-memory inputs found; each finding's input is kept in
# build-fuzz/findings/NAME/ and its path printed, the harness's whole output in
# build-fuzz/logs/NAME.log. Exits 1 when anything was found.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
usage() { echo "usage: scripts/fuzz.sh [SECONDS_PER_READER] [RUNS]" >&2; }
case ${1:-} in -h|--help) usage; exit 0 ;; esac
seconds=${1:-60}
runs=${2:-}
for n in "$seconds" ${runs:+"$runs"}; do
  [[ $n =~ ^[0-9]+$ ]] || { echo "fuzz.sh: expected a whole number, found '$n'" >&2; usage; exit 2; }
done
if [ "$seconds" -eq 0 ] && [ -z "$runs" ]; then
  echo "fuzz.sh: neither a time nor a number of runs bounds the fuzzing" >&2; usage; exit 2
fi
timeout=${FUZZ_TIMEOUT:-10}
[[ $timeout =~ ^[1-9][0-9]*$ ]] || {
  echo "fuzz.sh: FUZZ_TIMEOUT: expected a whole number of seconds >= 1, found '$timeout'" >&2; exit 2; }
jobs=${FUZZ_JOBS:-1}
[[ $jobs =~ ^[1-9][0-9]*$ ]] && [ "$jobs" -le 64 ] || {
  echo "fuzz.sh: FUZZ_JOBS: expected a whole number from 1 to 64, found '$jobs'" >&2; exit 2; }
all_readers=(model_yaml urdf scene dxf csv obj hpa_json capability_map)
read -r -a readers <<< "${FUZZ_READERS:-${all_readers[*]}}"
for r in "${readers[@]}"; do
  [[ " ${all_readers[*]} " == *" $r "* ]] || {
    echo "fuzz.sh: unknown reader '$r' (readers: ${all_readers[*]})" >&2; exit 2; }
done
build=build-fuzz
# Leaks inside assimp itself are not the readers' (fuzz/lsan.supp says which); the rest count.
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$repo/fuzz/lsan.supp:print_suppressions=0}
started=$SECONDS
# step NAME COMMAND...: runs COMMAND, prints how long it took, stops the script if it fails.
step() {
  local name=$1 t0=$SECONDS rc=0
  shift
  "$@" || rc=$?
  echo "fuzz.sh: time $name $((SECONDS - t0)) s"
  if [ "$rc" -ne 0 ]; then echo "fuzz.sh: $name failed (exit $rc)" >&2; exit "$rc"; fi
}

step install-deps scripts/install-deps.sh --fuzz
# Sanitizer reports with file:line stacks: llvm-14's symbolizer (just installed).
if [ -z "${ASAN_SYMBOLIZER_PATH:-}" ] && [ -x /usr/lib/llvm-14/bin/llvm-symbolizer ]; then
  export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer
fi
# The flags scripts/sanitize.sh configures the same folder with, so that nothing is rebuilt.
step configure env CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" \
  -DWORKCELL_FUZZ=ON
targets=()
for r in "${readers[@]}"; do targets+=("fuzz_$r"); done
step build cmake --build "$build" -j"$(nproc)" --target "${targets[@]}" workcell

# The corpora: the repository's sample files, each under its reader's extension.
prepare_corpora() {
  local c=$build/corpus f robots=../shared/data/robots
  mkdir -p "$c"/{model_yaml,urdf,scene,dxf,csv,obj,hpa_json,capability_map}
  cp models/*.yaml "$c/model_yaml/"
  for f in scenes/*/scene.yaml; do cp "$f" "$c/scene/$(basename "$(dirname "$f")").yaml"; done
  for f in scenes/*/*.dxf; do cp "$f" "$c/dxf/$(basename "$(dirname "$f")")_$(basename "$f")"; done
  for f in scenes/*/*.csv; do cp "$f" "$c/csv/$(basename "$(dirname "$f")")_$(basename "$f")"; done
  for f in scenes/*/*.obj; do cp "$f" "$c/obj/$(basename "$(dirname "$f")")_$(basename "$f")"; done
  if compgen -G "$robots/*/urdf/*.urdf" > /dev/null; then
    cp "$robots"/*/urdf/*.urdf "$c/urdf/"
    # A scene whose robot is a URDF: the scene harness links ../shared/data/robots as robots/.
    sed -e 's|model: .*|model: ../../robots/kuka_kr16_2/urdf/kr16_2.urdf|' \
        -e '/footprint:/d' scenes/weld_bracket/scene.yaml > "$c/scene/kuka_urdf.yaml"
  else
    echo "fuzz.sh: $robots is absent: the URDF corpus has only fuzz/corpus/urdf/"
  fi
  local out=$build/hpa-seed
  "$build/apps/workcell" hpa models/puma560.yaml --samples 20000 --cell 0.05 --out "$out" --quiet \
    > /dev/null
  cp "$out/hpa.json" "$c/hpa_json/puma560.json"
  "$build/apps/workcell" hpa models/puma560.yaml --samples 20000 --cell 0.05 --map-bins 2 \
    --map-cell 0.25 --out "$out-map" --quiet > /dev/null
  cp "$out-map/hpa_cmap.bin" "$c/capability_map/puma560.bin"
}
step corpora prepare_corpora

dict_of() {
  case $1 in
    model_yaml) echo model ;;
    *) echo "$1" ;;
  esac
}

# A line per reader, printed together at the end.
summary=()
found_any=0
for r in "${readers[@]}"; do
  log=$build/logs/$r.log
  findings=$build/findings/$r
  mkdir -p "$build/logs" "$findings"
  args=(-timeout="$timeout" -rss_limit_mb=2048 -max_total_time="$seconds" -print_final_stats=1
        -dict="fuzz/dict/$(dict_of "$r").dict" -artifact_prefix="$findings/")
  # Each process runs its share of RUNS; the first ones take the remainder.
  per=() logs=()
  for ((k = 0; k < jobs; k++)); do
    [ -n "$runs" ] && per+=($((runs / jobs + (k < runs % jobs ? 1 : 0))))
    if [ "$jobs" -eq 1 ]; then logs+=("$log"); else logs+=("${log%.log}.$((k + 1)).log"); fi
  done
  touch "$findings/.start"  # what libFuzzer writes after this is this run's
  echo "fuzz.sh: fuzzing $r: ${args[*]}${runs:+ -runs=$runs} ($jobs process(es)) $build/corpus/$r fuzz/corpus/$r"
  t0=$(date +%s.%N)
  pids=()
  for ((k = 0; k < jobs; k++)); do
    "$build/fuzz/fuzz_$r" "${args[@]}" ${runs:+-runs="${per[k]}"} "$build/corpus/$r" \
      "fuzz/corpus/$r" > "${logs[k]}" 2>&1 &
    pids+=($!)
  done
  rc=0
  for pid in "${pids[@]}"; do wait "$pid" || { s=$?; [ "$rc" -ne 0 ] || rc=$s; }; done
  t1=$(date +%s.%N)
  secs=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')
  executed=0
  for l in "${logs[@]}"; do
    n=$(sed -n 's/^stat::number_of_executed_units: *//p' "$l" | tail -1)
    [ -n "$n" ] || n=$(sed -n 's/^#\([0-9][0-9]*\)[[:space:]].*/\1/p' "$l" | tail -1)
    executed=$((executed + ${n:-0}))
  done
  rate=$(awk -v n="$executed" -v s="$secs" 'BEGIN { printf "%.0f", (s > 0 ? n / s : 0) }')
  crashes=0 leaks=0 timeouts=0 ooms=0 paths=()
  while IFS= read -r -d '' f; do
    case $(basename "$f") in
      crash-*) crashes=$((crashes + 1)) ;;
      leak-*) leaks=$((leaks + 1)) ;;
      timeout-*) timeouts=$((timeouts + 1)) ;;
      oom-*) ooms=$((ooms + 1)) ;;
      *) continue ;;
    esac
    paths+=("$f")
  done < <(find "$findings" -type f -newer "$findings/.start" -print0 | sort -z)
  line=$(printf '%-10s %10s runs %8s s %8s/s  crashes %d  leaks %d  timeouts %d  oom %d' \
         "$r" "$executed" "$secs" "$rate" "$crashes" "$leaks" "$timeouts" "$ooms")
  if [ ${#paths[@]} -eq 0 ] && [ "$rc" -ne 0 ]; then
    line+="  (exit $rc without an artifact: see ${logs[*]})"
    found_any=1
  fi
  for f in "${paths[@]}"; do line+=$'\n'"             finding: $f"; done
  [ ${#paths[@]} -eq 0 ] || found_any=1
  summary+=("$line")
  echo "fuzz.sh: $line"
  echo "fuzz.sh: time fuzz-$r ${secs%.*} s"
done

echo
echo "fuzz.sh: per reader (logs in $build/logs/):"
for line in "${summary[@]}"; do echo "  $line"; done
echo "fuzz.sh: total $((SECONDS - started)) s"
if [ "$found_any" -ne 0 ]; then
  echo "fuzz.sh: FINDINGS: reproduce one with $build/fuzz/fuzz_NAME FILE" >&2
  exit 1
fi
echo "fuzz.sh: no finding"
