#!/usr/bin/env bash
# facet's software backend against Mesa, issue 5's bar: scripts/compare-mesa.sh
#
# For each SPHERE10K scene (../shared/bench/sphere10k-{gouraud,textured}.gltf) it
# renders facet-render's picture on the software backend and on the GLES2
# backend (--backend gles2: Mesa llvmpipe through EGL surfaceless, held to
# OpenGL ES 2.0) at 800x480 and prints facet-image-diff's line: % of pixels with
# a colour channel off by more than 24 levels, mean absolute difference per
# channel, largest difference. With --timing it also times facet-bench on both
# backends (--frames after --warmup, default 100 after 10; a GLES2 frame ends
# with the read-back of its pixels) with LP_NUM_THREADS=0 (llvmpipe in the calling thread, one
# core, pinned with taskset when there) and with llvmpipe's default threads,
# and prints soft/Mesa ratios.
#
#   scripts/compare-mesa.sh [--build DIR] [--check PERCENT] [--timing]
#                           [--driver llvmpipe|softpipe] [--frames N] [--warmup K] [--out DIR]
#                           [--render EXE] [--diff EXE] [--bench EXE] [--scenes DIR]
#
# --build: where the tools are (default build/release); --render, --diff,
# --bench name them one by one. --check P: exit 1 unless every scene has under
# P % of its pixels off (the ctest passes 1). Exit 77 when facet-render finds no
# EGL/GLES2 driver (exit 5; ctest's skip), 2 for a bad command line.
#
# Mesa's picture used to come from facet-mesa-reference, a stand-alone EGL +
# GLES2 program with shaders of its own; it is now facet's GLES2 backend, which
# draws docs/MATERIALS.md's model as the software backend does. Its --linear
# (no sRGB decode or encode, the peers' setup) is gone: the backend has no
# linear-output mode, so there is nothing honest to compare such a picture with.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)

build=$repo/build/release
scenes=$repo/../shared/bench
out=$repo/out/compare-mesa
render="" diff="" bench=""
check="" timing=0 driver=llvmpipe frames=100 warmup=10

usage() { sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//' >&2; exit 2; }
while (($#)); do
  case $1 in
    --build) build=$2; shift 2 ;;
    --check) check=$2; shift 2 ;;
    --timing) timing=1; shift ;;
    --driver) driver=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    --warmup) warmup=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --render) render=$2; shift 2 ;;
    --diff) diff=$2; shift 2 ;;
    --bench) bench=$2; shift 2 ;;
    --scenes) scenes=$2; shift 2 ;;
    *) usage ;;
  esac
done
render=${render:-$build/apps/facet-render/facet-render}
diff=${diff:-$build/bench/mesa_reference/facet-image-diff}
bench=${bench:-$build/apps/facet-bench/facet-bench}
for tool in "$render" "$diff"; do
  [[ -x $tool ]] || { echo "compare-mesa: $tool is not built (cmake --build $build)" >&2; exit 2; }
done
mkdir -p "$out"

# Mesa's software rasterizer even where a GPU driver is installed, held to ES 2.0.
export LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=$driver MESA_GLES_VERSION_OVERRIDE=2.0
pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)

# on_mesa TOOL ARGS...: a tool run with --backend gles2, exit 5 (no driver)
# turned into ctest's skip.
on_mesa() {
  local status=0
  "$@" --backend gles2 || status=$?
  if ((status == 5)); then
    echo "compare-mesa: skipped, no EGL/GLES2 driver (--backend gles2 exit 5)" >&2
    exit 77
  fi
  return "$status"
}

# median_of LINE: the median_ms= value of a facet-bench line.
median_of() { sed -n 's/.* median_ms=\([0-9.]*\).*/\1/p' <<<"$1"; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }

failed=0
for name in sphere10k-gouraud sphere10k-textured; do
  gltf=$scenes/$name.gltf
  "$render" "$gltf" --size 800x480 --out "$out/$name.facet.png"
  on_mesa "$render" "$gltf" --size 800x480 --out "$out/$name.mesa.png"
  status=0
  "$diff" "$out/$name.facet.png" "$out/$name.mesa.png" ${check:+--max-off-percent "$check"} || status=$?
  if ((status == 6)); then
    echo "compare-mesa: $name: not under $check % of pixels off by more than 24" >&2
    failed=1
  elif ((status != 0)); then
    exit "$status"
  fi
  ((timing)) || continue
  facet_line=$("${pin[@]}" "$bench" "$gltf" --size 800x480 --frames "$frames" --warmup "$warmup")
  one_core=$(LP_NUM_THREADS=0 on_mesa "${pin[@]}" "$bench" "$gltf" --size 800x480 --frames "$frames" \
             --warmup "$warmup")
  threaded=$(on_mesa "$bench" "$gltf" --size 800x480 --frames "$frames" --warmup "$warmup")
  printf '%s\n%s\n%s\n' "$facet_line" "$one_core" "$threaded"
  facet_ms=$(median_of "$facet_line")
  echo "compare-mesa: $name facet_ms=$facet_ms mesa_${driver}_1core_ms=$(median_of "$one_core")" \
       "mesa_${driver}_default_ms=$(median_of "$threaded")" \
       "ratio_1core=$(ratio "$facet_ms" "$(median_of "$one_core")")" \
       "ratio_default=$(ratio "$facet_ms" "$(median_of "$threaded")")"
done
exit "$failed"
