#!/usr/bin/env bash
# the short-section toy at test size (configs/toy_short_tiny.yaml): every stage
# runs; the report and results.json carry the changed-step metric (with the
# constant-class rule named an oracle), the boundary-distance figure and the
# steps whose masks read ground; a second run skips every stage.
set -euo pipefail
tcva=$1; src=$2; runs=$3
config=$src/configs/toy_short_tiny.yaml
run=$runs/toy_short_tiny
fail() { echo "toy_short_run_test: $*"; exit 1; }
rm -rf "$run"
"$tcva" run "$config" --runs "$runs" > "$run.log" 2>&1 || { tail -30 "$run.log"; fail "tcva run failed"; }
stages=(worldgen collect inspect report overlays)
for m in no_attention self_attention trajectory_attention; do
  stages+=("train_${m}_seed1" "evaluate_${m}_seed1_train" "evaluate_${m}_seed1_validation" "evaluate_${m}_seed1_test")
done
for stage in "${stages[@]}"; do
  grep -q "job $stage: done in" "$run.log" || fail "stage $stage did not run"
done

# provenance names the commit built, refreshed at build time (a run from a clean
# checkout publishes with build_commit == source_commit)
if git -C "$src" rev-parse HEAD > /dev/null 2>&1; then
  head=$(git -C "$src" rev-parse --short=12 HEAD)
  grep -qx "build_commit: $head" "$run/provenance.yaml" || fail "provenance.yaml's build_commit is not HEAD ($head): $(cat "$run/provenance.yaml")"
  grep -qx "source_commit: $head" "$run/provenance.yaml" || fail "provenance.yaml's source_commit is not HEAD ($head)"
fi

# train.test_every 2: epoch 1 has no test pass (empty cells), epoch 2 (the last) has one; the report still draws the curve
/usr/bin/python3 - "$run/models/trajectory_attention_seed1/metrics.csv" <<'PY' || fail "metrics.csv does not thin the per-epoch test pass"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert [r["epoch"] for r in rows] == ["1", "2"], rows
assert rows[0]["test_terrain_accuracy"] == "" and rows[0]["test_loss"] == "", rows[0]
assert 0 <= float(rows[1]["test_terrain_accuracy"]) <= 1, rows[1]
assert rows[0]["validation_terrain_accuracy"] != "", rows[0]
PY

md=$run/report.md
grep -q '^| set | no-attention | self-attention | trajectory attention | majority class | constant class (oracle) | scenery only |$' "$md" \
  || fail "report.md has no table I header naming the constant class an oracle"
grep -q 'Accuracy on the \*\*changed steps\*\* only' "$md" || fail "report.md has no changed-step table"
# headline.md, which the experiment page and the README paste, carries table I and the changed-step table
grep -q '^| set | no-attention | self-attention | trajectory attention | majority class | constant class (oracle) | scenery only |$' "$run/headline.md" \
  || fail "headline.md has no table I"
grep -q 'Accuracy on the \*\*changed steps\*\* only' "$run/headline.md" || fail "headline.md has no changed-step table"
grep -q 'Horizon steps (of 12) that read ground' "$md" || fail "report.md has no table of steps reading ground"
for f in plots/terrain_accuracy_by_boundary_distance.svg plots/terrain_accuracy_by_boundary_distance.png; do
  test -s "$run/$f" || fail "the run wrote no $f"
done
grep -qF '(plots/terrain_accuracy_by_boundary_distance.svg)' "$md" || fail "report.md does not show the boundary-distance figure"
for m in no-attention 'trajectory attention' 'constant class (oracle)'; do
  grep -q "$m" "$run/plots/terrain_accuracy_by_boundary_distance.svg" || fail "the boundary-distance figure has no curve for $m"
done
/usr/bin/python3 - "$run/results.json" "$run/models/trajectory_attention_seed1/test/evaluation.json" <<'PY' || fail "results.json or evaluation.json lacks the new metrics"
import json, math, sys
r = json.load(open(sys.argv[1]))
e = json.load(open(sys.argv[2]))
t = r["models"]["trajectory_attention"]["test"]["terrain"]["terrain_change"]
assert len(t["changed_accuracy"]) == 1, t
tc = e["events"]["terrain"]["terrain_change"]
assert tc["changed_steps"] > 0, "a short-section world has changed steps"
# the constant-class oracle scores 0 on the changed steps by construction
assert tc["baseline_constant_class"]["changed_accuracy"] == 0.0, tc["baseline_constant_class"]
assert len(tc["bins"]) == len(tc["model"]["by_boundary_distance"])
g = e["ground_mass_per_step"]
assert len(g) == 12 and e["steps_reading_ground"] == sum(v >= 0.5 for v in g), (g, e["steps_reading_ground"])
assert r["models"]["trajectory_attention"]["test"]["terrain"]["steps_reading_ground"] == [e["steps_reading_ground"]]
PY

# a second run skips every stage
"$tcva" run "$config" --runs "$runs" > "$run.second.log" 2>&1
if grep -q 'done in' "$run.second.log"; then grep 'done in' "$run.second.log"; fail "a second run redid a stage"; fi
for stage in "${stages[@]}"; do
  grep -q "job $stage: up to date, skipped" "$run.second.log" || fail "the second run did not skip $stage"
done

# tcva report on a run whose inspect.json another version wrote: exit 2 naming the file, not a bug's exit 1
copy=$runs/toy_short_tiny_report_copy
rm -rf "$copy" && mkdir -p "$copy" && cp -r "$run" "$copy/toy_short_tiny"
echo '{"dataset": "train", "shards": 1, "episodes": 1, "samples": 1, "distance_m": 1, "samples_per_world": {}, "terrain_share": {}, "turbulence_class_share": [], "turbulence_by_terrain": {"smooth": 0.5}}' \
  > "$copy/toy_short_tiny/data/train/inspect.json"
set +e
"$tcva" report "$config" --runs "$copy" > "$copy.log" 2>&1
rc=$?
set -e
[ "$rc" -eq 2 ] || { cat "$copy.log"; fail "a report over an old inspect.json exited $rc, not 2"; }
grep -q "data/train/inspect.json: not the inspect summary" "$copy.log" || { cat "$copy.log"; fail "the error does not name inspect.json"; }
rm -rf "$copy"

# a matched ablation's report (experiment.compare_with) sets its run beside the
# base's results.json: the run's own models stand in for an ablation here
cmp=$runs/toy_short_tiny_compare
rm -rf "$cmp" && mkdir -p "$runs/compare_configs"
cp -r "$run" "$cmp"
printf 'include: %s\nname: toy_short_tiny_compare\nexperiment:\n  compare_with: toy_short_tiny\n' "$config" \
  > "$runs/compare_configs/compare.yaml"
"$tcva" report "$runs/compare_configs/compare.yaml" --runs "$runs" > "$cmp.log" 2>&1 || { cat "$cmp.log"; fail "the comparison report failed"; }
grep -q '^### Matched comparison with toy_short_tiny$' "$cmp/report.md" || fail "report.md has no matched-comparison section"
grep -qF '| trajectory attention (toy_short_tiny) − no-attention (this run) |' "$cmp/report.md" \
  || fail "the matched comparison has no row of the base's method against a model of this run"
grep -qF '| no-attention (this run) − no-attention (toy_short_tiny) |' "$cmp/report.md" \
  || fail "the matched comparison has no row of a model against its own type in the base"
rm -rf "$cmp" "$runs/compare_configs"
echo ok
