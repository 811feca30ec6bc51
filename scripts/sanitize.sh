#!/usr/bin/env bash
# The threaded code under a sanitizer: builds into build-SANITIZER/ (after
# setup.sh's packages) and runs the tests of the optimisation workers, the
# background geometry builder and the renderer that uses it.
# Usage: scripts/sanitize.sh [thread|address,undefined] [ctest -R regex]
set -euo pipefail
cd "$(dirname "$0")/.."
sanitizer="${1:-thread}"
filter="${2:-Worker|Stepping|TetGeometryBuilder3|MeshRenderer3Background}"
dir="build-${sanitizer//,/-}"
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVDT_SANITIZE="$sanitizer" \
  -DVDT_BUILD_BENCH=OFF > /dev/null
cmake --build "$dir" -j "$(nproc)" --target test_worker test_render test_optim
cd "$dir"
# Under TSan, the libraries that are not instrumented run on the calling
# thread: TBB (tests/tbb_thread_limit.cpp says why) and Mesa's llvmpipe,
# whose own thread pool's locking would read as races inside libOSMesa.
if [[ "$sanitizer" == thread ]]; then
  export VDT_TBB_THREADS=1 LP_NUM_THREADS=0
fi
# halt_on_error: the first race fails its test rather than scrolling past.
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 ${TSAN_OPTIONS:-}"
export ASAN_OPTIONS="detect_leaks=1 ${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="halt_on_error=1 print_stacktrace=1 ${UBSAN_OPTIONS:-}"
ctest -R "$filter" --output-on-failure -j "$(nproc)"
