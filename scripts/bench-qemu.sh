#!/usr/bin/env bash
# Float against fixed point on the 32-bit ARM targets: scripts/bench-qemu.sh
#
# A benchmark to run by hand, not a test. Builds facet-bench (Release -O2, no PNG)
# for armel and armhf, each in the float and the fixed-point build, times
#   facet-bench sphere10k --size 320x240 --format RGB565 --frames 20
# under qemu-arm, and prints the median ms/frame and the fixed/float ratio per
# target. qemu-user is no board: armel's float is libgcc's soft float (as on an
# FPU-less ARMv5 board), and qemu emulates armhf's VFP slowly, which flatters fixed
# point. So it also counts the host's instructions per frame of both builds with
# callgrind (the runs with 15 and with 5 frames, no warm-up, differ by ten frames
# and nothing else), a measure that does not depend on the machine's load.
# Builds go to build/bench-qemu/<target>-<float|fixed>.
set -euo pipefail
source "$(dirname "$0")/firmware-targets.sh"

scene_args=(sphere10k --size 320x240 --format RGB565)
bench_root=$firmware_dir/bench-qemu

# build_bench TARGET FLAVOUR: builds facet-bench, prints its build directory.
build_bench() {
  local target=$1 flavour=$2 build_dir toolchain flavour_options
  build_dir=$bench_root/$target-$flavour
  read -ra flavour_options <<<"$(firmware_flavour_options "$flavour")"
  local configure=(cmake -S "$firmware_repo_root" -B "$build_dir" -G Ninja
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG"
    -DFACET_WITH_PNG=OFF -DFACET_BUILD_TESTS=OFF -DFACET_BUILD_BENCH=OFF "${flavour_options[@]}")
  toolchain=$(firmware_toolchain "$target")
  [[ -z $toolchain ]] || configure+=(-DCMAKE_TOOLCHAIN_FILE="$toolchain")
  mkdir -p "$build_dir"
  { "${configure[@]}" && cmake --build "$build_dir" --target facet-bench -j "$(nproc)"; } \
    >"$build_dir/bench-build.log" 2>&1 || {
    cat "$build_dir/bench-build.log" >&2
    firmware_fail "building facet-bench for $target ($flavour) failed"
  }
  echo "$build_dir"
}

# median_ms TARGET FLAVOUR: facet-bench's median ms/frame under the target's emulator.
median_ms() {
  local build_dir line
  build_dir=$(build_bench "$1" "$2")
  local emulator
  mapfile -t emulator < <(firmware_emulator "$build_dir")
  line=$("${emulator[@]}" "$build_dir/apps/facet-bench/facet-bench" "${scene_args[@]}" --frames 20)
  echo "bench-qemu: $1 $2: $line" >&2
  sed -n 's/.* median_ms=\([0-9.]*\).*/\1/p' <<<"$line"
}

# instructions FACET_BENCH FRAMES: callgrind's instruction count of a run.
instructions() {
  local out
  out=$(mktemp)
  valgrind --tool=callgrind --callgrind-out-file="$out" "$1" "${scene_args[@]}" --frames "$2" --warmup 0 \
    >/dev/null 2>&1
  sed -n 's/^summary: *\([0-9]*\).*/\1/p' "$out"
  rm -f "$out"
}

# instructions_per_frame FLAVOUR: the host build's instructions per frame.
instructions_per_frame() {
  local build_dir five fifteen
  build_dir=$(build_bench amd64 "$1")
  five=$(instructions "$build_dir/apps/facet-bench/facet-bench" 5)
  fifteen=$(instructions "$build_dir/apps/facet-bench/facet-bench" 15)
  echo "bench-qemu: amd64 $1: callgrind Ir 5 frames $five, 15 frames $fifteen" >&2
  echo $(((fifteen - five) / 10))
}

ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }

command -v valgrind >/dev/null || firmware_fail "needs valgrind (scripts/install-deps.sh installs it)"
declare -A ms
for target in armel armhf; do
  for flavour in float fixed; do
    ms[$target-$flavour]=$(median_ms "$target" "$flavour")
  done
done
float_ir=$(instructions_per_frame float)
fixed_ir=$(instructions_per_frame fixed)

echo
echo "facet-bench ${scene_args[*]}, median of 20 frames after 10 warm-up, qemu-arm $(qemu-arm --version | sed -n '1s/.*version \([^ ]*\).*/\1/p')"
printf '  %-7s %16s %16s %12s\n' target "float ms/frame" "fixed ms/frame" "fixed/float"
for target in armel armhf; do
  printf '  %-7s %16s %16s %12s\n' "$target" "${ms[$target-float]}" "${ms[$target-fixed]}" \
    "$(ratio "${ms[$target-fixed]}" "${ms[$target-float]}")"
done
echo "host (amd64) callgrind instructions per frame, (Ir of 15 frames - Ir of 5 frames) / 10:"
printf '  float %d, fixed %d, fixed/float %s\n' "$float_ir" "$fixed_ir" "$(ratio "$fixed_ir" "$float_ir")"
