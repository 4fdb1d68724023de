#!/usr/bin/env bash
# Checks that a cross build produced target code only: every executable and
# shared library under BUILD_DIR is an ELF file for MACHINE (as readelf names it:
# "AArch64", "ARM"), links only libraries found in the target's directories, and
# no host library path appears in the build's link commands.
# Usage: check-target-binaries.sh BUILD_DIR MACHINE TRIPLET READELF
set -euo pipefail
build_dir=$1 machine=$2 triplet=$3 readelf=$4
target_dirs=(/usr/lib/$triplet /lib/$triplet /usr/$triplet/lib /opt/facet-cross/$triplet/usr/lib/$triplet)
host_triplet=$(gcc -dumpmachine)
failures=0 checked=0

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

find_target_lib() {
  local dir
  for dir in "${target_dirs[@]}"; do [[ -e $dir/$1 ]] && return 0; done
  return 1
}

while IFS= read -r -d '' file; do
  head -c 4 "$file" | grep -q $'\x7fELF' || continue
  kind=$("$readelf" -h "$file" | awk -F: '/Type:/ {print $2}')
  [[ $kind == *EXEC* || $kind == *DYN* ]] || continue
  checked=$((checked + 1))
  got=$("$readelf" -h "$file" | awk -F: '/Machine:/ {gsub(/^ +/, "", $2); print $2}')
  [[ $got == "$machine" ]] || fail "$file is for '$got', not '$machine'"
  while read -r lib; do
    find_target_lib "$lib" || fail "$file needs $lib, which is not in the target's library directories"
  done < <("$readelf" -d "$file" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')
done < <(find "$build_dir" -path "$build_dir/tests/install/work" -prune -o -type f \( -perm -u+x -o -name '*.so*' \) -print0)

if grep -rl --include=build.ninja --include=link.txt -e "/usr/lib/$host_triplet" -e "/lib/$host_triplet" "$build_dir" >/dev/null; then
  fail "a link command in $build_dir names the host's library directory /usr/lib/$host_triplet"
fi
((checked > 0)) || fail "no ELF executables found under $build_dir"
echo "checked $checked ELF files for $machine ($triplet): $failures problems"
((failures == 0))
