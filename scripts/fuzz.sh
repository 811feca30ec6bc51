#!/usr/bin/env bash
# Builds the libFuzzer harnesses of fuzz/ with clang-14 into build-fuzz/ and
# runs each for SECONDS (default 20, what CI runs) over its corpus:
# build-fuzz/corpus/NAME (kept between runs; what the fuzzer finds goes
# there), seeded from tests/data/corpus/FORMAT/, tests/data and the valid
# files fuzz_seeds writes. A crash, a sanitizer report, an exception other
# than InputError, a leak, an input over 10 s or 2 GB fails the run and is
# saved as build-fuzz/findings/NAME-*; reproduce with build-fuzz/fuzz/fuzz_NAME FILE.
# Usage: scripts/fuzz.sh [SECONDS] [NAME...]   (NAME: fuzz/CMakeLists.txt)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-20}"
shift || true
all=(points_xyz points_node mesh2_off mesh2_obj mesh2_ply mesh2_msh mesh3_mesh mesh3_ele mesh3_msh poly gmsh_binary)
names=("${@:-${all[@]}}")

launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
  -DVDT_FUZZ=ON -DVDT_BUILD_TESTS=OFF -DVDT_BUILD_BENCH=OFF "${launcher[@]}" > /dev/null
cmake --build build-fuzz -j "$(nproc)" --target fuzz_all

seeds=build-fuzz/seeds
rm -rf "$seeds" && build-fuzz/fuzz/fuzz_seeds "$seeds"
corpus=tests/data/corpus
copy() { # copy DEST FILE...: the files that exist
  mkdir -p "$seeds/$1"
  local d="$1" f
  shift
  for f in "$@"; do [[ -f "$f" ]] && cp "$f" "$seeds/$d/"; done
  return 0
}
copy points_xyz "$corpus"/xyz/*
copy points_node "$corpus"/xyz/*.node "$corpus"/node/* tests/data/*.node
copy mesh2_off "$corpus"/off/*
copy mesh2_ply "$corpus"/ply/*
copy mesh2_msh "$corpus"/msh/*
copy mesh3_mesh "$corpus"/mesh/*
copy mesh3_msh "$corpus"/msh/*
copy gmsh_binary "$corpus"/msh/*
copy poly tests/data/*.poly "$corpus"/poly/*
# .ele + .node (and .poly + .node) are one input: the main file, NUL, the .node.
for ele in "$corpus"/ele/*.ele tests/data/*.poly; do
  node="${ele%.*}.node"
  [[ -f "$node" ]] || continue
  dest=mesh3_ele
  [[ "$ele" == *.poly ]] && dest=poly
  { cat "$ele"; printf '\0'; cat "$node"; } > "$seeds/$dest/pair_$(basename "$ele")"
done

mkdir -p build-fuzz/findings
# UBSan reports abort (the build has -fno-sanitize-recover); leaks are findings.
export ASAN_OPTIONS="detect_leaks=1 ${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="halt_on_error=1 print_stacktrace=1 ${UBSAN_OPTIONS:-}"
failed=()
for name in "${names[@]}"; do
  mkdir -p "build-fuzz/corpus/$name"
  log="build-fuzz/fuzz_$name.log"
  echo "fuzz: $name for ${seconds} s"
  if build-fuzz/fuzz/fuzz_"$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="build-fuzz/findings/$name-" \
    "build-fuzz/corpus/$name" "$seeds/$name" > "$log" 2>&1; then
    # e.g. "#123456 DONE cov: 1234 ft: 2345 corp: 321/45Kb ..."
    grep -E "DONE|stat::number_of_executed_units" "$log" | tr '\n' ' ' | sed 's/^/  /'
    echo
  else
    echo "fuzz: $name FAILED; the end of $log:"
    tail -n 40 "$log"
    failed+=("$name")
  fi
done
# The harnesses' scratch folders (vdt-fuzz-PID), of the processes that have
# ended only: another fuzz run at the same time keeps its own (a campaign
# beside CI's run lost its folder, and its harness aborted, that way).
for d in /dev/shm/vdt-fuzz-*; do
  [[ -d "$d" ]] || continue
  kill -0 "${d##*-}" 2> /dev/null || rm -rf "$d"
done
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "fuzz: findings in ${failed[*]} (build-fuzz/findings/)"
  exit 1
fi
echo "fuzz: no findings"
