#!/usr/bin/env bash
# Set up and build with warnings as errors, check the formatting, then run
# every test.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh -DVDT_WERROR=ON
scripts/check_format.sh
cd build
ctest --output-on-failure -j "$(nproc)"
