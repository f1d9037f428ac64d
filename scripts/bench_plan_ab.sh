#!/usr/bin/env bash
# Plan time of several tcva binaries, alternated within each round so that all
# see the same (noisy) machine: one line per round, each binary's median ms per
# plan (`tcva bench plan --json`) in the order given.
#   scripts/bench_plan_ab.sh ROUNDS HIDDEN BINARY...
#   e.g. scripts/bench_plan_ab.sh 6 64 /tmp/tcva_before build/tcva
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: scripts/bench_plan_ab.sh ROUNDS HIDDEN BINARY..." >&2; exit 2; }
rounds=$1 hidden=$2
shift 2
for b in "$@"; do [ -x "$b" ] || { echo "bench_plan_ab: $b is not an executable" >&2; exit 2; }; done
echo "# ms per plan at hidden $hidden: $*"
for r in $(seq 1 "$rounds"); do
  line=""
  for b in "$@"; do
    ms=$(taskset -c 0,1 "$b" bench plan --json --hidden "$hidden" |
         /usr/bin/python3 -c 'import json, sys; print(round(json.load(sys.stdin)[0]["ms_per_plan"], 1))')
    line="$line $ms"
  done
  echo "${line# }"
done
