#!/usr/bin/env bash
# Prepares the emulated ARM board (docs/BOARD.md) from Debian packages only and
# prints the folder that holds its kernel (vmlinuz) and initramfs (initrd.cpio.gz).
#
# The kernel is the one Debian serves now: the ABI is what the
# linux-image-arm64:arm64 metapackage depends on, the version is apt's candidate
# for it, so nothing here names a version. Image, headers, kbuild and source of
# that version are downloaded and unpacked (never installed), the drivers Debian
# does not build (irq_sim, gpio-sim, vkms) are cross-built against the headers,
# and the initramfs gets busybox, /init and the modules the tests need.
#
# Everything is cached (FACET_BOARD_CACHE, default ~/.cache/facet-board):
#   debs/<set>/      the .debs of one version set (<abi>_<version>_<busybox>)
#   <set>-<hash>/    what was built from it, <hash> being that of this folder's
#                    scripts, so an edited init or Kbuild builds again
#   last-good        the set that last prepared and booted; when the mirror has
#                    moved and the new set fails (gone, or does not build), the
#                    board falls back to it
# A warm run finds <set>-<hash>/ready and spends only apt-cache's time.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
cache=${FACET_BOARD_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/facet-board}
# The modules the guest loads (their dependencies come with them): the drivers
# under test, virtio-mmio and 9p for the shared root, configfs for gpio-sim.
wanted_modules=(configfs irq_sim gpio_sim uinput evdev vivid vkms virtio_mmio 9pnet_virtio 9p)

log() { echo "board-prepare: $*" >&2; }

# The hash of the scripts that shape what is built: a change rebuilds.
scripts_hash() {
  cat "$here/prepare.sh" "$here/init" "$here/kmod/Kbuild" "$here/kmod/irq_sim_module.c" |
    sha256sum | cut -c1-12
}

# resolve_set: the version set apt serves now, as "<abi> <version> <busybox>".
resolve_set() {
  local abi version busybox
  abi=$(apt-cache depends linux-image-arm64:arm64 2>/dev/null |
    sed -n 's/^ *Depends: linux-image-\(.*-arm64\):arm64$/\1/p' | head -n 1)
  [[ -n $abi ]] || return 1
  # One apt-cache call for both candidates (each call reads apt's whole cache).
  read -r version busybox < <(apt-cache policy "linux-image-$abi:arm64" busybox-static:arm64 2>/dev/null |
    awk '/^[^ ]/ {package = $1} /^ *Candidate:/ {candidate[package] = $2}
         END {print candidate["linux-image-'"$abi"':arm64:"], candidate["busybox-static:arm64:"]}')
  [[ -n $version && $version != "(none)" && -n $busybox && $busybox != "(none)" ]] || return 1
  echo "$abi $version $busybox"
}

# set_name <abi> <version> <busybox>: a folder name (no ':' from the epoch).
set_name() { echo "$1_$2_$3" | tr ':' '+'; }

# download_set <dir> <abi> <version> <busybox>: the set's .debs, into <dir>.
download_set() {
  local dir=$1 abi=$2 version=$3 busybox=$4 series tmp
  series=${abi%%.0-*}            # 6.1.0-59-arm64 -> 6.1
  tmp=$(mktemp -d)
  chmod 777 "$tmp"               # apt's _apt user downloads into it
  if ! (cd "$tmp" && apt-get download -qq \
      "linux-image-$abi:arm64=$version" "linux-headers-$abi:arm64=$version" \
      "linux-headers-${abi%-arm64}-common=$version" "linux-kbuild-$series=$version" \
      "linux-source-$series=$version" "busybox-static:arm64=$busybox"); then
    rm -rf "$tmp"
    return 1
  fi
  printf 'abi=%s\nversion=%s\nbusybox=%s\n' "$abi" "$version" "$busybox" >"$tmp/versions"
  chmod 755 "$tmp"
  mkdir -p "$(dirname "$dir")"
  rm -rf "$dir"
  mv "$tmp" "$dir"
}

# unpack <debs> <work>: image, headers (with kbuild) and the driver sources.
unpack() {
  local debs=$1 work=$2 abi series
  abi=$(sed -n 's/^abi=//p' "$debs/versions")
  series=${abi%%.0-*}
  mkdir -p "$work/img" "$work/hdr" "$work/src" "$work/bb"
  dpkg-deb -x "$debs"/linux-image-"$abi"_*.deb "$work/img"
  dpkg-deb -x "$debs"/linux-headers-"$abi"_*.deb "$work/hdr"
  dpkg-deb -x "$debs"/linux-headers-"${abi%-arm64}"-common_*.deb "$work/hdr"
  # The headers' scripts/ and tools/ are links to ../../lib/linux-kbuild-<series>:
  # unpacked beside them, the host tools (fixdep, modpost) are of the same version.
  dpkg-deb -x "$debs"/linux-kbuild-"$series"_*.deb "$work/hdr"
  dpkg-deb -x "$debs"/busybox-static_*.deb "$work/bb"
  # The arm64 headers' Makefile includes the common part by its installed path.
  sed -i "s|^include /usr/src/linux-headers-${abi%-arm64}-common/Makefile|include \$(abspath \$(dir \$(lastword \$(MAKEFILE_LIST)))/../linux-headers-${abi%-arm64}-common/Makefile)|" \
    "$work/hdr/usr/src/linux-headers-$abi/Makefile"
  local top=linux-source-$series
  dpkg-deb --fsys-tarfile "$debs"/linux-source-"$series"_*.deb | tar -xO "./usr/src/$top.tar.xz" |
    tar -C "$work/src" -xJ "$top/drivers/gpio/gpio-sim.c" "$top/drivers/gpio/gpiolib.h" \
      "$top/kernel/irq/irq_sim.c" "$top/drivers/gpu/drm/vkms"
  mv "$work/src/$top" "$work/src/linux"
}

# build_modules <work>: irq_sim, gpio-sim and vkms for the downloaded kernel.
build_modules() {
  local work=$1 src=$1/src/linux kmod=$1/kmod abi
  abi=$(ls "$work/img/lib/modules")
  mkdir -p "$kmod/vkms"
  cp "$here/kmod/Kbuild" "$here/kmod/irq_sim_module.c" "$kmod/"
  cp "$src/drivers/gpio/gpio-sim.c" "$src/drivers/gpio/gpiolib.h" "$kmod/"
  cp "$src/kernel/irq/irq_sim.c" "$kmod/irq_sim_impl.c"
  # irq_to_desc() is not exported to modules; generic_handle_irq_safe() is, and
  # runs the same handler. The build fails below if the line has changed.
  sed -i 's|handle_simple_irq(irq_to_desc(irqnum));|generic_handle_irq_safe(irqnum);|' "$kmod/irq_sim_impl.c"
  grep -q 'generic_handle_irq_safe(irqnum);' "$kmod/irq_sim_impl.c" ||
    { log "irq_sim.c of this kernel no longer has the line the module build patches"; return 1; }
  cp "$src"/drivers/gpu/drm/vkms/*.[ch] "$kmod/vkms/"
  # vkms's own Makefile builds only with CONFIG_DRM_VKMS, which Debian leaves off:
  # the same object list, built unconditionally.
  # shellcheck disable=SC2016 # $(CONFIG_DRM_VKMS) is make's, not the shell's
  sed 's/^obj-\$(CONFIG_DRM_VKMS)[[:space:]]*+=/obj-m +=/' "$src/drivers/gpu/drm/vkms/Makefile" >"$kmod/vkms/Makefile"
  grep -q '^obj-m += vkms.o' "$kmod/vkms/Makefile" ||
    { log "vkms's Makefile of this kernel has no obj-\$(CONFIG_DRM_VKMS) line"; return 1; }
  make -s -C "$work/hdr/usr/src/linux-headers-$abi" M="$kmod" ARCH=arm64 \
    CROSS_COMPILE=aarch64-linux-gnu- -j2 modules >&2
}

# module_index <dir...>: "name path" for every .ko, '-' spelled '_' as modinfo does.
module_index() {
  find "$@" -name '*.ko' | while read -r path; do
    local name=${path##*/}
    name=${name%.ko}
    echo "${name//-/_} $path"
  done
}

# module_depends <ko>: the modules it needs, from its .modinfo section.
module_depends() { tr '\0' '\n' <"$1" | sed -n 's/^depends=//p' | tr ',-' ' _'; }

# load_order <index> <modules...>: dependencies first, each module once.
load_order() {
  local index=$1
  shift
  declare -A path_of=() seen=()
  while read -r name path; do path_of[$name]=${path_of[$name]:-$path}; done <"$index"
  visit() {
    local name=$1 dep
    [[ -z ${seen[$name]:-} ]] || return 0
    seen[$name]=1
    [[ -n ${path_of[$name]:-} ]] || { log "module $name is not in the kernel package (built in?)"; return 1; }
    for dep in $(module_depends "${path_of[$name]}"); do visit "$dep"; done
    echo "$name ${path_of[$name]}"
  }
  local module
  for module in "$@"; do visit "$module"; done
}

# make_initramfs <work> <out>: /init, busybox and the modules, nothing else.
make_initramfs() {
  local work=$1 out=$2 root=$1/initramfs abi
  abi=$(ls "$work/img/lib/modules")
  mkdir -p "$root/bin" "$root/lib/modules" "$root/proc" "$root/sys" "$root/dev" "$root/host"
  cp "$work/bb/bin/busybox" "$root/bin/busybox"
  ln -s busybox "$root/bin/sh"   # /init's interpreter; init links the other applets
  cp "$here/init" "$root/init"
  chmod 755 "$root/init"
  module_index "$work/img/lib/modules/$abi/kernel" "$work/kmod" >"$work/modules.index"
  load_order "$work/modules.index" "${wanted_modules[@]}" >"$work/modules.order"
  local name path
  : >"$root/lib/modules/load-order"
  while read -r name path; do
    cp "$path" "$root/lib/modules/$name.ko"
    echo "$name $(module_options "$name")" >>"$root/lib/modules/load-order"
  done <"$work/modules.order"
  (cd "$root" && find . | cpio -o -H newc --quiet) | gzip -1 >"$out"
}

# module_options <name>: the parameters the guest loads a module with.
module_options() {
  case $1 in
    vivid) echo "n_devs=1 node_types=0x1" ;;  # one device, a video capture node only
    # fbdev emulation with a virtual height of two screens, for FBIOPAN_DISPLAY.
    drm_kms_helper) echo "drm_fbdev_overalloc=200" ;;
    *) echo "" ;;
  esac
}

# build_set <set> <key>: unpack the set's .debs and build the board into <key>/.
build_set() {
  local set=$1 key=$2 work
  work=$(mktemp -d "$cache/build.XXXXXX")
  # A subshell of its own with -e, outside any `if`: bash ignores -e in a
  # function called from a condition, and a failed step must stop the build.
  local status=0
  set +e
  (
    set -e
    unpack "$cache/debs/$set" "$work"
    build_modules "$work"
    make_initramfs "$work" "$work/initrd.cpio.gz"
    abi=$(ls "$work/img/lib/modules")
    mkdir -p "$work/out"
    cp "$work/img/boot/vmlinuz-$abi" "$work/out/vmlinuz"
    mv "$work/initrd.cpio.gz" "$work/out/"
    cp "$cache/debs/$set/versions" "$work/out/"
    cut -d' ' -f1 "$work/modules.order" >"$work/out/modules"
    echo "$set" >"$work/out/set"
    touch "$work/out/ready"
    rm -rf "${cache:?}/$key"
    mv "$work/out" "$cache/$key"
  )
  status=$?
  set -e
  rm -rf "$work"
  return "$status"
}

# prepare <abi> <version> <busybox>: the board of that set, downloaded if need be.
prepare() {
  local set key
  set=$(set_name "$@")
  key=$set-$(scripts_hash)
  if [[ -f $cache/$key/ready ]]; then echo "$cache/$key"; return 0; fi
  if [[ ! -f $cache/debs/$set/versions ]]; then
    log "downloading $set"
    download_set "$cache/debs/$set" "$@" || { log "apt could not download the set $set"; return 1; }
  fi
  log "building $key"
  build_set "$set" "$key" || { log "the set $set did not build"; return 1; }
  [[ -f $cache/last-good ]] || echo "$set" >"$cache/last-good"
  prune "$set" "$key"
  echo "$cache/$key"
}

# prune <set> <key>: keeps the .debs of <set> and of last-good, and one build,
# <key>: the fallback rebuilds from its .debs.
prune() {
  local keep=$1 key=$2 good="" entry
  [[ ! -f $cache/last-good ]] || good=$(cat "$cache/last-good")
  for entry in "$cache"/debs/*; do
    [[ ${entry##*/} == "$keep" || ${entry##*/} == "$good" ]] || rm -rf "$entry"
  done
  for entry in "$cache"/*_*; do
    [[ ! -e $entry || ${entry##*/} == "$key" ]] || rm -rf "$entry"
  done
}

# fallback: the last set that worked, from its cached .debs.
fallback() {
  [[ -f $cache/last-good ]] || { log "no earlier set to fall back to ($cache/last-good)"; return 1; }
  local set
  set=$(cat "$cache/last-good")
  [[ -f $cache/debs/$set/versions ]] || { log "the last good set $set has no cached .debs"; return 1; }
  log "falling back to the last good set $set"
  local abi version busybox
  abi=$(sed -n 's/^abi=//p' "$cache/debs/$set/versions")
  version=$(sed -n 's/^version=//p' "$cache/debs/$set/versions")
  busybox=$(sed -n 's/^busybox=//p' "$cache/debs/$set/versions")
  prepare "$abi" "$version" "$busybox"
}

main() {
  mkdir -p "$cache/debs"
  # One preparation at a time per cache: two clones testing at once share it.
  exec 9>"$cache/lock"
  flock 9
  local current
  if current=$(resolve_set); then
    # shellcheck disable=SC2086
    prepare $current && return 0
  else
    log "apt serves no linux-image-arm64:arm64 (dpkg --add-architecture arm64, then apt-get update)"
  fi
  fallback
}

main "$@"
