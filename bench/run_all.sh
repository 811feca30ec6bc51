#!/usr/bin/env bash
# Runs every benchmark and comparison (issue 14) and keeps their output:
#   bench/run_all.sh [--quick] [OUT_DIR]     (default OUT_DIR: bench/results/latest)
# Needs a Release build in ./build (scripts/setup.sh makes one) and, for the
# comparisons, the reference tools scripts/setup.sh installs (CGAL, qhull,
# TetGen, Gmsh, Netgen). Each program prints its figures with their ratio
# against the reference computed in the same run; nothing here asserts a
# time. --quick: smaller sizes (a smoke run of a few minutes); the figures in
# the README come from a full run on an otherwise idle machine.
set -euo pipefail
cd "$(dirname "$0")/.."
quick=0
if [ "${1:-}" = "--quick" ]; then
  quick=1
  shift
fi
out="${1:-bench/results/latest}"
mkdir -p "$out"
b=build/bench
ninja -C build > /dev/null

run() { # NAME COMMAND...: the output into OUT/NAME.txt and on the terminal
  local name="$1"
  shift
  echo "== $name: $*"
  "$@" 2>&1 | tee "$out/$name.txt"
}

if [ $quick -eq 1 ]; then
  run delaunay2 $b/bench_delaunay2 100000
  run delaunay3 $b/bench_delaunay3 100000
  run energy_floor $b/bench_energy_floor 20000 3
  run iteration2 $b/bench_iteration2 20000 3
  run iteration3 $b/bench_iteration3 20000 2
  run lawson3 $b/bench_lawson3 20000 3
  run memory $b/bench_memory 100000
  run growth $b/bench_growth "$out" 10000 30000 100000
  run compare_optimisers /usr/bin/python3 bench/compare_optimisers.py --quick
  run compare_disk2 /usr/bin/python3 bench/compare_disk2.py --n 2000 --seeds 3
else
  run delaunay2 $b/bench_delaunay2 100000 1000000
  run whole_process2 /usr/bin/python3 bench/whole_process2.py
  run delaunay3 $b/bench_delaunay3 100000 1000000
  run predicates $b/bench_predicates
  run energy $b/bench_energy
  run energy_floor $b/bench_energy_floor 100000 7
  run iteration2 $b/bench_iteration2 100000 5
  run iteration3 $b/bench_iteration3 100000 3
  run iteration2_1thread $b/bench_iteration2 100000 5 1
  run iteration3_1thread $b/bench_iteration3 100000 3 1
  run lawson3 $b/bench_lawson3 100000 7
  run memory $b/bench_memory 1000000
  run memory2 $b/bench_memory --dim 2 1000000
  run growth $b/bench_growth "$out"
  run timeline $b/bench_timeline
  run worker_latency $b/bench_worker_latency
  run window /usr/bin/python3 bench/bench_window.py
  run compare_optimisers /usr/bin/python3 bench/compare_optimisers.py
  run compare_disk2 /usr/bin/python3 bench/compare_disk2.py
  run compare_tetgen /usr/bin/python3 bench/compare_tetgen.py
  run race_odt /usr/bin/python3 bench/race_odt.py
  run domains /usr/bin/python3 bench/bench_domains.py --sizes 10000
fi
echo "outputs in $out"
