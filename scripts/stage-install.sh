#!/usr/bin/env bash
# Builds facet for one target and installs it into a staging root, laid out as the
# target's Debian root filesystem would have it (prefix /usr, libraries in the
# multiarch folder /usr/lib/<triplet>, which GNUInstallDirs picks only for a native
# build configured with prefix /usr), for a firmware image or for building against:
#
#   scripts/stage-install.sh TARGET [FLAVOUR] [--build-dir DIR] [CMAKE_OPTION...]
#
# TARGET: amd64 (this host), aarch64, armhf, armel. FLAVOUR: fixed (default), float
# or minimal (see scripts/firmware-targets.sh). A Release (-O2) build of the
# libraries and apps, no tests or microbenchmarks, in build/firmware/<variant>,
# installed with DESTDIR into build/stage/<variant>. Extra CMake options come last,
# so they win (e.g. -DFACET_SYSROOT=/path/to/board/rootfs). Rebuilds incrementally.
#
# --build-dir DIR stages an already configured build tree instead (CI passes the
# ARM presets' build/<preset>, built and tested before): it is only reconfigured
# with the staging layout and the flavour's options, which rebuild nothing when
# the flavour matches. The stage remembers its build tree for tests/sysroot/check-deb.sh.
set -euo pipefail
source "$(dirname "$0")/firmware-targets.sh"

(($# >= 1)) || firmware_fail "usage: $0 TARGET [fixed|float|minimal] [--build-dir DIR] [CMAKE_OPTION...]"
target=$1
shift
flavour=fixed
if (($# >= 1)) && [[ $1 != -* ]]; then
  flavour=$1
  shift
fi
triplet=$(firmware_triplet "$target")
build_dir=$(firmware_build_dir "$target" "$flavour")
stage_dir=$(firmware_stage_dir "$target" "$flavour")

# The prefix is given at install time (as CPack gives /usr), so a tree staged here
# keeps its configured prefix for a plain `cmake --install`.
layout=(-DCMAKE_INSTALL_LIBDIR="lib/$triplet")
firmware_flavour_options "$flavour" >/dev/null  # fails here on an unknown flavour
read -ra flavour_options <<<"$(firmware_flavour_options "$flavour")"
if [[ ${1:-} == --build-dir ]]; then
  (($# >= 2)) || firmware_fail "--build-dir needs a directory"
  build_dir=$(cd "$2" && pwd)
  shift 2
  [[ -f $build_dir/CMakeCache.txt ]] || firmware_fail "$build_dir is not a configured build tree"
  configure=(cmake -B "$build_dir" "${layout[@]}" "${flavour_options[@]}" "$@")
else
  configure=(cmake -S "$firmware_repo_root" -B "$build_dir" -G Ninja
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" "${layout[@]}"
    -DFACET_BUILD_TESTS=OFF -DFACET_BUILD_BENCH=OFF)
  toolchain=$(firmware_toolchain "$target")
  [[ -z $toolchain ]] || configure+=(-DCMAKE_TOOLCHAIN_FILE="$toolchain")
  configure+=("${flavour_options[@]}" "$(firmware_png_option "$target")" "$@")
fi

echo "stage-install: $target ($flavour) in $build_dir"
mkdir -p "$build_dir"
"${configure[@]}" >"$build_dir/stage-configure.log" 2>&1 || {
  cat "$build_dir/stage-configure.log" >&2
  firmware_fail "configure failed"
}
cmake --build "$build_dir" -j "$(nproc)" --target facet_installed
rm -rf "$stage_dir"
DESTDIR=$stage_dir cmake --install "$build_dir" --prefix /usr >/dev/null
echo "$build_dir" >"$(firmware_stage_record "$target" "$flavour")"
echo "stage-install: staged $target ($flavour) into $stage_dir:"
(cd "$stage_dir" && find . -type f ! -path './usr/include/*' | sort | sed 's/^\./    /')
echo "    (and $(find "$stage_dir/usr/include" -name '*.h' | wc -l) headers under /usr/include/facet)"
