#!/usr/bin/env bash
# What facet costs in flash, per target: scripts/size-report.sh [--top N] VARIANT...
#
# A VARIANT is TARGET or TARGET-FLAVOUR (see scripts/firmware-targets.sh), e.g.
# aarch64, armel-float, armhf-minimal; the default is every target plus
# aarch64-minimal and armel-minimal. Each is brought up to date first with
# scripts/stage-install.sh: a variant staged before keeps its build options (so
# `stage-install.sh armel minimal -DCMAKE_CXX_FLAGS_RELEASE="-Os -DNDEBUG"` then
# `size-report.sh armel-minimal` sizes an -Os build); any other gets the defaults
# (Release -O2). For each one it prints, in bytes:
#   - each installed library: the archive as built, after strip --strip-unneeded,
#     and its code+data (text + data from size(1): what a program that linked every
#     object of it would carry; bss takes RAM, not flash);
#   - facet-render, facet-bench and facet-info, stripped (they link libstdc++ and libpng
#     dynamically), where the variant builds them;
#   - "consumer": tests/consumer/main.cpp (one triangle through facet::soft into
#     an XRGB8888 surface) linked against the staged libraries and stripped: what
#     the smallest program that renders pays;
#   - the consumer's floating-point imports (libm, and libgcc's soft float on armel);
#   - the N largest symbols (default 10) of the facet libraries together and of
#     facet-render, from nm --size-sort -C: what pulls in the most.
set -euo pipefail
source "$(dirname "$0")/firmware-targets.sh"

top=10
if [[ ${1:-} == --top ]]; then
  top=$2
  shift 2
fi
variants=("$@")
((${#variants[@]})) || variants=(amd64 aarch64 armhf armel aarch64-minimal armel-minimal)

# nm's defined symbols of the given files, largest first: "size type name".
largest_symbols() {
  local nm=$1
  shift
  # sort -u: a constructor's complete and base-object symbols share one body.
  "$nm" -C -S --size-sort --radix=d --defined-only "$@" 2>/dev/null | sort -u |
    awk 'NF >= 4 { size = $2 + 0; type = $3; $1 = $2 = $3 = ""; sub(/^ +/, ""); print size, type, $0 }' |
    sort -k1,1nr | awk -v top="$top" 'NR <= top' |
    awk '{ name = $0; sub(/^[^ ]+ [^ ]+ /, "", name); if (length(name) > 110) name = substr(name, 1, 107) "...";
           printf "      %8d %s %s\n", $1, $2, name }'
}

code_and_data() { "$1" -t "$2" | awk 'END { print $1 + $2 }'; }

stripped_size() {
  local strip=$1 file=$2 copy
  copy=$(mktemp)
  cp "$file" "$copy"
  "$strip" --strip-unneeded "$copy"
  stat -c %s "$copy"
  rm -f "$copy"
}

row() { printf '  %-22s %10s %10s %10s\n' "$@"; }

report_variant() {
  local variant=$1 target flavour
  target=${variant%%-*}
  flavour=fixed
  [[ $variant != *-* ]] || flavour=${variant#*-}
  # A variant staged before keeps its build tree and options (say -Os): only
  # rebuilt and restaged. Any other is staged with the defaults.
  local stage_args=("$target" "$flavour") record
  record=$(firmware_stage_record "$target" "$flavour")
  [[ ! -f $record ]] || stage_args+=(--build-dir "$(cat "$record")")
  mkdir -p "$firmware_dir"
  "$(dirname "$0")/stage-install.sh" "${stage_args[@]}" >"$firmware_dir/size-report-$variant.log" 2>&1 || {
    cat "$firmware_dir/size-report-$variant.log" >&2
    firmware_fail "stage-install.sh ${stage_args[*]} failed"
  }
  local triplet tools stage build_dir libdir compile_flags
  triplet=$(firmware_triplet "$target")
  tools=$(firmware_tool_prefix "$target")
  stage=$(firmware_stage_dir "$target" "$flavour")
  build_dir=$(firmware_staged_build_dir "$target" "$flavour")
  libdir=$stage/usr/lib/$triplet
  compile_flags=$(sed -n 's/^CMAKE_CXX_FLAGS\(_RELEASE\)\{0,1\}:STRING=//p' "$build_dir/CMakeCache.txt" |
    tr '\n' ' ' | sed 's/^ *//; s/ *$//')

  echo
  echo "== $variant ($triplet, $flavour; $compile_flags)"
  row file "as built" stripped code+data
  local libraries=("$libdir"/libfacet_*.a) library
  for library in "${libraries[@]}"; do
    row "$(basename "$library")" "$(stat -c %s "$library")" "$(stripped_size "${tools}strip" "$library")" \
      "$(code_and_data "${tools}size" "$library")"
  done
  local program
  for program in "$stage"/usr/bin/facet-render "$stage"/usr/bin/facet-bench "$stage"/usr/bin/facet-info; do
    [[ -e $program ]] || continue
    row "$(basename "$program")" "$(stat -c %s "$program")" "$(stripped_size "${tools}strip" "$program")" \
      "$(code_and_data "${tools}size" "$program")"
  done

  # facet::runtime's libraries in link order, as the staged facet.pc lists them.
  local runtime_libraries
  read -ra runtime_libraries <<<"$(sed -n 's/^Libs: .*-lfacet_soft //p' "$libdir/pkgconfig/facet.pc" |
    grep -oE -- '-lfacet_[a-z_0-9]+' | tr '\n' ' ')"
  local consumer=$build_dir/size-report-consumer fixed=1 consumer_flags
  [[ $flavour != float ]] || fixed=0
  read -ra consumer_flags <<<"$compile_flags"
  "${tools}g++" "${consumer_flags[@]}" -std=c++20 -DFACET_FIXED_POINT=$fixed -I"$stage/usr/include/facet" \
    "$firmware_repo_root/tests/consumer/main.cpp" -L"$libdir" -lfacet_soft "${runtime_libraries[@]}" -o "$consumer"
  row consumer "$(stat -c %s "$consumer")" "$(stripped_size "${tools}strip" "$consumer")" \
    "$(code_and_data "${tools}size" "$consumer")"

  # Floating-point work left in the program: libm calls and, on armel, libgcc's
  # soft-float helpers (__aeabi_f*/__aeabi_d*), which the fixed build still needs
  # for whatever it computes in float.
  local float_imports
  float_imports=$("${tools}nm" -u "$consumer" | awk '{ sub(/@.*/, "", $2); print $2 }' |
    { grep -E '^(__aeabi_[fd]|sqrt|sin|cos|tan|pow|exp|log|floor|ceil|fmod)' || true; } | sort -u | tr '\n' ' ')
  echo "  consumer's float imports: ${float_imports:-none}"
  echo "  largest symbols of the facet libraries (bytes, nm type, name):"
  largest_symbols "${tools}nm" "${libraries[@]}"
  if [[ -e $stage/usr/bin/facet-render ]]; then
    echo "  largest symbols of facet-render:"
    largest_symbols "${tools}nm" "$stage/usr/bin/facet-render"
  fi
}

echo "facet size report: Release builds staged by scripts/stage-install.sh; sizes in bytes."
for variant in "${variants[@]}"; do
  report_variant "$variant"
done
