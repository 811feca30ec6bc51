#!/usr/bin/env bash
# Tests under a sanitizer, each in its own build folder build-SANITIZER/
# (after setup.sh's packages); .ci/run runs both:
#  address,undefined  every test of test_core (predicates, meshes, Delaunay,
#                     flips, validation, every file reader and writer),
#                     test_optim (energies, schemes), test_worker (the
#                     optimisation workers), test_ui (the panels) and
#                     test_render (the renderers, through OSMesa; Mesa's own
#                     lifetime allocations are the one LeakSanitizer
#                     suppression, scripts/lsan_mesa.supp), and test_app's
#                     command-line tests, which run the vdt of this folder,
#                     built with the same sanitizers (test_app depends on
#                     it): optimize, eval, render, figures, triangulate and
#                     the readers and writers they reach. A report in that
#                     vdt exits 86 and fails the test (cli_test_util.h).
#                     Not test_app's window tests (vdt gui under Xvfb,
#                     window_tests below): at exit Mesa's GLX driver is
#                     unloaded before LeakSanitizer looks, so its lifetime
#                     allocations come without a library name for the
#                     suppression to match; and they add 1.5 min at -j2.
#                     Without the leak check they pass (2026-12-25): run
#                     them by hand with
#                     ASAN_OPTIONS=detect_leaks=0 VDT_SANITIZE_EXCLUDE= \
#                       scripts/sanitize.sh address,undefined 'Viewer|Window'
#  thread             the threaded code: the tests of the optimisation
#                     workers, the stepping through them, the background
#                     geometry builder and the renderer that uses it.
# Usage: scripts/sanitize.sh [thread|address,undefined] [ctest -R regex]
# VDT_SANITIZE_TARGETS="test_x test_y" builds and runs other executables;
# VDT_SANITIZE_EXCLUDE (a ctest -E regex) replaces the default exclusion.
set -euo pipefail
cd "$(dirname "$0")/.."
sanitizer="${1:-thread}"
if [[ "$sanitizer" == thread ]]; then
  filter="${2:-Worker|Stepping|TetGeometryBuilder3|MeshRenderer3Background}"
  targets="${VDT_SANITIZE_TARGETS:-test_worker test_render test_optim}"
else
  filter="${2:-.}"
  targets="${VDT_SANITIZE_TARGETS:-test_core test_optim test_worker test_ui test_render test_app}"
fi
# test_app's tests that open a window (the header says why they are left
# out), and its 3D escape-and-restarts run: 100-120 s under ASan, the
# longest test of the stage, whose code test_optim's sliver escape and
# restart tests cover under ASan already.
window_tests='^(Viewer3Cli|ViewerMouse|ViewerSplit)\.|^Cli2\.Viewer(Window|Screenshot)|^Reliability\.(SmallWindows|CtrlCInTheWindow)'
exclude="${VDT_SANITIZE_EXCLUDE-$window_tests|^CliRestartsEscape\.EscapeAndRestartsIn3D\$}"
dir="build-${sanitizer//,/-}"
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# -O1 -g1: line numbers in the reports, and a faster build
# than RelWithDebInfo's -O2 -g (in CI the build takes the time,
# the tests run in seconds).
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DVDT_SANITIZE="$sanitizer" -DVDT_BUILD_BENCH=OFF "${launcher[@]}" > /dev/null
# shellcheck disable=SC2086 # targets is a list
cmake --build "$dir" -j "$(nproc)" --target $targets
cd "$dir"
# Under TSan, the libraries that are not instrumented run on the calling
# thread: TBB (tests/tbb_thread_limit.cpp says why) and Mesa's llvmpipe,
# whose own thread pool's locking would read as races inside libOSMesa.
# That is the whole of the suppression: no TSan suppression file, no race
# report is ignored.
if [[ "$sanitizer" == thread ]]; then
  export VDT_TBB_THREADS=1 LP_NUM_THREADS=0
fi
# halt_on_error: the first race or undefined behaviour fails its test rather
# than scrolling past. exitcode=86: a report (a leak included) ends the
# process with 86, never a code that vdt itself exits with, so a report in a
# vdt run by test_app cannot pass for its expected exit 1 or 2
# (tests/app/cli_test_util.h fails any run of vdt that exits 86).
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 exitcode=86 ${TSAN_OPTIONS:-}"
export ASAN_OPTIONS="detect_leaks=1 exitcode=86 ${ASAN_OPTIONS:-}"
export LSAN_OPTIONS="suppressions=$PWD/../scripts/lsan_mesa.supp print_suppressions=0 ${LSAN_OPTIONS:-}"
export UBSAN_OPTIONS="halt_on_error=1 print_stacktrace=1 exitcode=86 ${UBSAN_OPTIONS:-}"
# -E _NOT_BUILT: the placeholders gtest_discover_tests leaves for the test
# executables this folder does not build.
ctest -R "$filter" -E "_NOT_BUILT${exclude:+|$exclude}" --output-on-failure -j "$(nproc)"
