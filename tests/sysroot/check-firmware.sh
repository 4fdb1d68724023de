#!/usr/bin/env bash
# The firmware checks CI runs, after the presets were built and tested:
#
#   tests/sysroot/check-firmware.sh [TARGET...]     (default: amd64 aarch64 armhf armel)
#
# For each target it stages the fixed-point preset's build tree (build/fixed for
# amd64, build/<target> for the others, or the same names under
# $FACET_FIRMWARE_DIR; a target whose tree is missing gets its own build), builds and runs the consumer against the stage
# (check-staged-consumer.sh) and makes and installs the .deb (check-deb.sh). Then it
# stages a minimal armel build and prints the size report of all of them. Every
# step runs even after one fails; the exit status says whether any did.
set -uo pipefail
source "$(dirname "$0")/../../scripts/firmware-targets.sh"

targets=("$@")
((${#targets[@]})) || targets=(amd64 aarch64 armhf armel)
checks=$firmware_repo_root/tests/sysroot
scripts=$firmware_repo_root/scripts
failed=()

# check <label> <command...>: runs a step, prints its time, remembers a failure.
check() {
  local label=$1 start=$SECONDS status=0
  shift
  "$@" || status=$?
  echo "check-firmware: $label: $((SECONDS - start)) s, exit $status"
  ((status == 0)) || failed+=("$label")
  return "$status"
}

for target in "${targets[@]}"; do
  preset=$target
  [[ $target != amd64 ]] || preset=fixed
  stage_args=("$target")
  preset_dir=$firmware_dir/$preset
  [[ ! -f $preset_dir/CMakeCache.txt ]] || stage_args+=(--build-dir "$preset_dir")
  check "stage $target" "$scripts/stage-install.sh" "${stage_args[@]}" || continue
  check "consumer $target" "$checks/check-staged-consumer.sh" "$target"
  check "deb $target" "$checks/check-deb.sh" "$target"
done
check "stage armel-minimal" "$scripts/stage-install.sh" armel minimal
check "consumer armel-minimal" "$checks/check-staged-consumer.sh" armel minimal
check "size report" "$scripts/size-report.sh" --top 5 "${targets[@]}" armel-minimal

if ((${#failed[@]} > 0)); then
  echo "check-firmware: FAILED: ${failed[*]}"
  exit 1
fi
echo "check-firmware: all passed"
