#!/usr/bin/env bash
# Builds facet and runs every test: scripts/test.sh [preset [cmake options...]]
# (preset default: release; also debug, asan, fixed, see CMakePresets.json).
# Installs missing Debian packages first. The build goes to build/<preset>;
# .ci/run calls this with -DFACET_WERROR=ON for each of its full presets.
#
# The inner loop: scripts/test.sh --quick NAME [--preset P] [-- ARGS...]
#   NAME a test program (a target, e.g. soft_raster_tests): rebuilds just it
#        and runs it with ARGS (e.g. --gtest_filter='Clip*');
#   NAME a ctest label (e.g. golden, gltf, bitexact): rebuilds what changed
#        and runs the tests with that label.
# It configures the preset only where build/<P> does not exist yet, and skips
# the package check.
#
# The emulated ARM board (docs/BOARD.md): scripts/test.sh board [cmake options...]
# builds the device tests in build/aarch64 and build/armhf (configuring a preset
# only where it is not yet, or again with the options given) and boots the
# board once for both, through ctest's board preset (the board label).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)

quick() {
  local name=$1 preset=release
  shift
  if [[ ${1:-} == --preset ]]; then
    preset=${2:?--preset needs a name}
    shift 2
  fi
  [[ ${1:-} != -- ]] || shift
  local build=build/$preset
  [[ -f $build/CMakeCache.txt ]] || cmake --preset "$preset"
  # A program's output is its path in the build tree: tests/core/core_tests.
  if ninja -C "$build" -t targets all 2>/dev/null | grep -qE "^([^:]*/)?$name: CXX_EXECUTABLE_LINKER"; then
    cmake --build --preset "$preset" -j "$jobs" --target "$name"
    local binary
    binary=$(find "$build" -type f -name "$name" -perm -u+x | head -n 1)
    [[ -n $binary ]] || { echo "test.sh: $name was built but not found under $build" >&2; exit 1; }
    # Cross builds run their programs under qemu, as ctest does.
    local emulator
    emulator=$(sed -n 's/^CMAKE_CROSSCOMPILING_EMULATOR:[A-Z]*=//p' "$build/CMakeCache.txt" | tr ';' ' ')
    exec $emulator "$binary" "$@"
  fi
  cmake --build --preset "$preset" -j "$jobs"
  ctest --preset "$preset" -j "$jobs" -L "$name"
}

board() {
  toolchains/setup-cross.sh aarch64 armhf
  local preset
  for preset in aarch64 armhf; do
    if (($#)) || [[ ! -f build/$preset/CMakeCache.txt ]]; then cmake --preset "$preset" "$@"; fi
    cmake --build --preset "$preset" -j "$jobs" --target facet_board_tests
  done
  ctest --preset board
}

if [[ ${1:-} == board ]]; then
  shift
  scripts/install-deps.sh
  board "$@"
  exit
fi

if [[ ${1:-} == --quick ]]; then
  shift
  (($# >= 1)) || { echo "usage: scripts/test.sh --quick NAME [--preset P] [-- ARGS...]" >&2; exit 2; }
  quick "$@"
  exit
fi

preset=${1:-release}
shift || true
scripts/install-deps.sh
cmake --preset "$preset" "$@"
cmake --build --preset "$preset" -j "$jobs"
ctest --preset "$preset" -j "$jobs"
