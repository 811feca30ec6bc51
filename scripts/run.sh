#!/usr/bin/env bash
# Set up and build (scripts/setup.sh), then start vdt with the given arguments
# (none: the default scene).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh >&2
exec ./build/vdt "$@"
