# shellcheck shell=bash
# Shared by the firmware scripts (stage-install, size-report, bench-qemu and
# tests/sysroot/*): what each target facet is cross-built for is called, and where
# its build tree and staged install live. Source it; it defines functions only.
#
# A target is amd64 (this host), aarch64, armhf or armel. A variant is a target
# plus a flavour: "fixed" (the default: FACET_FIXED_POINT=ON, what a device without
# a fast FPU wants), "float", or "minimal" (fixed, and only the libraries a device
# links: FACET_MINIMAL=ON). Variant directories are named <target>, <target>-float
# and <target>-minimal under $FACET_FIRMWARE_DIR (default: build/ in the tree).

firmware_repo_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
firmware_dir=${FACET_FIRMWARE_DIR:-$firmware_repo_root/build}

firmware_fail() {
  echo "$(basename "$0"): $*" >&2
  exit 1
}

# GNU triplet of a target: the cross tools' prefix and the multiarch folder name.
firmware_triplet() {
  case $1 in
    amd64) echo x86_64-linux-gnu ;;
    aarch64) echo aarch64-linux-gnu ;;
    armhf) echo arm-linux-gnueabihf ;;
    armel) echo arm-linux-gnueabi ;;
    *) firmware_fail "unknown target '$1' (amd64, aarch64, armhf, armel)" ;;
  esac
}

# Debian architecture of a target: what its .deb must say.
firmware_debian_arch() {
  case $1 in
    amd64) echo amd64 ;;
    aarch64) echo arm64 ;;
    *) firmware_triplet "$1" >/dev/null && echo "$1" ;;
  esac
}

firmware_is_cross() { [[ $1 != amd64 ]]; }

# The toolchain file of a cross target; nothing for the host.
firmware_toolchain() {
  firmware_is_cross "$1" && echo "$firmware_repo_root/toolchains/$(firmware_triplet "$1").cmake"
  return 0
}

# Prefix of a target's binutils (strip, nm, size): "aarch64-linux-gnu-", or none.
firmware_tool_prefix() {
  firmware_is_cross "$1" && echo "$(firmware_triplet "$1")-"
  return 0
}

# The flavour's CMake options.
firmware_flavour_options() {
  case $1 in
    fixed) echo -DFACET_FIXED_POINT=ON ;;
    float) echo -DFACET_FIXED_POINT=OFF ;;
    minimal) echo -DFACET_FIXED_POINT=ON -DFACET_MINIMAL=ON ;;
    *) firmware_fail "unknown flavour '$1' (fixed, float, minimal)" ;;
  esac
}

# PNG for a target unless its libpng cannot be had. Debian's libpng-dev:armel cannot
# be installed beside amd64's (armel has no security mirror, so its libpng16-16 lags
# and Multi-Arch: same forbids mixed versions); toolchains/setup-cross.sh unpacks
# its static archives under /opt/facet-cross instead, and without them armel
# builds without PNG.
firmware_private_libs() { echo "/opt/facet-cross/$1/usr/lib/$1"; }
firmware_png_option() {
  local triplet
  triplet=$(firmware_triplet "$1")
  if [[ $1 == armel && ! -e /usr/lib/$triplet/libpng.so && ! -e $(firmware_private_libs "$triplet")/libpng16.a ]]; then
    echo -DFACET_WITH_PNG=OFF
  else
    echo -DFACET_WITH_PNG=ON  # also undoes an OFF cached before the libraries were there
  fi
}

firmware_variant() {
  if [[ $2 == fixed ]]; then echo "$1"; else echo "$1-$2"; fi
}
firmware_build_dir() { echo "$firmware_dir/firmware/$(firmware_variant "$1" "$2")"; }
firmware_stage_dir() { echo "$firmware_dir/stage/$(firmware_variant "$1" "$2")"; }
# stage-install.sh writes there which build tree a stage was installed from.
firmware_stage_record() { echo "$(firmware_stage_dir "$1" "$2").build-dir"; }
firmware_staged_build_dir() {
  local record
  record=$(firmware_stage_record "$1" "$2")
  [[ -f $record ]] || firmware_fail "no staged install of $1 ($2): run scripts/stage-install.sh $1 $2"
  cat "$record"
}

# The emulator a build tree runs target programs with (empty for the host), as
# the toolchain file chose it: one word per line, for mapfile.
firmware_emulator() {
  local cache=$1/CMakeCache.txt
  [[ -f $cache ]] || firmware_fail "no $cache"
  sed -n 's/^CMAKE_CROSSCOMPILING_EMULATOR:[A-Z]*=//p' "$cache" | tr ';' '\n' | sed '/^$/d'
}
