#!/usr/bin/env bash
# The GLES2 backend on Mesa's software drivers against the software backend:
# scripts/bench-gles2.sh
#
# For SPHERE10K (../shared/bench/sphere10k-gouraud.gltf, sphere10k-textured.gltf)
# at 800x480 and the built-in `handheld` scene at 320x240, in one run, it times
# facet-bench with --backend soft and with --backend gles2 on three Mesa
# drivers: llvmpipe with one rasterizer thread (LP_NUM_THREADS=1), llvmpipe with
# its default threads (one per core), and softpipe (GALLIUM_DRIVER=softpipe).
# Every gles2 run has LIBGL_ALWAYS_SOFTWARE=1 MESA_GLES_VERSION_OVERRIDE=2.0.
# soft, llvmpipe 1 thread and softpipe run pinned to one core (taskset -c 0,
# where there is taskset); llvmpipe's default threads run on every core. It
# prints each facet-bench line as it comes, then one table row per run: median
# and minimum ms a frame, the ratio gles2 median / soft median (measured in the
# same run), and memory_bytes (soft: its buffers; gles2: what it holds in GL
# plus its CPU copies, apps/common/tool_backend.h).
#
#   scripts/bench-gles2.sh [--build DIR] [--bench EXE] [--scenes DIR] [--frames N] [--warmup K]
#
# --build: where facet-bench is (default build/release); --bench names it.
# --scenes: where the SPHERE10K files are (default ../shared/bench). Where EGL
# cannot start (facet-bench exit 5) the gles2 rows say so and the script goes
# on; it exits 1 if no gles2 run worked, 2 for a bad command line.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
build=$repo/build/release
bench=""
scenes=$repo/../shared/bench
frames=50 warmup=5

usage() { sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//' >&2; exit 2; }
while (($#)); do
  case $1 in
    --build) build=$2; shift 2 ;;
    --bench) bench=$2; shift 2 ;;
    --scenes) scenes=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    --warmup) warmup=$2; shift 2 ;;
    *) usage ;;
  esac
done
bench=${bench:-$build/apps/facet-bench/facet-bench}
[[ -x $bench ]] || { echo "bench-gles2: no $bench (build the release preset first)" >&2; exit 2; }
for name in sphere10k-gouraud sphere10k-textured; do
  [[ -f $scenes/$name.gltf ]] || { echo "bench-gles2: no $scenes/$name.gltf (--scenes)" >&2; exit 2; }
done

pin=()
command -v taskset >/dev/null && pin=(taskset -c 0)
# Each run's stderr (the loader's warnings), shown only when the run fails.
errors=$(mktemp)
trap 'rm -f "$errors"' EXIT
field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<<"$2"; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }

# The runs: label | backend | pinned (1: one core) | environment.
runs=(
  "soft|soft|1|"
  "gles2 llvmpipe, 1 thread|gles2|1|GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=1"
  "gles2 llvmpipe, default threads|gles2|0|GALLIUM_DRIVER=llvmpipe"
  "gles2 softpipe|gles2|1|GALLIUM_DRIVER=softpipe"
)
cases=("$scenes/sphere10k-gouraud.gltf 800x480" "$scenes/sphere10k-textured.gltf 800x480" "handheld 320x240")

rows=() gles2_ok=0
for c in "${cases[@]}"; do
  read -r scene size <<<"$c"
  soft_ms=""
  for run in "${runs[@]}"; do
    IFS='|' read -r label backend pinned environment <<<"$run"
    # $environment unquoted on purpose: it is NAME=VALUE words for env.
    # shellcheck disable=SC2206
    command=(env LIBGL_ALWAYS_SOFTWARE=1 MESA_GLES_VERSION_OVERRIDE=2.0 $environment)
    ((pinned)) && command+=("${pin[@]}")
    command+=("$bench" "$scene" --backend "$backend" --size "$size" --frames "$frames" --warmup "$warmup")
    status=0
    line=$("${command[@]}" 2>"$errors") || status=$?
    name=$(basename "$scene" .gltf)
    if ((status == 5)); then
      rows+=("| $name | $size | $label | no EGL/GL ES 2.0 (exit 5) | | | |")
      continue
    elif ((status != 0)); then
      cat "$errors" >&2
      echo "bench-gles2: ${command[*]}: exit $status" >&2
      exit "$status"
    fi
    echo "$line"
    median=$(field median_ms "$line")
    [[ $backend == soft ]] && soft_ms=$median
    [[ $backend == gles2 ]] && gles2_ok=1
    min=$(field min_ms "$line") memory=$(field memory_bytes "$line")
    rows+=("| $name | $size | $label | $median | $min | $(ratio "$median" "$soft_ms") | $memory |")
  done
done

echo
echo "| scene | size | backend | median ms | min ms | / soft | memory bytes |"
echo "| --- | --- | --- | --- | --- | --- | --- |"
printf '%s\n' "${rows[@]}"
((gles2_ok)) || { echo "bench-gles2: no gles2 run worked (no EGL/GL ES 2.0 here)" >&2; exit 1; }
