#!/bin/sh
# StudySearchMpi.OneAndTwoRanksWriteTheSameBytes: `propopt study search` on a small space (Table 1 on
# a coarse line, 12 combinations, pairs of which share their analysis) under `mpirun -np 1` and
# `mpirun -np 2 --oversubscribe` (two threads each) writes byte-identical search.csv and search.md; the two-rank run really ran on two
# ranks (its progress names rank 1/2). Usage: search_mpi_test.sh MPIEXEC PROPOPT
set -eu
mpiexec=$1
propopt=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/space.json" <<'JSON'
{"settings": {"laminate.order": ["outer_first", "midplane_first"], "propeller.datum_offset_deg": [-2.0, 0.0, 2.0],
              "optimization.conmin.DELFUN": [0.001, 0.0001]},
 "tables": [1]}
JSON
common="study search --space $tmp/space.json --grid 5 --line 7 --null-draws 2 --no-figures"
"$mpiexec" -np 1 --oversubscribe "$propopt" $common --threads 1 --out "$tmp/np1" 2> "$tmp/np1.log"
"$mpiexec" -np 2 --oversubscribe "$propopt" $common --threads 2 --out "$tmp/np2" 2> "$tmp/np2.log"
grep -q "rank 1/2" "$tmp/np2.log" || { echo "the -np 2 run did not run on two ranks"; cat "$tmp/np2.log"; exit 1; }
for f in search.csv search.md; do
  test -s "$tmp/np1/$f" || { echo "np1/$f missing"; exit 1; }
  cmp "$tmp/np1/$f" "$tmp/np2/$f" || { echo "$f differs between -np 1 and -np 2"; exit 1; }
done
echo "search.csv and search.md identical at -np 1 and -np 2"
