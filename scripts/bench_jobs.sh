#!/usr/bin/env bash
# The wall time of one tcva run on this machine, serially and as J parallel
# jobs (the GNU parallel one-liner of docs/cluster.md, each job with a J-th of
# the cores), each from an empty run folder, one after the other. Writes
# OUT/wall_time.json and each run's timing.json (seconds of work per job).
#
#   scripts/bench_jobs.sh CONFIG OUT [J] [--tcva PATH] [--set KEY=VALUE ...] [--parallel-only]
#
#   --parallel-only: keep OUT/serial and its time (OUT/serial_s) from an earlier call
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
config=$(realpath "$1"); out=$(realpath -m "$2"); shift 2
jobs=2; tcva=$here/build/tcva; sets=(); parallel_only=0
if [ $# -gt 0 ] && [[ $1 =~ ^[0-9]+$ ]]; then jobs=$1; shift; fi
while [ $# -gt 0 ]; do
  case $1 in
    --tcva) tcva=$(realpath "$2"); shift 2 ;;
    --set) sets+=(--set "$2"); shift 2 ;;
    --parallel-only) parallel_only=1; shift ;;
    *) echo "bench_jobs: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
threads=$(( $(nproc) / jobs )); [ "$threads" -ge 1 ] || threads=1
par=(--set "threads=$threads" --set "train.threads=$threads")
rm -rf "$out/parallel"; [ "$parallel_only" = 1 ] || rm -rf "$out/serial"; mkdir -p "$out"
name=$("$tcva" run "$config" "${sets[@]}" --runs "$out/serial" --list-jobs --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["name"])')

if [ "$parallel_only" = 1 ]; then
  [ -s "$out/serial_s" ] || { echo "bench_jobs: no $out/serial_s from an earlier serial run" >&2; exit 2; }
  t0=0; t1=$(cat "$out/serial_s"); t1=${t1:-0}
else
  t0=$(date +%s.%N)
  "$tcva" run "$config" "${sets[@]}" --runs "$out/serial" > "$out/serial.log" 2>&1
  t1=$(date +%s.%N)
  python3 -c "print($t1 - $t0)" > "$out/serial_s"
fi
tp=$(date +%s.%N)
"$tcva" run "$config" "${sets[@]}" "${par[@]}" --runs "$out/parallel" --list-jobs | cut -f1 \
  | parallel -j"$jobs" --halt now,fail=1 "$tcva" run "$config" "${sets[@]}" "${par[@]}" --runs "$out/parallel" --job {} --wait \
  > "$out/parallel.log" 2>&1
"$tcva" run "$config" "${sets[@]}" "${par[@]}" --runs "$out/parallel" >> "$out/parallel.log" 2>&1
t2=$(python3 -c "print($t1 + $(date +%s.%N) - $tp)")
cp "$out/serial/$name/timing.json" "$out/serial_timing.json"
cp "$out/parallel/$name/timing.json" "$out/parallel_timing.json"
python3 - "$out" "$t0" "$t1" "$t2" "$jobs" "$threads" "$config" "${sets[*]:-}" <<'PY'
import json, os, sys
out, t0, t1, t2, jobs, threads, config, sets = sys.argv[1:]
t0, t1, t2 = float(t0), float(t1), float(t2)
r = {"config": config, "set": sets, "cores": os.cpu_count(), "jobs": int(jobs), "threads_per_job": int(threads),
     "serial_s": round(t1 - t0, 1), "parallel_s": round(t2 - t1, 1), "speedup": round((t1 - t0) / (t2 - t1), 3)}
for k in ("serial", "parallel"):
    t = json.load(open(f"{out}/{k}_timing.json"))
    r[f"{k}_work_s"] = round(sum(t.values()), 1)
json.dump(r, open(f"{out}/wall_time.json", "w"), indent=2)
print(json.dumps(r, indent=2))
PY
