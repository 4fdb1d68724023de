#!/usr/bin/env bash
# Instructions per particle of a particle system's step and of building its
# billboards (runtime/particles/, bench/particle_bench.cpp), float against
# fixed point:
#
#   scripts/bench-particles.sh [--float DIR] [--fixed DIR]
#
# Builds nothing: each DIR is a build directory where facet-particle-bench is
# built already (cmake --build DIR --target facet-particle-bench), the float
# build's (default build/release) and the fixed-point build's (default
# build/fixed); a build left out with "" is skipped. For each case it runs
# `facet-particle-bench --loop CASE 1` and `--loop CASE 11` under callgrind and
# prints (Ir of 11 - Ir of 1) / (10 x 1,000): the instructions one particle
# costs in one step (or one build), the prefill cancelling out, a count that
# does not depend on the machine's load. The step cases keep a full pool of
# 1,000 that replaces its oldest particle each step; step/gravity_static is
# gravity alone with nothing born or dying. valgrind needed.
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
command -v valgrind >/dev/null || { echo "bench-particles: valgrind not found (scripts/install-deps.sh installs it)" >&2; exit 1; }

particles=1000
# instructions BENCH CASE N: callgrind's instruction count of the prefill and N iterations of CASE.
instructions() {
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$1" --loop "$2" "$3" 2>&1 >/dev/null |
    sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}

# Case and what it is.
cases=(
  "step/gravity|Euler, gravity"
  "step/busy|Euler, gravity + drag + turbulence + plane bounce + colour/size over life"
  "step/verlet_collision|Verlet, gravity + plane bounce"
  "step/gravity_static|Euler, gravity, no births or deaths"
  "geometry/alpha|billboards, alpha (sorted back to front)"
  "geometry/additive|billboards, additive (birth order)"
)

builds=()
for flavour in float fixed; do
  dir=$float_build
  [[ $flavour == fixed ]] && dir=$fixed_build
  [[ -n $dir ]] || continue
  bench=$dir/bench/facet-particle-bench
  [[ -x $bench ]] || { echo "bench-particles: no $bench (build its facet-particle-bench target first)" >&2; exit 1; }
  builds+=("$flavour|$bench")
done
((${#builds[@]})) || { echo "bench-particles: no build to measure" >&2; exit 2; }

header='| case | what |' rule='| --- | --- |'
for b in "${builds[@]}"; do
  header+=" ${b%%|*} |"
  rule+=' --- |'
done
((${#builds[@]} == 2)) && header+=' fixed / float |' rule+=' --- |'
printf '%s\n%s\n' "$header" "$rule"
for entry in "${cases[@]}"; do
  name=${entry%%|*} what=${entry#*|}
  row="| $name | $what |"
  counts=()
  for b in "${builds[@]}"; do
    bench=${b#*|}
    one=$(instructions "$bench" "$name" 1)
    eleven=$(instructions "$bench" "$name" 11)
    [[ -n $one && -n $eleven ]] || { echo "bench-particles: callgrind gave no count for $name ($bench)" >&2; exit 1; }
    per=$(awk -v a="$one" -v b="$eleven" -v n="$particles" 'BEGIN { printf "%.1f", (b - a) / (10 * n) }')
    counts+=("$per")
    row+=" $per |"
  done
  ((${#counts[@]} == 2)) && row+=" $(awk -v a="${counts[0]}" -v b="${counts[1]}" 'BEGIN { printf "%.2f", b / a }') |"
  printf '%s\n' "$row"
done
echo
echo "instructions per particle per step (or per quad built), callgrind, 1,000 living particles"
