#!/usr/bin/env bash
# Installs, builds (Release) and runs the main job: the paper's Tables 1-3 and Figs. 5-7.
#   ./scripts/reproduce.sh            -> results/ (report.md, comparison.csv, figures)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
build_dir=${BUILD_DIR:-build}
"$build_dir"/propopt reproduce --out "${1:-results}"
