#!/usr/bin/env bash
# Makes facet's .deb for a target with CPack and installs it with dpkg into an
# empty Debian root (a dpkg database and nothing else), as a firmware image build
# would install it into the board's root filesystem:
#
#   tests/sysroot/check-deb.sh TARGET [FLAVOUR]
#
# Needs scripts/stage-install.sh TARGET [FLAVOUR] first (it configures the build
# tree with the target's Debian layout, and cpack runs in that tree). Checks that the package says the target's
# Debian architecture, depends on libpng when it holds PNG code, and installs
# exactly the files of the staged install. The .deb stays in
# build/packages/<variant>/.
set -euo pipefail
source "$(dirname "$0")/../../scripts/firmware-targets.sh"

(($# >= 1)) || firmware_fail "usage: $0 TARGET [fixed|float|minimal]"
target=$1
flavour=${2:-fixed}
firmware_flavour_options "$flavour" >/dev/null
variant=$(firmware_variant "$target" "$flavour")
build_dir=$(firmware_staged_build_dir "$target" "$flavour")
stage=$(firmware_stage_dir "$target" "$flavour")
expected_arch=$(firmware_debian_arch "$target")

step() { echo "check-deb: $variant: $*"; }

packages=$firmware_dir/packages/$variant
rm -rf "$packages"
cpack --config "$build_dir/CPackConfig.cmake" -G DEB -B "$packages" >"$build_dir/cpack.log" 2>&1 || {
  cat "$build_dir/cpack.log" >&2
  firmware_fail "cpack failed"
}
debs=("$packages"/facet_*.deb)
if ((${#debs[@]} != 1)) || [[ ! -f ${debs[0]} ]]; then
  firmware_fail "expected one facet_*.deb in $packages"
fi
deb=${debs[0]}
step "made $(basename "$deb") ($(stat -c %s "$deb") bytes)"

arch=$(dpkg-deb --field "$deb" Architecture)
[[ $arch == "$expected_arch" ]] || firmware_fail "Architecture: $arch, expected $expected_arch"
depends=$(dpkg-deb --field "$deb" Depends)
step "Architecture: $arch; Depends: $depends"
if [[ -n $(find "$stage" -name libfacet_png.a) ]]; then
  [[ $depends == *libpng-dev* ]] || firmware_fail "libfacet_png.a is packaged but libpng-dev is not a dependency"
fi
# armel links setup-cross.sh's static libpng into the apps; elsewhere they load libpng16.so.16.
if [[ -e $stage/usr/bin/facet-render ]] && [[ $(readelf -d "$stage/usr/bin/facet-render") == *"[libpng16.so"* ]]; then
  [[ $depends == *libpng16-16* ]] || firmware_fail "facet-render loads libpng16 but libpng16-16 is not a dependency"
fi

root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
mkdir -p "$root"/var/lib/dpkg/{info,updates} "$root/var/log"
touch "$root/var/lib/dpkg/status"
dpkg_root=(dpkg --root="$root" --log=/dev/null)
((EUID == 0)) || dpkg_root+=(--force-not-root)
# The empty root has none of the dependencies and no foreign architecture set up.
"${dpkg_root[@]}" --force-depends --force-architecture --install "$deb" >"$build_dir/dpkg.log" 2>&1 || {
  cat "$build_dir/dpkg.log" >&2
  firmware_fail "dpkg --install failed"
}
status=$("${dpkg_root[@]}" --status facet | sed -n 's/^Status: //p')
[[ $status == "install ok installed" ]] || firmware_fail "dpkg says the package is '$status'"
diff -r "$stage/usr" "$root/usr" || firmware_fail "the package installed other files than the staged install"
step "dpkg installed $(find "$root/usr" -type f | wc -l) files, the same as the staged install: passed"
