#!/usr/bin/env bash
# Prints each CI stage's time against its budget and warns (never fails) when a
# stage or the whole run passes it:
#   scripts/ci-budget.sh BUDGET_FILE TOTAL_S CACHE_HITS CACHE_MISSES "STAGE SECONDS"...
# BUDGET_FILE is .ci/budget (its header says what the columns are). The warm
# column applies when at least half of the run's compiles hit the cache. A stage
# without a line in the budget is reported too, as unbudgeted.
set -euo pipefail
budget_file=$1 total=$2 hits=$3 misses=$4
shift 4

compiles=$((hits + misses))
column=cold
if ((compiles > 0 && hits * 2 >= compiles)); then column=warm; fi
rate=n/a
((compiles == 0)) || rate="$((100 * hits / compiles)) %"

declare -A cold_budget warm_budget
stages_in_file=()
while read -r name cold warm _; do
  [[ -z $name || $name == \#* ]] && continue
  cold_budget[$name]=$cold
  warm_budget[$name]=$warm
  stages_in_file+=("$name")
done <"$budget_file"

budget_of() {
  if [[ $column == warm ]]; then echo "${warm_budget[$1]:-}"; else echo "${cold_budget[$1]:-}"; fi
}

warnings=0
echo "==> [ci] stage times against $budget_file ($column budget: compiler cache hit rate $rate, $hits of $compiles)"
printf '    %-22s %8s %8s\n' stage seconds budget
for entry in "$@"; do
  name=${entry% *} seconds=${entry##* }
  budget=$(budget_of "$name")
  note=""
  if [[ -z $budget ]]; then
    note="  (no line in $budget_file)"
    warnings=$((warnings + 1))
  elif ((seconds > budget)); then
    note="  WARNING: over budget by $((seconds - budget)) s"
    warnings=$((warnings + 1))
  fi
  printf '    %-22s %8s %8s%s\n' "$name" "$seconds" "${budget:--}" "$note"
done
for name in "${stages_in_file[@]}"; do
  [[ $name == reserved:* ]] && printf '    %-22s %8s %8s\n' "$name" - "$(budget_of "$name")"
done
total_budget=$(budget_of total)
note=""
if [[ -n $total_budget ]] && ((total > total_budget)); then
  note="  WARNING: the run passed its $((total_budget / 60)) minutes"
  warnings=$((warnings + 1))
fi
printf '    %-22s %8s %8s%s\n' total "$total" "${total_budget:--}" "$note"
((warnings == 0)) || echo "==> [ci] $warnings budget warning(s): see .ci/budget"
exit 0
