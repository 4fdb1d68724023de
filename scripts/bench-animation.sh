#!/usr/bin/env bash
# Sampling cost per animation channel, as callgrind's instructions a sample
# ((Ir of 11000 samples - Ir of 1000) / 10000, so set-up cancels out), for each
# interpolation and property, in the float and fixed builds (the sampling is
# float in both; the figures should match), and Google Benchmark's ns a sample
# and the player's ns a channel on this machine. Needs valgrind and built
# facet-animation-bench in each build directory.
#
#   scripts/bench-animation.sh [--build DIR] [--fixed-build DIR]
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
float_build=$repo/build/release fixed_build=$repo/build/fixed
while (($#)); do
  case $1 in
    --build) float_build=$2; shift 2 ;;
    --fixed-build) fixed_build=$2; shift 2 ;;
    *) echo "bench-animation: unknown option $1" >&2; exit 2 ;;
  esac
done

instructions() {  # BINARY CASE N
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$1" --loop "$2" "$3" 2>&1 >/dev/null |
    sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}

cases=(translation_step translation_linear translation_cubic rotation_linear_slerp rotation_cubic)
printf '| channel | build | instructions a sample |\n| --- | --- | --- |\n'
for build in "$float_build" "$fixed_build"; do
  bench=$build/bench/facet-animation-bench
  [[ -x $bench ]] || { echo "bench-animation: no $bench (build facet-animation-bench)" >&2; continue; }
  name=$(grep -q 'FACET_FIXED_POINT:BOOL=ON' "$build/CMakeCache.txt" && echo fixed || echo float)
  for c in "${cases[@]}"; do
    a=$(instructions "$bench" "$c" 1000)
    b=$(instructions "$bench" "$c" 11000)
    printf '| %s | %s | %s |\n' "$c" "$name" "$(((b - a) / 10000))"
  done
done
echo
"$float_build/bench/facet-animation-bench" --benchmark_min_time=0.2
