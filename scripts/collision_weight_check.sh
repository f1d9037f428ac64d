#!/usr/bin/env bash
# Issue 26's choice of the collision loss's rebalancing (model.events[].positive_weight),
# on the off-road TRAIN world's validation split only (the test world is never
# read): 40,000 samples of configs/offroad.yaml's train world, no-attention and
# trajectory attention trained with each weight, each scored on its own
# validation split; prints a table of the collision head's AUROC, precision,
# recall and Brier score, and the turbulence accuracy beside them.
#   scripts/collision_weight_check.sh [OUT] [WEIGHTS...]   (default runs/dev_collision_weight, 1 10 40; TCVA=path picks the binary)
set -euo pipefail
set -f  # no globbing: the --set values hold brackets
cd "$(dirname "$0")/.."
out=${1:-runs/dev_collision_weight}
shift || true
weights=("$@")
[ ${#weights[@]} -gt 0 ] || weights=(1 10 40)
tcva=${TCVA:-build/tcva}
config=configs/offroad.yaml
epochs=5
mkdir -p "$out/models"
if [ ! -f "$out/data/train/manifest.json" ]; then
  "$tcva" collect "$config" --out "$out/data" --set collect.worlds=[train] --set collect.samples=40000 > "$out/collect.log" 2>&1
fi
for w in "${weights[@]}"; do
  events="[{name: turbulence_class}, {name: collision, positive_weight: $w}, {name: delta_position, weight: 0.5}]"
  for m in no_attention trajectory_attention; do
    dir=$out/models/${m}_w$w
    if [ ! -f "$dir/validation/evaluation.json" ]; then
      "$tcva" train "$config" --model "$m" --data "$out/data/train" --out "$dir" --set "model.events=$events" \
        --set train.epochs=$epochs > "$dir.log" 2>&1
      "$tcva" evaluate "$config" --checkpoint "$dir/best" --data "$out/data/train" --subset validation --out "$dir/validation" \
        --set "model.events=$events" >> "$dir.log" 2>&1
    fi
  done
done
/usr/bin/python3 - "$out" "${weights[@]}" <<'PY'
import json, sys
out, weights = sys.argv[1], sys.argv[2:]
pct = lambda v: "–" if v is None else f"{100 * v:.1f}"
print("validation split of the off-road train world (40,000 samples), 5 epochs, best-validation epoch")
print("| model | positive_weight | collision AUROC [%] | precision [%] | recall [%] | Brier | positives [%] | turbulence accuracy [%] |")
print("|---|---:|---:|---:|---:|---:|---:|---:|")
for m in ("no_attention", "trajectory_attention"):
    for w in weights:
        e = json.load(open(f"{out}/models/{m}_w{w}/validation/evaluation.json"))["events"]
        b = e["collision"]["binary"]
        n = b["positives"] + b["negatives"]
        print(f"| {m} | {w} | {pct(b['auroc'])} | {pct(b['precision'])} | {pct(b['recall'])} | {b['brier']:.4f} | "
              f"{100 * b['positives'] / n:.2f} | {pct(e['turbulence_class']['accuracy'])} |")
PY
