#!/usr/bin/env bash
# Installs what cross builds of facet need on a Debian 12 amd64 host: the cross
# compilers for aarch64, armhf and armel, qemu-user to run their tests, and the
# target -dev packages through Debian multiarch (dpkg --add-architecture).
# Idempotent: installs only what is missing; `apt-get update` runs only then.
# Usage: toolchains/setup-cross.sh [aarch64] [armhf] [armel]   (default: all three)
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive

sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "setup-cross: needs root or sudo" >&2; exit 1; }
  sudo_cmd=(sudo)
fi

targets=("$@")
((${#targets[@]})) || targets=(aarch64 armhf armel)

declare -A debian_arch=([aarch64]=arm64 [armhf]=armhf [armel]=armel)
# Target libraries facet links or tests with; glm and CLI11 are header-only (arch all).
# aarch64 and armhf also get the libraries of the emulated board's device tests
# (tests/board: libdrm, libevdev, libgpiod; linux-libc-dev, with libc6-dev, has
# videodev2.h and uinput.h).
# aarch64 and armhf also get the GLES2 backend's and the GBM display's libraries
# (libegl-dev, libgles-dev, libgbm-dev) and Mesa's EGL and DRI drivers, which
# its smoke tests run on under qemu-user (llvmpipe, EGL surfaceless) and the
# board's GBM test on vkms (kms_swrast) through the host's root.
declare -A target_libs=(
  [aarch64]="libpng-dev libgtest-dev libgmock-dev pkgconf libstdc++6 libdrm-dev libevdev-dev libgpiod-dev libjpeg62-turbo-dev"
  [armhf]="libpng-dev libgtest-dev libgmock-dev pkgconf libstdc++6 libdrm-dev libevdev-dev libgpiod-dev libjpeg62-turbo-dev"
  # armel has no security mirror, so its libpng16-16/zlib1g lag the amd64 versions and
  # Multi-Arch: same refuses to install them beside amd64's: see armel_private_libs.
  # Its tests run on the cross toolchain's own libc and libstdc++ (qemu -L).
  [armel]="libgtest-dev libgmock-dev pkgconf"
)
gles2_libs="libegl-dev libgles-dev libgbm-dev libegl-mesa0 libgl1-mesa-dri"
target_libs[aarch64]+=" $gles2_libs"
target_libs[armhf]+=" $gles2_libs"
# Where armel's libpng and zlib are unpacked (static archives only, linked into
# the binaries, so qemu needs no target copy of them at run time).
armel_root=/opt/facet-cross/arm-linux-gnueabi

missing=()
want() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed" || missing+=("$1"); }

want qemu-user
want libglm-dev
want libcli11-dev
for t in "${targets[@]}"; do
  arch=${debian_arch[$t]:-}
  [[ -n "$arch" ]] || { echo "setup-cross: unknown target '$t' (aarch64, armhf, armel)" >&2; exit 2; }
  want "crossbuild-essential-$arch"
  if ! dpkg --print-foreign-architectures | grep -qx "$arch"; then
    "${sudo_cmd[@]}" dpkg --add-architecture "$arch"
  fi
  for lib in ${target_libs[$t]}; do want "$lib:$arch"; done
done

updated=0
if ((${#missing[@]} > 0)); then
  echo "setup-cross: installing ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -qq
  updated=1
  # --no-remove: fail rather than remove anything. Multi-Arch: same packages must have
  # one version on every architecture, so some amd64 packages may be upgraded.
  "${sudo_cmd[@]}" apt-get install -y -qq --no-remove "${missing[@]}"
fi

# armel's libpng and zlib: downloaded and unpacked, not installed.
armel_private_libs() {
  [[ -f $armel_root/usr/lib/arm-linux-gnueabi/libpng16.a && -f $armel_root/usr/lib/arm-linux-gnueabi/libz.a ]] &&
    grep -q "^prefix=$armel_root/usr\$" "$armel_root"/usr/lib/arm-linux-gnueabi/pkgconfig/libpng16.pc && return
  ((updated)) || "${sudo_cmd[@]}" apt-get update -qq
  local tmp
  tmp=$(mktemp -d)
  chmod 755 "$tmp"
  (cd "$tmp" && apt-get download -qq libpng-dev:armel zlib1g-dev:armel 2>/dev/null)
  "${sudo_cmd[@]}" mkdir -p "$armel_root"
  for deb in "$tmp"/*.deb; do "${sudo_cmd[@]}" dpkg-deb -x "$deb" "$armel_root"; done
  # Keep the static archives only: the shared ones would need the same lag at run time.
  "${sudo_cmd[@]}" find "$armel_root" -name '*.so*' -delete
  # Their .pc files name /usr; point them at where they are.
  "${sudo_cmd[@]}" sed -i "s|^prefix=/usr\$|prefix=$armel_root/usr|" "$armel_root"/usr/lib/arm-linux-gnueabi/pkgconfig/*.pc
  rm -rf "$tmp"
  echo "setup-cross: unpacked armel libpng and zlib into $armel_root"
}
for t in "${targets[@]}"; do [[ $t == armel ]] && armel_private_libs; done

# armel's libjpeg-turbo (the camera's MJPEG frames), as its libpng: Multi-Arch: same
# refuses libjpeg62-turbo:armel beside amd64's, so its static archive is unpacked
# into the same root, its .pc file pointed there.
armel_private_jpeg() {
  [[ -f $armel_root/usr/lib/arm-linux-gnueabi/libjpeg.a ]] &&
    grep -q "^prefix=$armel_root/usr\$" "$armel_root"/usr/lib/arm-linux-gnueabi/pkgconfig/libjpeg.pc && return
  "${sudo_cmd[@]}" apt-get update -qq
  local tmp
  tmp=$(mktemp -d)
  chmod 755 "$tmp"
  (cd "$tmp" && apt-get download -qq libjpeg62-turbo-dev:armel 2>/dev/null)
  "${sudo_cmd[@]}" mkdir -p "$armel_root"
  "${sudo_cmd[@]}" dpkg-deb -x "$tmp"/*.deb "$armel_root"
  "${sudo_cmd[@]}" find "$armel_root" -name 'libjpeg.so*' -delete
  "${sudo_cmd[@]}" sed -i "s|^prefix=/usr\$|prefix=$armel_root/usr|" "$armel_root"/usr/lib/arm-linux-gnueabi/pkgconfig/libjpeg.pc
  rm -rf "$tmp"
  echo "setup-cross: unpacked armel libjpeg-turbo into $armel_root"
}
for t in "${targets[@]}"; do [[ $t == armel ]] && armel_private_jpeg; done
echo "setup-cross: ready for ${targets[*]}"
