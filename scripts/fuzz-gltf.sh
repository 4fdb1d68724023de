#!/usr/bin/env bash
# Fuzzes the glTF loader with libFuzzer: scripts/fuzz-gltf.sh [seconds] [bytes|json|both]
# (default 600 seconds for each target, both targets): gltf_fuzz mutates bytes,
# gltf_json_fuzz mutates the JSON structure (tests/fuzz/gltf_json_mutator.h).
# Builds build/fuzz-gltf (override with FACET_FUZZ_BUILD_DIR) with clang, ASan,
# UBSan and -fsanitize=fuzzer-no-link on every file, so that coverage reaches
# the loader, tinygltf and stb_image and not only the target, and with clang's
# -fsanitize=float-cast-overflow, which -fsanitize=undefined leaves out and GCC
# does not have: a float-to-integer conversion out of range is then a finding
# (runtime/math/saturate.h is what facet's conversions go through); copies the seeds
# (tests/fuzz/CMakeLists.txt, from the glTF corpus) to a scratch directory, since
# libFuzzer writes into its corpus and the shared corpus is read-only to us; then
# runs one process and prints libFuzzer's summary. Crash, timeout and OOM inputs
# are written to FACET_FUZZ_ARTIFACTS (default: a scratch directory, printed).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
which=${2:-both}
case $which in
  bytes) targets=(gltf_fuzz) ;;
  json) targets=(gltf_json_fuzz) ;;
  both) targets=(gltf_fuzz gltf_json_fuzz) ;;
  *) echo "fuzz-gltf: the second argument is bytes, json or both, not '$which'" >&2; exit 2 ;;
esac
build=${FACET_FUZZ_BUILD_DIR:-build/fuzz-gltf}
jobs=${FACET_FUZZ_BUILD_JOBS:-2}

cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DFACET_FUZZ=ON -DFACET_SANITIZE=ON "-DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link -fsanitize=float-cast-overflow" \
  -DFACET_BUILD_APPS=OFF -DFACET_BUILD_BENCH=OFF > "$build.configure.log"
cmake --build "$build" -j "$jobs" --target "${targets[@]}"

scratch=$(mktemp -d /tmp/fuzz-gltf.XXXXXX)
mkdir -p "$scratch/corpus"
artifacts=${FACET_FUZZ_ARTIFACTS:-$scratch/artifacts}
mkdir -p "$artifacts"
while IFS= read -r seed; do
  [ -n "$seed" ] || continue
  [ -f "$seed" ] || { echo "fuzz-gltf: seed $seed not found (is the glTF corpus there?)" >&2; exit 1; }
  cp "$seed" "$scratch/corpus/$(basename "$(dirname "$seed")")-$(basename "$seed")"
done < "$build/tests/fuzz/gltf_seeds.txt"

# run_target <name>: one libFuzzer process on its own copy of the seeds.
status=0
run_target() {
  local target=$1 corpus="$scratch/corpus-$1" log="$scratch/fuzz-$1.log" result=0
  cp -r "$scratch/corpus" "$corpus"
  echo "fuzz-gltf: $target, ${seconds}s, corpus $corpus, artifacts $artifacts"
  "$build/tests/fuzz/$target" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
    -print_final_stats=1 -artifact_prefix="$artifacts/$target-" "$corpus" 2> "$log" || result=$?
  # The last status line (runs, cov, ft, corpus size), then libFuzzer's final stats.
  grep -E '^#[0-9]+' "$log" | tail -n 1 || true
  grep -E '^(stat::|==[0-9]+==ERROR|SUMMARY|artifact_prefix|Test unit written)' "$log" || true
  echo "fuzz-gltf: $target exit $result; log $log"
  ((result == 0)) || status=$result
}
for target in "${targets[@]}"; do run_target "$target"; done
echo "fuzz-gltf: exit $status; artifacts: $(find "$artifacts" -type f | wc -l) file(s) in $artifacts"
exit "$status"
