#!/usr/bin/env bash
# One fuzz test: runs FUZZER for SECONDS on its corpora with its dictionary,
# then writes WORK/NAME.json (executions, corpus size, outcome) for
# scripts/reliability_table.py. Exits with the fuzzer's code (non-zero on a
# crash, leak, timeout or sanitizer report; the input is in WORK/artifacts/).
#   run_fuzzer.sh NAME FUZZER SECONDS WORK SOURCE_FUZZ_DIR
set -uo pipefail
name=$1; fuzzer=$2; seconds=$3; work=$4; src=$5
mkdir -p "$work/corpus/$name" "$work/artifacts" "$src/regressions/$name"
start=$work/start
dict=()
[ -f "$start/$name.dict" ] && dict=(-dict="$start/$name.dict")
# the starting corpus (make_seeds.sh) and the regression inputs, run first
"$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 "${dict[@]}" \
  -artifact_prefix="$work/artifacts/$name-" "$work/corpus/$name" "$start/corpus/$name" "$src/regressions/$name" \
  2> "$work/$name.log"
code=$?
tail -25 "$work/$name.log"
field() { local v; v=$(sed -n "s/^stat::$1: *//p" "$work/$name.log" | tail -1); echo "${v:-0}"; }
cat > "$work/$name.json" <<JSON
{"target": "$name", "seconds": $seconds, "exit": $code,
 "executions": $(field number_of_executed_units), "new_units": $(field new_units_added), "peak_rss_mb": $(field peak_rss_mb),
 "corpus_files": $(find "$work/corpus/$name" -type f | wc -l), "seed_files": $(find "$start/corpus/$name" -type f | wc -l),
 "regression_inputs": $(find "$src/regressions/$name" -type f | wc -l),
 "artifacts": $(find "$work/artifacts" -name "$name-*" -type f | wc -l)}
JSON
exit $code
