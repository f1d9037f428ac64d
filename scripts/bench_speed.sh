#!/usr/bin/env bash
# Issue 24's speed table in one run: tcva's training and planning beside the
# PyTorch reference (bench/reference/reference.py, the same network in
# Python), run alternately ROUNDS times so that both see the same machine,
# then simulation on one core; prints the medians (and ranges) as docs/speed.md's
# Speed table and writes every measurement to OUT/speed.json.
#   scripts/bench_speed.sh [OUT] [ROUNDS]     (default /tmp/tcva_speed, 3)
# Needs build/tcva and python3-torch (scripts/setup.sh --tests installs it).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-/tmp/tcva_speed}
rounds=${2:-3}
tcva=build/tcva
mkdir -p "$out"
/usr/bin/python3 -c "import torch" 2> /dev/null || { echo "bench_speed: no python3-torch (scripts/setup.sh --tests installs it)"; exit 2; }
# the reference gets tcva's malloc tuning (pipelines/app/main.cpp's mallopt) and its 2 threads
export MALLOC_MMAP_THRESHOLD_=1073741824 MALLOC_TRIM_THRESHOLD_=1073741824

# the training data: 6,000 samples of the quickstart's train world
data=$out/data/train
if [ ! -f "$data/manifest.json" ]; then
  rm -rf "$out/data"
  "$tcva" collect configs/quickstart.yaml --out "$out/data" --set collect.worlds=[train] --set collect.samples=6000 \
    --set collect.shard_samples=3000 > "$out/collect.log" 2>&1
fi

: > "$out/runs.jsonl"
record() { echo "{\"what\": \"$1\", \"round\": $2, \"result\": $3}" >> "$out/runs.jsonl"; }
for r in $(seq 1 "$rounds"); do
  echo "bench_speed: round $r of $rounds"
  train=$("$tcva" bench train --json --data "$data")
  record tcva_train "$r" "$train"
  record reference_train "$r" "$(/usr/bin/python3 bench/reference/reference.py train --data "$data")"
  # where the default trains in bf16, both sides in both precisions (elsewhere bf16 is emulated, 20x slower)
  if [[ $train == *'"precision":"bf16"'* ]]; then
    record tcva_train_fp32 "$r" "$("$tcva" bench train --json --data "$data" --set train.precision=fp32)"
    record reference_train_bf16 "$r" "$(/usr/bin/python3 bench/reference/reference.py train --data "$data" --precision bf16)"
  fi
  record tcva_plan "$r" "$(taskset -c 0,1 "$tcva" bench plan --json --hidden 64,128)"
  record reference_plan_64 "$r" "$(taskset -c 0,1 /usr/bin/python3 bench/reference/reference.py plan --data "$data" --hidden 64)"
  record tcva_sim "$r" "$(taskset -c 1 "$tcva" bench sim --json)"
done

/usr/bin/python3 - "$out" <<'PY'
import json, os, statistics, subprocess, sys
out = sys.argv[1]
runs = [json.loads(l) for l in open(os.path.join(out, "runs.jsonl"))]
def values(what, key):
    return [x["result"][key] for x in runs if x["what"] == what]
def plan_ms(hidden):
    return [next(p for p in x["result"] if p["hidden"] == hidden)["ms_per_plan"] for x in runs if x["what"] == "tcva_plan"]
train, ref_train = values("tcva_train", "samples_per_s"), values("reference_train", "samples_per_s")
train_fp32 = values("tcva_train_fp32", "samples_per_s")
ref_train_bf16 = values("reference_train_bf16", "samples_per_s")
precision = next((x["result"].get("precision", "fp32") for x in runs if x["what"] == "tcva_train"), "fp32")
plan64, plan128, ref64 = plan_ms(64), plan_ms(128), values("reference_plan_64", "ms_per_plan")
sim = values("tcva_sim", "control_steps_per_s")
med = statistics.median
def cell(v, fmt):
    return f"**{fmt.format(med(v))}** ({fmt.format(min(v))}–{fmt.format(max(v))})"
# each round's ratio is taken within the round: both sides saw the same machine
ratio_train = [a / b for a, b in zip(train, ref_train)]
ratio_train_fp32 = [a / b for a, b in zip(train_fp32, ref_train)]
ratio_train_bf16 = [a / b for a, b in zip(train, ref_train_bf16)]
ratio_plan = [b / a for a, b in zip(plan64, ref64)]
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
flags = next((l for l in open("/proc/cpuinfo") if l.startswith("flags")), "")
isa = "AVX-512" if "avx512f" in flags else "AVX2 (no AVX-512)"
commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip()
summary = {"rounds": len(train), "cpu": cpu, "isa": isa, "commit": commit,
           "train_samples_per_s": train, "train_precision": precision, "train_fp32_samples_per_s": train_fp32,
           "reference_train_samples_per_s": ref_train, "train_ratio": ratio_train, "train_fp32_ratio": ratio_train_fp32,
           "reference_train_bf16_samples_per_s": ref_train_bf16, "train_ratio_to_bf16_reference": ratio_train_bf16,
           "plan_ms_hidden64": plan64, "plan_ms_hidden128": plan128, "reference_plan_ms_hidden64": ref64, "plan_ratio": ratio_plan,
           "sim_control_steps_per_s": sim}
json.dump(summary, open(os.path.join(out, "speed.json"), "w"), indent=2)
print(f"\n{cpu}, {isa}, commit {commit}; medians over {len(train)} alternating rounds (range)\n")
print("| figure | tcva | PyTorch reference | ratio (per round) | target |")
print("|---|---|---|---|---|")
print(f"| training samples/s (train.precision auto: {precision}) | {cell(train, '{:,.0f}')} | {cell(ref_train, '{:,.0f}')} | {cell(ratio_train, '{:.2f}×')} | ≥ 1,800 and ≥ 2× |")
if precision != "fp32":
    print(f"| training samples/s, both in {precision} | {cell(train, '{:,.0f}')} | {cell(ref_train_bf16, '{:,.0f}')} | {cell(ratio_train_bf16, '{:.2f}×')} | |")
    print(f"| training samples/s, both in fp32 | {cell(train_fp32, '{:,.0f}')} | {cell(ref_train, '{:,.0f}')} | {cell(ratio_train_fp32, '{:.2f}×')} | |")
print(f"| planning, hidden 64 [ms] | {cell(plan64, '{:.1f}')} | {cell(ref64, '{:.0f}')} | {cell(ratio_plan, '{:.2f}×')} | ≤ 40 and ≥ 4× |")
print(f"| planning, hidden 128 [ms] | {cell(plan128, '{:.1f}')} | | | ≤ 80 |")
if sim:
    print(f"| simulation control steps/s, one core | {cell(sim, '{:.0f}')} | | | ≥ 600 |")
PY
