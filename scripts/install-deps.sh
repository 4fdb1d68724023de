#!/usr/bin/env bash
# Installs the Debian 12 packages facet builds, tests and benchmarks with, and only
# those that are missing: a machine that has them all is left alone and apt's
# package lists are not refreshed. Runs as root, or through sudo when not root.
set -euo pipefail

packages=(
  build-essential g++ cmake ninja-build pkg-config
  # The compiler cache every build goes through where it is installed
  # (cmake/FacetCompilerCache.cmake).
  ccache
  libglm-dev libpng-dev libtinygltf-dev nlohmann-json3-dev libstb-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev
  valgrind
  # tests/gltf/check_particle_schema.py: the FACET_particle_emitter JSON Schema
  # (draft 2020-12) against the particle samples.
  python3-jsonschema
  # The GLES2 backend: facet::gles2 builds on EGL + GLESv2 and its tests run on
  # Mesa's EGL (surfaceless platform) with the llvmpipe/softpipe DRI driver;
  # facet::gles2_osmesa builds on OSMesa (libosmesa6-dev brings libosmesa6).
  libegl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri libosmesa6-dev
  # facet_probe and facet-probe (docs/PROBE.md): DRM cards and connectors,
  # evdev capabilities, GPIO chips through libgpiod 1.6 (Debian 12's v1 API);
  # libdrm for facet::drm_display too, the DRM/KMS dumb-buffer display
  # (FACET_WITH_DRM), and its host tests (tests/display/drm).
  libdrm-dev libevdev-dev libgpiod-dev
  # facet::window_display, the desktop simulator (docs/DISPLAY.md): SDL2 (with
  # libx11-dev), and its tests: Xvfb, which they start themselves, and XTest,
  # through which they send the window real X mouse and key events.
  libsdl2-dev xvfb libxtst-dev
  # facet::gbm_display (FACET_WITH_GBM): DRM/KMS through GBM and EGL for the
  # GLES2 backend, and its host tests (tests/display/gbm).
  libgbm-dev
  # The emulated ARM board (docs/BOARD.md): qemu-system-aarch64 boots it, cpio
  # packs its initramfs. Its kernel, headers, kbuild, source and busybox are
  # downloaded by toolchains/board/prepare.sh, not installed.
  qemu-system-arm cpio
  # The camera layer's MJPEG frames (backends/camera, FACET_WITH_JPEG): libjpeg-turbo.
  libjpeg62-turbo-dev
)

if ! command -v dpkg-query >/dev/null; then
  echo "install-deps: no dpkg-query; this script is for Debian 12" >&2
  exit 1
fi

missing=()
native=$(dpkg --print-architecture)
for package in "${packages[@]}"; do
  # With multiarch (toolchains/setup-cross.sh) a package may be installed for other
  # architectures too: only the native (or arch-independent) one counts here.
  if ! dpkg-query -W -f='${Architecture} ${Status}\n' "$package" 2>/dev/null |
       grep -qE "^($native|all) install ok installed$"; then
    missing+=("$package")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages are installed"
  exit 0
fi

if ((EUID == 0)); then
  as_root=()
elif command -v sudo >/dev/null; then
  as_root=(sudo)
else
  echo "install-deps: missing ${missing[*]}; run as root or install sudo" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
