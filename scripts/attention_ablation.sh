#!/usr/bin/env bash
# The development-world ablation behind docs/attention.md: which routes from the
# image to trajectory attention's predictions leak the scenery, and what the
# mask's footprint does. It runs on a DEVELOPMENT pair of worlds (trail seed 21
# and its swapped twin), never on configs/toy_swap.yaml's test world.
#   scripts/attention_ablation.sh [RUNS_DIR] [EPOCHS]
# Resumable: finished trainings and evaluations are kept. Prints a markdown table.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-runs}
epochs=${2:-12}
tcva=build/tcva
config=configs/toy_swap.yaml
# the camera and ground this table was measured with (the toy configs changed both in issue 23:
# scripts/path_reading_design.sh)
dev=(--set name=toy_dev --set worlds.0.generate.seed=21 --set camera.mount.z=0.25 --set camera.mount.pitch_deg=10
     --set worlds.0.generate.classes.1.appearance.scale=0.35 --set model.cells_at_receptive_fields=false)
# the development worlds and their data
data=$runs/toy_dev/data
[ -f "$data/test/manifest.json" ] || "$tcva" collect "$config" "${dev[@]}" --out "$data" >&2

# name | model type | --set overrides
variants=(
  "landed: both LSTMs from the image, free sigma|trajectory_attention|model.trajectory.image_init=both model.trajectory.sigma=predicted model.trajectory.mask_cutoff=0 model.trajectory.max_sky_fraction=1"
  "paper fig. 2: lower LSTM from the image|trajectory_attention|model.trajectory.image_init=lower model.trajectory.sigma=predicted model.trajectory.mask_cutoff=0 model.trajectory.max_sky_fraction=1"
  "no image init, free sigma|trajectory_attention|model.trajectory.image_init=none model.trajectory.sigma=predicted model.trajectory.mask_cutoff=0 model.trajectory.max_sky_fraction=1"
  "no image init, sigma capped by a 0.45 m footprint|trajectory_attention|model.trajectory.sigma=footprint_cap model.trajectory.max_sky_fraction=1"
  "no image init, sigma = 0.45 m footprint|trajectory_attention|model.trajectory.sigma=footprint model.trajectory.max_sky_fraction=1"
  "no image init, sigma = 0.9 m footprint|trajectory_attention|model.trajectory.sigma=footprint model.trajectory.footprint=0.9 model.trajectory.max_sky_fraction=1"
  "no image init, footprint cap, no cell more than 25 % above the horizon|trajectory_attention|model.trajectory.sigma=footprint_cap model.trajectory.max_sky_fraction=0.25"
  "no image init, footprint cap, only cells wholly below the horizon (default)|trajectory_attention|model.trajectory.sigma=footprint_cap model.trajectory.max_sky_fraction=0"
  "no-attention (reference)|no_attention|"
  "self-attention (reference)|self_attention|"
)
echo "| variant | validation | dev test (swapped) | test per epoch (min–max) | step 1 | step 6 | step 12 | best epoch |"
echo "|---|---|---|---|---|---|---|---|"
for k in "${!variants[@]}"; do
  IFS='|' read -r name type sets <<< "${variants[$k]}"
  out=$runs/toy_dev/ablation/v$k
  args=(--runs "$runs" "${dev[@]}" --set "train.epochs=$epochs")
  for s in $sets; do args+=(--set "$s"); done
  # a finished training is kept as it is (also when later code adds config keys)
  [ -d "$out/checkpoints/epoch_$(printf %04d "$epochs")" ] ||
    "$tcva" train "$config" "${args[@]}" --model "$type" --seed 1 --data "$data/train" --test "$data/test" --out "$out" >&2
  [ -s "$out/validation/evaluation.json" ] || "$tcva" evaluate "$config" --checkpoint "$out/best" --data "$data/train" \
      --subset validation --out "$out/validation" --overlays 0 > /dev/null
  [ -s "$out/test/evaluation.json" ] || "$tcva" evaluate "$config" --checkpoint "$out/best" --data "$data/test" \
      --out "$out/test" --overlays 8 > /dev/null
  python3 - "$out" "$name" <<'PY'
import csv, json, sys
out, name = sys.argv[1], sys.argv[2]
v = json.load(open(f"{out}/validation/evaluation.json"))["events"]["terrain"]
t = json.load(open(f"{out}/test/evaluation.json"))["events"]["terrain"]
rows = list(csv.DictReader(open(f"{out}/metrics.csv")))
per_epoch = [float(r["test_terrain_accuracy"]) for r in rows]
best = json.load(open(f"{out}/best/state.json"))["epoch"]
s = t["accuracy_per_step"]
print(f"| {name} | {100*v['accuracy']:.1f} | {100*t['accuracy']:.1f} | {100*min(per_epoch):.1f}–{100*max(per_epoch):.1f} "
      f"| {100*s[0]:.1f} | {100*s[5]:.1f} | {100*s[-1]:.1f} | {best} |")
PY
done
