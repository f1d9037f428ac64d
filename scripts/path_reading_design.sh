#!/usr/bin/env bash
# The development-world design behind docs/attention.md's "far steps see
# ground" (issue 23): which camera and feature map let trajectory attention's
# far steps weight cells that see only ground. DEVELOPMENT worlds only:
#   short: the toy_short generator with trail seed 31 and sections rough, smooth
#          (configs/toy_short.yaml reports seed 8, smooth, rough)
#   long:  the toy_swap generator with trail seed 21 (toy_swap reports seed 7)
# each with its swapped twin.
#   scripts/path_reading_design.sh [RUNS_DIR] [EPOCHS] [PAIRS] [VARIANTS]
# PAIRS: "short long" (default) or one of them; VARIANTS: indices (default all).
# Resumable: finished collections, trainings and evaluations are kept.
# Prints a markdown table per pair.
set -euo pipefail
set -f  # no globbing: the --set values hold brackets
cd "$(dirname "$0")/.."
runs=${1:-runs}
epochs=${2:-12}
pairs=${3:-short long}
only=${4:-}
tcva=build/tcva

declare -A config=([short]=configs/toy_short.yaml [long]=configs/toy_swap.yaml)
declare -A world=([short]="--set worlds.0.generate.seed=31 --set worlds.0.generate.trail.sections=[rough,smooth]"
                  [long]="--set worlds.0.generate.seed=21")
# data: tag | --set overrides of the camera or the ground (each tag collects its own data); every tag
# sets the whole camera, so that the table does not change with the configs' own camera (since issue 23 the
# toy configs carry the mast camera and 0.8 m cobbles)
declare -A camera=(
  [low]="--set camera.width=96 --set camera.height=72 --set camera.mount.z=0.25 --set camera.mount.pitch_deg=10 --set worlds.0.generate.classes.1.appearance.scale=0.35"
  [mast]="--set camera.width=96 --set camera.height=72 --set camera.mount.z=0.8 --set camera.mount.pitch_deg=14 --set worlds.0.generate.classes.1.appearance.scale=0.35"
  [mast70]="--set camera.width=96 --set camera.height=72 --set camera.mount.z=0.8 --set camera.mount.pitch_deg=10 --set camera.hfov_deg=70 --set worlds.0.generate.classes.1.appearance.scale=0.35"
  [mast128]="--set camera.width=128 --set camera.height=96 --set camera.mount.z=0.8 --set camera.mount.pitch_deg=14 --set worlds.0.generate.classes.1.appearance.scale=0.35"
  [mastcobble]="--set camera.width=96 --set camera.height=72 --set camera.mount.z=0.8 --set camera.mount.pitch_deg=14 --set worlds.0.generate.classes.1.appearance.scale=0.8"
)
# name | data | model type | --set overrides
variants=(
  "landed: camera 0.44 m, 90 deg, pitch 10, stride 8|low|trajectory_attention|"
  "camera 0.44 m, stride 4|low|trajectory_attention|model.feature_stride=4"
  "mast 0.99 m, pitch 14, stride 8|mast|trajectory_attention|"
  "mast 0.99 m, pitch 14, stride 4|mast|trajectory_attention|model.feature_stride=4"
  "mast 0.99 m, 70 deg, pitch 10, stride 8|mast70|trajectory_attention|"
  "no-attention, mast, pitch 14, stride 8|mast|no_attention|"
  "self-attention, mast, pitch 14, stride 8|mast|self_attention|"
  "mast, pitch 14, 128x96, stride 8|mast128|trajectory_attention|"
  "mast, pitch 14, rough cobbles 0.8 m (was 0.35)|mastcobble|trajectory_attention|"
  "no-attention, mast, rough cobbles 0.8 m|mastcobble|no_attention|"
  "self-attention, mast, rough cobbles 0.8 m|mastcobble|self_attention|"
  "no-attention, mast, pitch 14, 128x96|mast128|no_attention|"
  "self-attention, mast, pitch 14, 128x96|mast128|self_attention|"
)

for pair in $pairs; do
  out=""
  echo
  echo "### $pair: development pair"
  echo
  echo "| variant | validation | dev test | changed steps | steps reading ground | step 1 | step 6 | step 12 | best epoch |"
  echo "|---|---|---|---|---|---|---|---|---|"
  for k in "${!variants[@]}"; do
    if [ -n "$only" ] && ! [[ " $only " == *" $k "* ]]; then continue; fi
    IFS='|' read -r name cam type sets <<< "${variants[$k]}"
    name_run=dev_${pair}_${cam}
    # shellcheck disable=SC2086
    common=(--runs "$runs" --set "name=$name_run" ${world[$pair]} ${camera[$cam]})
    data=$runs/$name_run/data
    [ -f "$data/test/manifest.json" ] || "$tcva" collect "${config[$pair]}" "${common[@]:2}" --out "$data" >&2
    out=$runs/$name_run/design/v$k
    args=("${common[@]}" --set "train.epochs=$epochs")
    for s in $sets; do args+=(--set "$s"); done
    [ -d "$out/checkpoints/epoch_$(printf %04d "$epochs")" ] ||
      "$tcva" train "${config[$pair]}" "${args[@]}" --model "$type" --seed 1 --data "$data/train" --test "$data/test" --out "$out" >&2
    [ -s "$out/validation/evaluation.json" ] || "$tcva" evaluate "${config[$pair]}" --checkpoint "$out/best" --data "$data/train" \
        --subset validation --out "$out/validation" --overlays 0 > /dev/null
    [ -s "$out/test/evaluation.json" ] || "$tcva" evaluate "${config[$pair]}" --checkpoint "$out/best" --data "$data/test" \
        --out "$out/test" --overlays 8 > /dev/null
    /usr/bin/python3 - "$out" "$name" <<'PY'
import json, sys
out, name = sys.argv[1], sys.argv[2]
v = json.load(open(f"{out}/validation/evaluation.json"))["events"]["terrain"]
tj = json.load(open(f"{out}/test/evaluation.json"))
t = tj["events"]["terrain"]
best = json.load(open(f"{out}/best/state.json"))["epoch"]
s = t["accuracy_per_step"]
ch = t.get("terrain_change", {}).get("model", {}).get("changed_accuracy")
chs = "–" if ch is None else f"{100*ch:.1f}"
reading = tj.get("steps_reading_ground", "–")
print(f"| {name} | {100*v['accuracy']:.1f} | {100*t['accuracy']:.1f} | {chs} | {reading} "
      f"| {100*s[0]:.1f} | {100*s[5]:.1f} | {100*s[-1]:.1f} | {best} |")
PY
  done
  # the rules on the same test samples (those of the last variant's camera)
  [ -n "${out:-}" ] || continue
  /usr/bin/python3 - "$out" <<'PY'
import json, sys
t = json.load(open(f"{sys.argv[1]}/test/evaluation.json"))["events"]["terrain"]
c = t.get("terrain_change", {})
def ch(rule):
    v = c.get(rule, {}).get("changed_accuracy")
    return "–" if v is None else f"{100*v:.1f}"
print()
print(f"Rules on the dev test world: majority {100*t['baseline_majority']:.1f} (changed steps {ch('baseline_majority')}), "
      f"constant class (an oracle) {100*t['baseline_constant_class']:.1f} (changed steps {ch('baseline_constant_class')}), "
      f"scenery only {100*t.get('baseline_scenery_only', float('nan')):.1f} (changed steps {ch('baseline_scenery_only')}); "
      f"{c.get('changed_steps', 0)} changed steps.")
PY
done
