#!/usr/bin/env bash
# the off-road experiment at toy size (configs/offroad_tiny.yaml): every stage,
# drive, tune and the training-set sweep included; the report with table II,
# fig. 6, the tuning trace and the maps; shared starts identical across models,
# reference policies and two runs; a reference policy from the command line
# (`tcva drive --policy`) through the same loop; a second run skips everything.
set -euo pipefail
tcva=$1; src=$2; runs=$3
config=$src/configs/offroad_tiny.yaml
run=$runs/offroad_tiny
fail() { echo "offroad_run_test: $*"; exit 1; }
rm -rf "$run"
"$tcva" run "$config" --runs "$runs" > "$run.log" 2>&1 || { tail -30 "$run.log"; fail "tcva run failed"; }

# every stage ran, and the drive stages printed progress lines with the run's ETA
for stage in worldgen collect train_trajectory_attention_seed1 evaluate_no_attention_seed1_test \
             drive_random_train drive_straight_test drive_trajectory_attention_seed1_test drive_trajectory_attention_seed2_test \
             tune_self_attention_seed1 tune_self_attention_seed2 \
             drive_no_attention_seed1_train_tuned train_self_attention_seed1_frac50 evaluate_self_attention_seed1_frac50_test report; do
  grep -q "job $stage: done in" "$run.log" || fail "stage $stage did not run"
done
grep -q 'job drive_trajectory_attention_seed1_test: 2 episodes of 2, .* s elapsed, job ETA' "$run.log" \
  || fail "no progress line for a drive stage"

# the report: table II in the paper's layout, fig. 6, the tuning trace, the maps and frame strips
md=$run/report.md
grep -q '^## Closed loop — table II' "$md" || fail "report.md has no table II section"
grep -q '^| world | no-attention | self-attention | trajectory attention | random exploration | straight ahead |$' "$md" \
  || fail "table II's header is not models then references"
for row in '| train |' '| test |' '| train, tuned CEM |' '| test, tuned CEM |' '| test, paper (90 episodes) | 380.9 ± 101.6 |' \
           '| train, paper (90 episodes) | 96.9 ± 12.4 |'; do
  grep -qF "$row" "$md" || fail "report.md has no row starting '$row'"
done
cell='[+-][0-9.]* \[[+-][0-9.]*, [+-][0-9.]*\]( \(within noise\))?'
grep -Eq "^\| trajectory attention − no-attention \| $cell \| $cell \| $cell \| $cell \|\$" "$md" \
  || fail "report.md has no paired differences by start and seed (default and tuned CEM per world)"
grep -q '^### Return per training seed' "$md" || fail "report.md has no per-seed table II rows"
grep -q '^| test | 2 | ' "$md" || fail "report.md has no row of seed 2 on the test world"
grep -q '^### Distance driven per episode' "$md" || fail "report.md has no distance table"
# the rare events: precision, recall, AUROC, collision by what was hit, the reliability diagram
grep -q '^### collision: precision, recall, AUROC' "$md" || fail "report.md has no collision precision/recall table"
grep -q '| model | seed | best epoch | epochs trained (of 3) |' "$md" || fail "report.md has no early-stopping record per seed"
grep -q '| recall, leaving the world \[%\] |' "$md" || fail "report.md does not split collision recall by obstacle and border"
/usr/bin/python3 -c 'import json, sys; sys.exit(len(json.load(open(sys.argv[1]))["models"]["trajectory_attention"]["test"]["collision"]["binary"]["auroc"]) != 2)' \
  "$run/results.json" || fail "results.json has no collision AUROC per seed"
grep -q '^### Paired differences in return' "$run/headline.md" || fail "headline.md lacks the paired differences"
# the front page's verdicts on the test world come from the headline's paired table (scripts/readme_table.py)
verdicts=$(python3 "$src/scripts/readme_table.py" verdicts offroad "$run/headline.md") || fail "readme_table.py verdicts failed"
grep -q '^- trajectory attention − no-attention: [+-][0-9.]* \[[^]]*\], \(within noise\|a measured difference\)$' <<< "$verdicts" \
  || fail "the front page's verdicts lack trajectory attention against no-attention"
for f in plots/turbulence_class_data_efficiency.svg plots/collision_data_efficiency.svg plots/tune_trace.svg plots/collision_calibration.svg \
         drive/test/trajectory_attention_seed1/paths.png drive/train/straight/paths.png drive/test/no_attention_seed1/frames_000.png; do
  test -s "$run/$f" || fail "the run wrote no $f"
  grep -qF "($f)" "$md" || fail "report.md does not show $f"
done
grep -q 'on rocky: turbulence p10' "$md" || fail "report.md does not give the turbulence distribution per class"
"$src/scripts/check_report.sh" "$run/report.html" || fail "report.html does not render"

# shared starts: every policy and model met the same start poses on a world
starts() { cut -d, -f2-5 "$1"; }
ref=$run/drive/test/random/episodes.csv
for who in straight no_attention_seed1 self_attention_seed1 trajectory_attention_seed1 trajectory_attention_seed1_tuned; do
  cmp -s <(starts "$ref") <(starts "$run/drive/test/$who/episodes.csv") || fail "$who started elsewhere than random on the test world"
done
# a reference policy from the command line, in a separate run, drives the same starts and the same steps
"$tcva" drive "$config" --runs "$runs" --world "$run/worlds/test" --policy straight --out "$run.cli-straight" > /dev/null 2>&1 \
  || fail "tcva drive --policy straight failed"
cmp -s <(starts "$run/drive/test/straight/episodes.csv") <(starts "$run.cli-straight/episodes.csv") \
  || fail "tcva drive --policy straight started elsewhere than the run's straight stage"
cmp -s "$run/drive/test/straight/steps.csv" "$run.cli-straight/steps.csv" || fail "the command line's straight drive differs from the run's"

# a second run skips every stage and rewrites nothing
cp "$md" "$run.report-before.md"
"$tcva" run "$config" --runs "$runs" > "$run.second.log" 2>&1
if grep -q 'done in' "$run.second.log"; then grep 'done in' "$run.second.log"; fail "a second run redid a stage"; fi
cmp -s "$md" "$run.report-before.md" || fail "the second run changed report.md"

# a change to drive's pictures redoes the drives, and only them: tuning never reads drive's settings
"$tcva" run "$config" --runs "$runs" --set drive.frame_strips=0 > "$run.third.log" 2>&1 || fail "the third run failed"
grep -q "job drive_random_train: done in" "$run.third.log" || fail "a changed drive.frame_strips did not redo the drives"
for stage in tune_no_attention_seed1 tune_trajectory_attention_seed1 train_self_attention_seed1 collect; do
  grep -q "job $stage: up to date, skipped" "$run.third.log" || fail "a changed drive.frame_strips redid $stage"
done

# a model with one of its two seeds driven: its cell says so (and its ± is over that seed's episodes)
mv "$run/drive/test/self_attention_seed2" "$run/drive/test/self_attention_seed2.away"
"$tcva" report "$config" --runs "$runs" --set drive.frame_strips=0 > "$run.partial.log" 2>&1 || fail "the report of a partial run failed"
grep -q '^| test | [^|]* | [0-9.]* ± [0-9.]* (1 of 2 seeds; ± over its episodes) | ' "$md" || { grep '^| test |' "$md" | head -3; fail "a model driven by one of its two seeds is not marked"; }
mv "$run/drive/test/self_attention_seed2.away" "$run/drive/test/self_attention_seed2"
echo ok
