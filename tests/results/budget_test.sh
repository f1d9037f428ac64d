#!/usr/bin/env bash
# scripts/check_results_budget.sh: the committed docs/results/ is within its
# budget; an addition past a budget, a report.html, a checkpoint or a budget
# that is not a number each fail, naming what is wrong.
set -euo pipefail
src=$1
check=$src/scripts/check_results_budget.sh
fail() { echo "budget_test: $*"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# the repository's own results
"$check" "$src/docs/results" > "$tmp/out" 2>&1 || { cat "$tmp/out"; fail "docs/results is over its budget"; }

mkdir -p "$tmp/r/exp/plots"
echo 1000 > "$tmp/r/budget.txt"
head -c 500 /dev/zero > "$tmp/r/exp/plots/a.png"
"$check" "$tmp/r" > "$tmp/out" 2>&1 || { cat "$tmp/out"; fail "500 of 1000 bytes was refused"; }
# an oversized addition: 500 + 6 (budget.txt) + 600 > 1000
head -c 600 /dev/zero > "$tmp/r/exp/plots/b.png"
if "$check" "$tmp/r" > "$tmp/out" 2>&1; then fail "1,106 bytes passed a budget of 1000"; fi
grep -q "over its budget of 1000" "$tmp/out" || { cat "$tmp/out"; fail "the refusal does not give the budget"; }
grep -q "exp/plots/b.png" "$tmp/out" || { cat "$tmp/out"; fail "the refusal does not name the largest file"; }
rm "$tmp/r/exp/plots/b.png"
# what is never committed, whatever its size
for f in exp/report.html exp/models/best/model.pt exp/data/train/shard_00000.h5; do
  mkdir -p "$tmp/r/$(dirname "$f")"
  echo x > "$tmp/r/$f"
  if "$check" "$tmp/r" > "$tmp/out" 2>&1; then fail "$f passed"; fi
  grep -q "$f" "$tmp/out" || { cat "$tmp/out"; fail "the refusal does not name $f"; }
  rm "$tmp/r/$f"
done
# a budget that is not a number is a usage error (exit 2), naming the file
echo "25 MB" > "$tmp/r/budget.txt"
set +e
"$check" "$tmp/r" > "$tmp/out" 2>&1
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "a budget of '25 MB' exited $rc, not 2"
grep -q "budget.txt" "$tmp/out" || fail "the usage error does not name the budget file"
echo "budget_test: ok"
