#!/bin/sh
# The ranks' efficiency of `propopt study search`: the benchmark space of bench/search.cpp (four
# combinations, all tables, both fits) under `mpirun -np 1` and `-np 2`, one thread per rank; prints
# each run's wall time, the combinations per wall second and the efficiency 1 -> 2 ranks
# (rate(2) / (2 rate(1))). Usage: bench/search_ranks.sh build/propopt
set -eu
propopt=${1:-build/propopt}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/space.json" <<'JSON'
{"settings": {"laminate.order": ["outer_first", "midplane_first"], "analysis.inflow": ["momentum", "kinematic"]},
 "fit": [{"settings": ["chord_scale", "cd_scale"], "targets": "metal"},
         {"settings": ["thickness_scale"], "targets": "figure5_band"}]}
JSON
uptime
for n in 1 2; do
  start=$(date +%s.%N)
  mpirun -np "$n" --oversubscribe "$propopt" study search --space "$tmp/space.json" --out "$tmp/np$n" --threads 1 \
    --no-figures --quiet
  end=$(date +%s.%N)
  eval "t$n=$(awk "BEGIN { print $end - $start }")"
  echo "np $n: $(eval echo \$t$n) s wall"
done
cmp "$tmp/np1/search.csv" "$tmp/np2/search.csv" && echo "search.csv identical"
awk "BEGIN { printf \"combinations per wall second: np 1 %.3f, np 2 %.3f\n\", 4 / $t1, 4 / $t2;
             printf \"efficiency 1 -> 2 ranks: %.2f\n\", $t1 / (2 * $t2) }"
