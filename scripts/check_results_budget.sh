#!/usr/bin/env bash
# Fails when a results folder holds more bytes than its budget file allows, or
# holds what never belongs in the repository (report.html beside its PNGs,
# datasets, checkpoints). Sizes are the files' own bytes, not disk blocks.
#   scripts/check_results_budget.sh [DIR] [BUDGET_FILE]   (docs/results, DIR/budget.txt)
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-docs/results}
budget_file=${2:-$dir/budget.txt}
[ -d "$dir" ] || { echo "check_results_budget: no folder $dir"; exit 2; }
[ -f "$budget_file" ] || { echo "check_results_budget: no budget file $budget_file"; exit 2; }
budget=$(grep -v '^#' "$budget_file" | tr -d ' \n')
[[ "$budget" =~ ^[0-9]+$ ]] || { echo "check_results_budget: $budget_file: the budget must be a number of bytes, not '$budget'"; exit 2; }
bad=$(find "$dir" -type f \( -name report.html -o -name '*.h5' -o -name '*.pt' \) | sort)
if [ -n "$bad" ]; then
  echo "check_results_budget: $dir holds files that are never committed (tcva report rebuilds report.html):"
  echo "$bad"
  exit 1
fi
total=$(find "$dir" -type f -printf '%s\n' | awk '{s += $1} END {print s + 0}')
if [ "$total" -gt "$budget" ]; then
  echo "check_results_budget: $dir holds $total bytes, over its budget of $budget ($budget_file); the largest files:"
  find "$dir" -type f -printf '%s %p\n' | sort -rn | head -10
  exit 1
fi
echo "check_results_budget: $dir holds $total of $budget bytes"
