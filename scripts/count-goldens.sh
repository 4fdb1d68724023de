#!/usr/bin/env bash
# Prints how many golden-image comparisons the last ctest run in BUILD_DIR
# executed (the harness prints "facet-golden: N comparisons" per test process;
# ctest keeps every test's output in Testing/Temporary/LastTest.log).
# Usage: scripts/count-goldens.sh BUILD_DIR
set -euo pipefail
log=$1/Testing/Temporary/LastTest.log
[[ -f $log ]] || { echo "count-goldens: no ctest log at $log" >&2; exit 1; }
grep -o 'facet-golden: [0-9]* comparisons' "$log" | awk '{n += $2} END {print n + 0}'
