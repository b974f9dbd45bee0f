#!/usr/bin/env bash
# Builds workcell and runs the whole test suite: installs missing packages first (apt-get),
# configures a Release build in ./build, builds with every core, then runs ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
ctest --test-dir build --output-on-failure -j"$(nproc)"
