#!/usr/bin/env bash
# "Integer per pixel" made checkable: the object files of the per-pixel code must
# not call floating-point helpers (the soft-float routines an FPU-less ARM build
# would use: __aeabi_f*, __aeabi_d*, __addsf3, ...) nor libm functions.
# Integer division helpers (__aeabi_idiv, __aeabi_ldivmod, ...) are allowed.
# Usage: check-integer-pixels.sh NM "SOURCE;SOURCE..." OBJECT...
# Every source named must have its object among the objects (a unity build must
# keep these files apart, cmake/FacetCompileOptions.cmake), or the check fails.
set -euo pipefail
nm_tool=$1
IFS=';' read -ra expected <<<"$2"
shift 2
soft_float='^(__aeabi_([fd](add|sub|rsub|mul|div|neg|cmp|cmpeq|cmplt|cmple|cmpge|cmpgt|cmpun|2iz|2uiz|2lz|2ulz|2d|2f|2h)|[iu]?l?2[fd]|h2f)|__(add|sub|mul|div|neg|cmp|eq|ne|lt|le|gt|ge|unord)[sdt]f[23]|__(fix|fixuns)[sdt]f[sdt]i|__float(un)?[sdt]i[sdt]f|__(extend|trunc)[sdt]f[sdt]f2)$'
libm='^(sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|exp|exp2|expm1|log|log2|log10|log1p|pow|sqrt|cbrt|hypot|floor|ceil|round|lround|llround|trunc|rint|lrint|llrint|nearbyint|fmod|remainder|modf|frexp|ldexp|fma|fabs)[fl]?$'
failures=0
for source in "${expected[@]}"; do
  found=0
  for object in "$@"; do [[ $(basename "$object") == "$source.o" ]] && found=1; done
  if ((found == 0)); then
    echo "FAIL: no object of $source among the objects checked"
    failures=$((failures + 1))
  fi
done
for object in "$@"; do
  bad=$("$nm_tool" --undefined-only --format=posix "$object" | awk '{print $1}' | sed 's/@.*//' |
        grep -E -e "$soft_float" -e "$libm" || true)
  if [[ -n $bad ]]; then
    echo "FAIL: $(basename "$object") calls floating-point code: $(echo $bad)"
    failures=$((failures + 1))
  else
    echo "ok: $(basename "$object") calls no floating-point helper and no libm function"
  fi
done
((failures == 0))
