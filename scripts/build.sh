#!/usr/bin/env bash
# Configures and builds the project (Release) in build/ (or $BUILD_DIR), after installing what it needs.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build_dir=${BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=${BUILD_TYPE:-Release} ${CMAKE_EXTRA_ARGS:-} >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
