#!/usr/bin/env bash
# Builds the fuzz tree (clang, libFuzzer + ASan + UBSan, tests/fuzz) and runs every fuzz target,
# one after the other, over its seed corpus for a budget of executions or seconds; prints each
# target's execution count and speed, and exits non-zero on any finding.
#
#   scripts/fuzz.sh                         # every target, 10^6 executions each
#   scripts/fuzz.sh --runs 20000 csv range  # two targets, 20000 executions each
#   scripts/fuzz.sh --max-total-time 600    # every target for 10 minutes
#
# Options:
#   --tree DIR            the fuzz build tree (default build/fuzz of the checkout)
#   --cxx CLANG++         the clang to build with (default: $PROPOPT_FUZZ_CXX, else the newest
#                         clang++ on PATH)
#   --runs N              executions per target (default 1000000; -1: no limit)
#   --max-total-time S    seconds per target (with --runs: whichever comes first)
#   --seed N              libFuzzer's random seed (default 0: a new one each run)
#   --jobs N              cmake --build parallelism (default 2)
#   --build-only          configure and build, run nothing
#   --no-build            run what is built (skipped, 77, when nothing is)
# Exit status: 0 no finding; 1 a finding (the input is in <tree>/findings/<target>/); 3 the tree
# does not build; 77 no clang or no libFuzzer runtime (what CTest reports as skipped); 2 usage.
# Logs: <tree>/logs/<target>.log. New inputs that found coverage go to <tree>/new-inputs/<target>/ (emptied at
# each run); the seeds stay as made by tests/fuzz/seed_corpora.cmake.
set -uo pipefail
source_dir=$(cd "$(dirname "$0")/.." && pwd)
tree=$source_dir/build/fuzz
cxx=${PROPOPT_FUZZ_CXX:-}
runs=1000000
max_time=""
seed=0
jobs=2
build=1
run=1
targets=()

usage() { sed -n '2,23p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --tree) tree=$2; shift ;;
    --cxx) cxx=$2; shift ;;
    --runs) runs=$2; shift ;;
    --max-total-time) max_time=$2; shift ;;
    --seed) seed=$2; shift ;;
    --jobs) jobs=$2; shift ;;
    --build-only) run=0 ;;
    --no-build) build=0 ;;
    -h|--help) usage ;;
    -*) echo "fuzz.sh: unknown option $1" >&2; usage ;;
    *) targets+=("$1") ;;
  esac
  shift
done

find_clang() {
  if [ -n "$cxx" ]; then command -v "$cxx" && return; return 1; fi
  for c in clang++ clang++-19 clang++-18 clang++-17 clang++-16 clang++-15 clang++-14; do
    command -v "$c" && return
  done
  return 1
}

build_tree() {
  local clangxx
  if ! clangxx=$(find_clang); then
    echo "fuzz.sh: no clang++ found: the fuzz targets are not built (skipped)"
    exit 77
  fi
  mkdir -p "$tree"
  # libFuzzer's runtime is a separate package on Debian (libclang-rt-<version>-dev).
  if ! echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' |
      "$clangxx" -fsanitize=fuzzer -x c++ - -o "$tree/libfuzzer-probe" 2>"$tree/libfuzzer-probe.log"; then
    echo "fuzz.sh: $clangxx cannot link -fsanitize=fuzzer (install libclang-rt-dev): skipped"
    exit 77
  fi
  local generator=()
  command -v ninja >/dev/null && generator=(-G Ninja)
  local launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # Debug keeps assert() on; PROPOPT_SANITIZE (set by PROPOPT_FUZZ) makes it -O1 -g1. No Fortran:
  # the legacy entry point is not an input reader, and gfortran knows no -fsanitize=fuzzer.
  # PROPOPT_WERROR: clang's warnings are errors, so this tree is also the check that the project
  # builds with clang without a warning.
  if ! cmake -S "$source_dir" -B "$tree" "${generator[@]}" "${launcher[@]}" -DCMAKE_BUILD_TYPE=Debug \
      -DCMAKE_CXX_COMPILER="$clangxx" -DCMAKE_Fortran_COMPILER=NOTFOUND -DPROPOPT_FUZZ=ON -DPROPOPT_WERROR=ON \
      >"$tree/configure.log" 2>&1; then
    cat "$tree/configure.log"
    echo "fuzz.sh: the fuzz tree does not configure"
    exit 3
  fi
  local start=$SECONDS
  if ! cmake --build "$tree" -j"$jobs" >"$tree/build.log" 2>&1; then
    tail -n 60 "$tree/build.log"
    echo "fuzz.sh: the fuzz tree does not build with $clangxx (log: $tree/build.log)"
    exit 3
  fi
  echo "fuzz.sh: built the fuzz tree with $clangxx in $((SECONDS - start)) s ($tree)"
}

# The length cap (libFuzzer's -max_len) of targets whose inputs are long by nature, so that an
# execution stays short: conmin_diff reads pairs of printouts, and its seed excerpts fit
# (tests/fuzz/seed_corpora.cmake, conmin_diff_max_pair). Other targets: libFuzzer's default (the
# largest seed).
max_len_of() {
  case $1 in
    conmin_diff) echo 4096 ;;
  esac
}

# Runs one target; prints "<target>: <executions> executions, <exec/s> exec/s, ok | FINDING ...".
run_target() {
  local t=$1 bin=$tree/tests/fuzz/fuzz_$1
  local new_inputs=$tree/new-inputs/$t findings=$tree/findings/$t/ log=$tree/logs/$t.log
  rm -rf "$new_inputs"
  mkdir -p "$new_inputs" "$findings" "$(dirname "$log")"
  local corpora=("$new_inputs" "$tree/corpus/$t")
  [ -d "$source_dir/tests/fuzz/regressions/$t" ] && corpora+=("$source_dir/tests/fuzz/regressions/$t")
  local limits=(-runs="$runs")
  [ -n "$max_time" ] && limits+=(-max_total_time="$max_time")
  local max_len
  max_len=$(max_len_of "$t")
  [ -n "$max_len" ] && limits+=(-max_len="$max_len")
  "$bin" "${limits[@]}" -seed="$seed" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048 \
    -print_final_stats=1 -dict="$source_dir/tests/fuzz/dicts/$t.dict" -artifact_prefix="$findings" \
    "${corpora[@]}" >"$log" 2>&1
  local status=$?
  local executed speed
  executed=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n 1)
  if [ $status -eq 0 ]; then
    echo "$t: ${executed:-?} executions, ${speed:-?} exec/s, ok"
    return 0
  fi
  echo "$t: ${executed:-?} executions, ${speed:-?} exec/s, FINDING (exit $status, log $log)"
  grep -E "^==[0-9]+==ERROR|SUMMARY:|runtime error|terminate called|what\(\)|Test unit written|ALARM|out-of-memory" \
    "$log" | head -n 12 | sed 's/^/    /'
  return 1
}

[ $build -eq 1 ] && build_tree
# The targets whose readers take paths write each input to a scratch file: in memory if possible.
if [ -z "${TMPDIR:-}" ] && [ -d /dev/shm ] && [ -w /dev/shm ]; then
  export TMPDIR=/dev/shm
fi
[ $run -eq 0 ] && exit 0

if [ ${#targets[@]} -eq 0 ]; then
  for bin in "$tree"/tests/fuzz/fuzz_*; do
    [ -x "$bin" ] && targets+=("${bin##*/fuzz_}")
  done
fi
if [ ${#targets[@]} -eq 0 ] || [ ! -x "$tree/tests/fuzz/fuzz_${targets[0]}" ]; then
  echo "fuzz.sh: no fuzz targets built in $tree (no clang?): skipped"
  exit 77
fi

failed=0
for t in "${targets[@]}"; do
  if [ ! -x "$tree/tests/fuzz/fuzz_$t" ]; then
    echo "fuzz.sh: no target '$t' in $tree/tests/fuzz"
    exit 2
  fi
  run_target "$t" || failed=1
done
exit $failed
