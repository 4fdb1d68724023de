#!/usr/bin/env bash
# Instructions per vertex of the software backend's CPU deformation (skinning
# and morph targets, backends/soft/deform.h), float against fixed point:
#
#   scripts/bench-skinning.sh [--float DIR] [--fixed DIR]
#
# Builds nothing: each DIR is a build directory where facet-skinning-bench is
# built already (cmake --build DIR --target facet-skinning-bench), the float
# build's (default build/release) and the fixed-point build's (default
# build/fixed); a build left out with "" is skipped. For each case it runs the
# benchmark under callgrind with --iterations=1 and with --iterations=11, and
# prints (Ir of 11 - Ir of 1) / (10 x vertices): the instructions a vertex
# costs (positions and normals, the per-draw joint conversion of 32 joints
# shared out), a count that does not depend on the machine's load. valgrind
# needed.
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
float_build=$repo/build/release fixed_build=$repo/build/fixed
while (($#)); do
  case $1 in
    --float) float_build=$2; shift 2 ;;
    --fixed) fixed_build=$2; shift 2 ;;
    *) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//' >&2; exit 2 ;;
  esac
done
command -v valgrind >/dev/null || { echo "bench-skinning: valgrind not found" >&2; exit 1; }

# instructions BENCH CASE N: callgrind's instruction count of N iterations of CASE.
instructions() {
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$1" --benchmark_filter="^$2(/iterations:[0-9]+)?\$" --iterations="$3" \
    2>&1 >/dev/null | sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}

# Case name, vertices, influences, morph targets.
cases=()
for vertices in 1000 10000; do
  cases+=("skin/4/$vertices $vertices 4 0" "skin/1/$vertices $vertices 1 0" "morph/2/$vertices $vertices 0 2"
    "skin_morph/4/2/$vertices $vertices 4 2")
done

printf '| vertices | influences | morph targets | build | instructions per vertex |\n'
printf '| --- | --- | --- | --- | --- |\n'
for entry in "${cases[@]}"; do
  read -r name vertices influences targets <<<"$entry"
  for flavour in float fixed; do
    dir=$float_build
    [[ $flavour == fixed ]] && dir=$fixed_build
    [[ -n $dir ]] || continue
    bench=$dir/bench/facet-skinning-bench
    [[ -x $bench ]] || { echo "bench-skinning: no $bench (build its facet-skinning-bench target first)" >&2; exit 1; }
    one=$(instructions "$bench" "$name" 1)
    eleven=$(instructions "$bench" "$name" 11)
    per_vertex=$(awk -v a="$one" -v b="$eleven" -v n="$vertices" 'BEGIN { printf "%.1f", (b - a) / (10 * n) }')
    printf '| %s | %s | %s | %s | %s |\n' "$vertices" "$influences" "$targets" "$flavour" "$per_vertex"
  done
done
