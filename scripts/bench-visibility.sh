#!/usr/bin/env bash
# The software backend's visibility modes side by side (issue 6's benchmark):
# scripts/bench-visibility.sh
#
# For SPHERE10K (../shared/bench/sphere10k-gouraud.gltf) and the built-in
# `overdraw` scene, at 320x240 RGB565 and at 800x480 XRGB8888, it runs facet-bench
# in each visibility mode and thread count (full; band:16 and scanline:8 on 1
# and 2 threads; scanline, one row a band; full with 2x2 anti-aliasing) and
# prints one table row each: median and minimum ms a frame, the ratio to full
# mode measured in the same run, pixels shaded and the backend's working
# memory. With --instructions it adds callgrind's instructions a frame for the
# one-thread runs ((Ir of 3 frames - Ir of 1) / 2, valgrind needed).
#
#   scripts/bench-visibility.sh [--build DIR] [--frames N] [--warmup K] [--instructions]
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
build=$repo/build/release
frames=30 warmup=5 instructions=0
while (($#)); do
  case $1 in
    --build) build=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    --warmup) warmup=$2; shift 2 ;;
    --instructions) instructions=1; shift ;;
    *) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//' >&2; exit 2 ;;
  esac
done
bench=$build/apps/facet-bench/facet-bench
[[ -x $bench ]] || { echo "bench-visibility: no $bench (build the release preset first)" >&2; exit 1; }

field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<<"$2"; }

# instructions SCENE SIZE FORMAT MODE...: callgrind's instructions per frame.
instructions_per_frame() {
  local counts=()
  for n in 1 3; do
    valgrind --tool=callgrind --callgrind-out-file=/dev/null "$bench" "$@" --frames $n --warmup 0 2>&1 >/dev/null |
      sed -n 's/.*Collected : \([0-9]*\).*/\1/p' >/tmp/bench-visibility.$$ || true
    counts+=("$(cat /tmp/bench-visibility.$$)")
  done
  rm -f /tmp/bench-visibility.$$
  echo $(((counts[1] - counts[0]) / 2))
}

modes=("full:1" "band:16:1" "band:16:2" "scanline:8:1" "scanline:8:2" "scanline:1" "scanline:2" "full-aa:1")
printf '| scene | size | mode | threads | median ms | min ms | / full | pixels | memory bytes |%s\n' \
  "$( ((instructions)) && echo ' M instructions |')"
printf '| --- | --- | --- | --- | --- | --- | --- | --- | --- |%s\n' "$( ((instructions)) && echo ' --- |')"
for scene in "$repo/../shared/bench/sphere10k-gouraud.gltf" overdraw; do
  for size_format in 320x240:RGB565 800x480:XRGB8888; do
    size=${size_format%%:*} format=${size_format#*:}
    full_ms=""
    for m in "${modes[@]}"; do
      threads=${m##*:} mode=${m%:*} aa=none
      [[ $mode == full-aa ]] && mode=full aa=2x2
      args=("$scene" --size "$size" --format "$format" --visibility "$mode" --aa "$aa")
      ((threads > 1)) && args+=(--threads "$threads")
      line=$("$bench" "${args[@]}" --frames "$frames" --warmup "$warmup" 2>/dev/null)
      median=$(field median_ms "$line")
      [[ -z $full_ms ]] && full_ms=$median
      ratio=$(awk -v a="$median" -v b="$full_ms" 'BEGIN { printf "%.2f", a / b }')
      label=$mode
      [[ $aa != none ]] && label="$mode, aa $aa"
      extra=""
      if ((instructions)) && ((threads == 1)); then
        extra=" $(awk -v n="$(instructions_per_frame "${args[@]}")" 'BEGIN { printf "%.1f", n / 1e6 }') |"
      elif ((instructions)); then
        extra=" |"
      fi
      printf '| %s | %s %s | %s | %s | %s | %s | %s | %s | %s |%s\n' "$(basename "$scene" .gltf)" "$size" "$format" \
        "$label" "$threads" "$median" "$(field min_ms "$line")" "$ratio" "$(field pixels "$line")" \
        "$(field memory_bytes "$line")" "$extra"
    done
  done
done
