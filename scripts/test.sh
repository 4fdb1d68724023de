#!/usr/bin/env bash
# Builds facet and runs every test: scripts/test.sh [preset [cmake options...]]
# (preset default: release; also debug, asan, fixed, see CMakePresets.json).
# Installs missing Debian packages first. The build goes to build/<preset>;
# .ci/run calls this with -DFACET_WERROR=ON for each of release, fixed and asan.
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
shift || true
jobs=$(nproc)

scripts/install-deps.sh
cmake --preset "$preset" "$@"
cmake --build --preset "$preset" -j "$jobs"
ctest --preset "$preset" -j "$jobs"
