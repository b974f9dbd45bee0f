#!/usr/bin/env bash
# Builds workcell and its tests with clang's AddressSanitizer and UndefinedBehaviorSanitizer and
# runs the test suite under them:
#
#   scripts/sanitize.sh
#
# Installs the missing packages first (scripts/install-deps.sh --tests --fuzz: clang and
# libclang-rt-14-dev hold the sanitizer runtimes), configures build-fuzz/ with CC=clang
# CXX=clang++ -DWORKCELL_FUZZ=ON -DWORKCELL_BUILD_TESTS=ON (every library compiled with
# -fsanitize=address,undefined -fno-sanitize-recover=undefined, so that an undefined-behaviour
# report fails its test as a memory error does; io, the readers, with libFuzzer's coverage
# -fsanitize=fuzzer-no-link as well), builds the tests and runs
# ctest. It is the build scripts/fuzz.sh uses: the fuzzers that CI runs next need no second
# build. LeakSanitizer is on (clang's default on Linux): a leak fails the program that leaks, the
# workcell runs of the end-to-end tests too, except leaks inside assimp itself (fuzz/lsan.supp
# says which and why). (-DWORKCELL_SANITIZE=ON is the same suite with GCC's sanitizers, for a
# build folder of one's own.)
#
# Three ctest checks are left out. include_rules (a CMake script reading #include lines) and
# install_consumer (installs the build and builds a consumer against it) test packaging, not
# code. apps_kill_test kills workcell runs with SIGKILL at chosen points and compares folders:
# it tests the file system's renames, runs workcell some 40 times, and under the sanitizers takes
# about 9 minutes while the same workcell code runs sanitized in the other end-to-end tests.
# Prints how long each step took ("sanitize.sh: time STEP N s").
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
build=build-fuzz

times=()
started=$SECONDS
print_times() {
  local line="" t
  for t in "${times[@]}"; do line+="${line:+, }$t"; done
  echo "sanitize.sh: times: ${line:-none}${line:+, }total $((SECONDS - started)) s"
}
trap print_times EXIT
# step NAME COMMAND...: runs COMMAND, prints how long it took, and stops the script if it fails.
step() {
  local name=$1 t0=$SECONDS rc=0
  shift
  "$@" || rc=$?
  echo "sanitize.sh: time $name $((SECONDS - t0)) s"
  times+=("$name $((SECONDS - t0)) s")
  if [ "$rc" -ne 0 ]; then
    echo "sanitize.sh: $name failed (exit $rc)" >&2
    exit "$rc"
  fi
}

# halt_on_error: the first report ends the program (ctest then fails it); detect_leaks=1 says
# what GCC's default already is, so that it holds wherever the script runs.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1}
# The tests that loop over many poses or cells for numbers (not for memory) run a fraction of
# their loops under the sanitizers (test::Sanitized() in tests/test_models.h): the same code, at
# a twentieth of the count.
export WORKCELL_SANITIZED=1
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$repo/fuzz/lsan.supp:print_suppressions=0}

launcher=()
if command -v ccache > /dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi

step install-deps scripts/install-deps.sh --tests --fuzz
# Sanitizer reports with file:line stacks: llvm-14's symbolizer (just installed).
if [ -z "${ASAN_SYMBOLIZER_PATH:-}" ] && [ -x /usr/lib/llvm-14/bin/llvm-symbolizer ]; then
  export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer
fi
# Line tables only (-gline-tables-only, not -g): the reports' stacks keep file:line, and the
# build, which CI waits for, skips the full debug information of every Eigen and FCL template.
step configure env CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" \
  -DWORKCELL_FUZZ=ON -DWORKCELL_BUILD_TESTS=ON -DWORKCELL_BUILD_BENCHMARKS=OFF "${launcher[@]}"
step build cmake --build "$build" -j"$(nproc)"
step ctest ctest --test-dir "$build" --output-on-failure -j"$(nproc)" \
  -E '^(include_rules|install_consumer|apps_kill_test)$'
echo "sanitize.sh: the suite passes under AddressSanitizer and UndefinedBehaviorSanitizer"
