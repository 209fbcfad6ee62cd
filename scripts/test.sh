#!/usr/bin/env bash
# Installs, builds (Release) and runs the whole test suite: ./scripts/test.sh
# Pass CTest arguments through, e.g. ./scripts/test.sh -L unit
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
build_dir=${BUILD_DIR:-build}
ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)" "$@"
