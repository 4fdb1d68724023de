#!/usr/bin/env bash
# Builds facet and runs every test: scripts/test.sh [preset] (default: release;
# also debug, asan, fixed, see CMakePresets.json). Installs missing Debian packages
# first. The build goes to build/<preset>.
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}

scripts/install-deps.sh
cmake --preset "$preset"
cmake --build --preset "$preset"
ctest --preset "$preset"
