#!/usr/bin/env bash
# tcva run's report on the quickstart run (quickstart_run made it): report.md
# and report.html with table I and the plots, every image rendering in
# headless Chromium, and a second run that skips every stage.
set -euo pipefail
tcva=$1; src=$2; runs=$3
run=$runs/quickstart
fail() { echo "run_report_test: $*"; exit 1; }
for f in report.md report.html results.json timing.json overlays/validation.png overlays/test.png \
         plots/terrain_accuracy_per_epoch.svg plots/terrain_accuracy_per_epoch.png plots/terrain_accuracy_per_epoch.gp \
         plots/terrain_accuracy_per_step.svg plots/terrain_accuracy_per_step.png; do
  test -s "$run/$f" || fail "the run wrote no $f"
done
# table I's layout: one row per set, the paper's rows beside ours, the three models and the baselines as columns
grep -q '^| set | no-attention | self-attention | trajectory attention | majority class | constant class (oracle) | scenery only |$' "$run/report.md" \
  || fail "report.md has no table I header"
for row in '| train |' '| validation |' '| test |' '| validation, paper | 93.40 ± 0.91 |' '| test, paper | 46.16 ± 4.44 |'; do
  grep -qF "$row" "$run/report.md" || fail "report.md has no row starting '$row'"
done
# the report opens with its result: the summary (the headline tables) before the worlds and the data,
# each table headed with the run's own seeds and epochs (the paper's caption names only its rows)
summary=$(grep -n '^## Summary$' "$run/report.md" | cut -d: -f1); worlds=$(grep -n '^## Worlds$' "$run/report.md" | cut -d: -f1)
[ -n "$summary" ] && [ -n "$worlds" ] && [ "$summary" -lt "$worlds" ] || fail "report.md does not open with its summary"
seeds=$(/usr/bin/python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['seeds']))" "$run/results.json")
grep -q "^### terrain — this run: $seeds seeds\?, 3 epochs; the paper's rows: Table I" "$run/report.md" \
  || fail "table I's heading does not state the run's own seeds and epochs"
# every model still improving at its last epoch: said beside the paper's rows, and only then
if /usr/bin/python3 -c "import json,sys; r = json.load(open(sys.argv[1])); sys.exit(0 if all(e == 3 for m in r['models'].values() for e in m['best_epoch']) else 1)" "$run/results.json"; then
  grep -q '^\*\*Under-trained\*\*' "$run/report.md" || fail "an under-trained run does not say so"
else
  if grep -q '^\*\*Under-trained\*\*' "$run/report.md"; then fail "a run with an earlier best epoch is called under-trained"; fi
fi
grep -q '^set xtics 1$' "$run/plots/terrain_accuracy_per_epoch.gp" || fail "the epoch axis has no whole-epoch tics"
# the quickstart runs every stage: its report has the closed loop (drives, then the tuning, then the tuned drives)
grep -q '^## Closed loop' "$run/report.md" || fail "report.md has no closed-loop section"
grep -q '^## Tuning CEM (NLopt)' "$run/report.md" || fail "report.md has no tuning section"
for f in drive/test/random/summary.json drive/test/trajectory_attention_seed1/summary.json tune/trajectory_attention_seed1/best.yaml \
         drive/test/trajectory_attention_seed1_tuned/summary.json; do
  test -s "$run/$f" || fail "the run wrote no $f"
done
grep -q '<svg' "$run/plots/terrain_accuracy_per_epoch.svg" || fail "the epoch plot is not an SVG"
# the plots carry a curve per model
for m in no-attention self-attention 'trajectory attention'; do
  grep -q "$m" "$run/plots/terrain_accuracy_per_step.svg" || fail "the horizon plot has no curve for $m"
done
# the HTML is self-contained and renders: every image decodes in Chromium
"$src/scripts/check_report.sh" "$run/report.html" || fail "report.html does not render"
if grep -q 'src="[^d]' "$run/report.html"; then fail "report.html links an image instead of embedding it"; fi
# a second run skips every stage and rewrites nothing
cp "$run/report.md" "$run.report-before.md"
"$tcva" run "$src/configs/quickstart.yaml" --runs "$runs" > "$run.second.log" 2>&1
if grep -q 'done in' "$run.second.log"; then grep 'done in' "$run.second.log"; fail "a second run redid a stage"; fi
for stage in worldgen collect inspect train_no_attention_seed1 train_self_attention_seed1 train_trajectory_attention_seed1 \
             evaluate_trajectory_attention_seed1_test evaluate_no_attention_seed1_validation overlays drive_random_test \
             drive_trajectory_attention_seed1_test tune_trajectory_attention_seed1 drive_trajectory_attention_seed1_test_tuned report; do
  grep -q "job $stage: up to date, skipped" "$run.second.log" || fail "the second run did not skip $stage"
done
cmp -s "$run/report.md" "$run.report-before.md" || fail "the second run changed report.md"
echo ok
