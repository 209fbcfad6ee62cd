#!/usr/bin/env bash
# Runs a fixed set of propopt commands into DIR so that two builds can be compared byte for byte:
#   scripts/snapshot-outputs.sh build/propopt before   (then the same with the new build into after)
#   scripts/snapshot-outputs.sh --compare before after
# Timing lines (report.md's "done in", result.json's "seconds") are stripped before comparing.
set -euo pipefail
# Arguments are paths from the caller's folder; the commands run from the repository root.
if [[ ${1:-} == --compare ]]; then
  a=$(realpath -m "$2"); b=$(realpath -m "$3"); status=0
  # gnuplot's .gp/.dat inputs name the output folder; the PNGs they draw are compared instead.
  compared() { (cd "$1" && find . -type f ! -name '*.gp' ! -name '*.dat' | sort); }
  # A text file without its timing lines; a log's lines sorted, since reproduce's concurrent
  # tasks print in the order they finish.
  untimed() {
    if [[ $1 == *.log ]]; then grep -Ev '"seconds"|seconds|done in|[0-9.]+ s\b' "$1" | sort
    else grep -Ev '"seconds"|seconds|done in|[0-9.]+ s\b' "$1"; fi
  }
  while IFS= read -r f; do echo "only in $b: $f"; status=1; done < <(comm -13 <(compared "$a") <(compared "$b"))
  while IFS= read -r f; do
    if [[ ! -e "$b/$f" ]]; then echo "missing in $b: $f"; status=1; continue; fi
    case "$f" in
      *.json|*.md|*.txt|*.log) if ! diff -q <(untimed "$a/$f") <(untimed "$b/$f") >/dev/null; then
                                 echo "differs: $f"; status=1; fi ;;
      *) cmp -s "$a/$f" "$b/$f" || { echo "differs: $f"; status=1; } ;;
    esac
  done < <(compared "$a")
  [[ $status == 0 ]] && echo "identical: $(compared "$a" | wc -l) files"
  exit $status
fi
bin=$(realpath "$1"); out=$(realpath -m "$2")
cd "$(dirname "$0")/.."
rm -rf "$out"; mkdir -p "$out"
# The logs name the output folder: it is written as OUT so that two snapshots compare.
run() {
  local name=$1 rc=0; shift
  "$bin" "$@" --out "$out/$name" >"$out/$name.raw" 2>&1 || rc=$?
  sed "s#$out#OUT#g" "$out/$name.raw" >"$out/$name.log"; rm "$out/$name.raw"
  [[ $rc == 0 ]] || echo "exit $rc" >>"$out/$name.log"
}
for ex in reference/examples/*.json; do run "conmin_$(basename "$ex" .json)" conmin "$ex"; done
for c in reference/conmin-legacy/*/problem.json; do run "legacy_$(basename "$(dirname "$c")")" conmin "$c" --iprint 5; done
run plate plate reference/fe-benchmarks/plate-example.json
run bem15 bem reference/cases/proxy_5868-9_beta15.json --no-plot
run bem25 bem reference/cases/proxy_5868-9_beta25.json --no-plot
run analyze_default analyze
run analyze_m22 analyze --values -22.5 --J 0.5 --beta75 15
run analyze_metal analyze --metal --J 0.5
run sweep sweep --theta -90:90:15 --J 0.45,0.5 --beta75 15,25 --quiet
run optimize1 optimize --objective max-CT --laminate "[0/90/theta]s" --J 0.8 --beta75 25
run optimize2 optimize --objective max-eta --laminate "[0/90/theta1/theta2]s" --J 0.5 --beta75 15
run reproduce reproduce
