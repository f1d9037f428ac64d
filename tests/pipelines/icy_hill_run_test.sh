#!/usr/bin/env bash
# the icy-hill experiment at toy size (configs/icy_hill_tiny.yaml, which
# includes configs/icy_hill.yaml): the steering and lock networks with their
# history network trained per model, two-stage drives at 100 % and 50 % of the
# data beside the reference drivers, the lock-rule and friction ablations, the
# report with table III; shared starts across drivers; a second run skips all.
set -euo pipefail
tcva=$1; src=$2; runs=$3
config=$(cd "$src" && pwd)/configs/icy_hill_tiny.yaml
run=$runs/icy_hill_tiny
fail() { echo "icy_hill_run_test: $*"; exit 1; }
rm -rf "$run"
"$tcva" run "$config" --runs "$runs" > "$run.log" 2>&1 || { tail -30 "$run.log"; fail "tcva run failed"; }

# both networks of every model, the 50 % sets, and every kind of drive
for stage in collect collect_lock train_trajectory_attention_seed1 train_lock_trajectory_attention_seed1 \
             train_lock_self_attention_seed1_frac50 evaluate_lock_no_attention_seed1_test \
             drive_never_lock_train drive_expert_lock_test_a drive_always_lock_test_a_ice0.3 \
             drive_trajectory_attention_seed1_test_a drive_no_attention_seed1_frac50_train \
             drive_self_attention_seed1_lock_expert_test_a drive_no_attention_seed1_frac50_lock_on_train drive_trajectory_attention_seed1_train_ice0.3 report; do
  grep -q "job $stage: done in" "$run.log" || fail "stage $stage did not run"
done
test -s "$run/models/lock_trajectory_attention_seed1/best/state.json" || fail "no lock network checkpoint"
# the lock networks: one per model, on their own data (the lock a fair coin), predicting the traction deficit
test -s "$run/lock_data/train/manifest.json" || fail "no lock data collected"
lock_samples=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["samples"])' "$run/lock_data/train/manifest.json")
[ "$lock_samples" = 200 ] || fail "the lock data has $lock_samples samples, not lock_data.samples' 200"
for net in lock_trajectory_attention_seed1 lock_self_attention_seed1 lock_no_attention_seed1; do
  grep -q '"traction_deficit"' "$run/models/$net/best/state.json" || fail "$net does not predict the traction deficit"
done
grep -q "\"data\": \"$run/lock_data/test_a\"" "$run/models/lock_no_attention_seed1/test/evaluation.json" \
  || fail "the lock network was not tested on the lock data"
grep -q "\"data\": \"$run/data/test_a\"" "$run/models/no_attention_seed1/test/evaluation.json" \
  || fail "the steering network was not tested on the steering data"
for net in trajectory_attention_seed1 lock_no_attention_seed1; do
  grep -q 'history: 3' "$run/models/$net/best/state.json" || fail "$net has no history network"
done
test -d "$run/worlds/train_ice0.3" || fail "no friction-sweep world"

# the report: table III in the paper's layout beside the paper's figures, the lock tables, the sweep, the maps
md=$run/report.md
grep -q '^## Closed loop on the hill — table III' "$md" || fail "report.md has no table III section"
grep -q '^| world | no-attention | self-attention | trajectory attention |$' "$md" || fail "table III's header is not the three models"
for row in '| train (100 % data) |' '| test (100 % data) |' '| train (50 % data) |' '| test (50 % data), paper | 28.3 ± 26.1 | 38.0 ± 29.7 | 58.3 ± 33.8 |' \
           '| test (100 % data), paper | 1.43 ± 0.32 |' '| train | to the goal, never lock |' '| test | trajectory attention, lock expert |' \
           '| test | self-attention, 50 % data |'; do
  grep -qF "$row" "$md" || fail "report.md has no row starting '$row'"
done
grep -q '^| train | to the goal, expert lock | dirt [0-9.]*, ice [0-9.]* |' "$md" || fail "no lock use per terrain class"
# the split-friction lock table: lock use and traction deficit by the ground under the driven axles
grep -q '^### Lock use and traction deficit by the ground under the driven axles' "$md" || fail "no lock table by axle ground"
grep -q '^| world | driver | .*dirt: share locked (steps) | ice: share locked (steps) | .*split: share locked (steps) |' "$md" \
  || fail "the axle-ground table lacks dirt, ice and split"
grep -q '^| train | to the goal, always lock | .*| [0-9.]* / – |' "$md" || fail "always-lock has no locked deficit"
# each lock network's predicted benefit of locking against the measured one, on its own (randomised) data
grep -q '"lock_benefit"' "$run/models/lock_trajectory_attention_seed1/test/evaluation.json" || fail "no lock benefit in the evaluation"
grep -q '^### Lock networks: predicted benefit of locking against the measured one' "$md" || fail "no lock-benefit section"
grep -q '^| lock network, trajectory attention seed 1 | test | all | ' "$md" || fail "no lock-benefit row of trajectory attention's lock network"
test -s "$run/plots/lock_benefit.svg" || fail "no lock-benefit figure"
# the lock rules paired by start: the two-stage planner against the same steering under the other rule and the scripted drivers
grep -q '^### The lock rules paired by start' "$md" || fail "no paired lock-rule table"
for b in 'the same steering, lock expert' 'the same steering, lock on' 'to the goal, never lock' 'to the goal, always lock'; do
  grep -q "^| test | trajectory attention | $b | [+-][0-9.]* \[" "$md" || fail "no paired row of trajectory attention against $b"
done
grep -q "^| test, μ_ice 0.3 | trajectory attention | the same steering, lock expert | [+-][0-9.]* \[" "$md" \
  || fail "no paired row on the friction-sweep copies"
# table III's models paired by start (seeds and starts resampled), in the report and results.json
grep -q '^### Paired differences in route (same starts)' "$md" || fail "no paired table of table III's models"
for row in '| test (100 % data) | trajectory attention − no-attention |' '| test (50 % data) | self-attention − no-attention |' \
           '| train (100 % data) | trajectory attention − self-attention |'; do
  grep -qF "$row" "$md" || fail "the paired model table has no row starting '$row'"
done
python3 -c 'import json, sys; p = json.load(open(sys.argv[1]))["drive"]["test"]["trajectory_attention"]["paired_route"]["no_attention"]; assert p["lo"] <= p["mean"] <= p["hi"] and (p["seeds"], p["starts"], p["pairs"]) == (1, 2, 2), p' \
  "$run/results.json" || fail "results.json lacks trajectory attention's paired route against no-attention"
# the front page's verdicts on the test hills come from these tables (scripts/readme_table.py)
verdicts=$(python3 "$src/scripts/readme_table.py" verdicts icy_hill "$md") || fail "readme_table.py verdicts failed"
for row in '| a − b | 100 % data | 50 % data |' '| trajectory attention − no-attention | ' \
           '| trajectory attention, its lock − the scripted always-lock driver | ' \
           '| trajectory attention, its lock − the same steering always locking | '; do
  grep -qF "$row" <<< "$verdicts" || fail "the front page's verdicts have no row '$row'"
done
grep -q '^| trajectory attention − no-attention | [+-][0-9.]* \[.*\] .*| [+-][0-9.]* \[' <<< "$verdicts" \
  || fail "the verdicts lack an interval at each share"
grep -q '^| world | driver | μ 0.05 | μ 0.3 |$' "$md" || fail "the friction sweep's table lacks the configured and swept mu"
for f in plots/friction_sweep.svg drive/train/never_lock/paths.png drive/test_a/trajectory_attention_seed1/paths.png; do
  test -s "$run/$f" || fail "the run wrote no $f"
  grep -qF "($f)" "$md" || fail "report.md does not show $f"
done
# headline.md (the experiment page's table): a run with a friction sweep shows the sweep; one without, table III
grep -q "^### Friction of 'ice' varied" "$run/headline.md" || fail "headline.md lacks the friction sweep"
"$src/scripts/check_report.sh" "$run/report.html" || fail "report.html does not render"

# shared starts: every driver met the same start poses on a world
starts() { cut -d, -f2-5 "$1"; }
ref=$run/drive/test_a/never_lock/episodes.csv
for who in expert_lock no_attention_seed1 trajectory_attention_seed1_frac50 self_attention_seed1_lock_expert; do
  cmp -s <(starts "$ref") <(starts "$run/drive/test_a/$who/episodes.csv") || fail "$who started elsewhere on test_a"
done

# a re-drive ablation (experiment.models_from) drives the first run's models and trains nothing
abl=$runs/icy_hill_tiny_redrive.yaml
printf 'include: %s\nname: icy_hill_tiny_redrive\nexperiment:\n  models_from: icy_hill_tiny\n  compare_with: icy_hill_tiny\n  drive_fractions: []\n  model_locks: [off, expert]\n  references: []\n  friction_sweep: {values: []}\n' "$config" > "$abl"
rm -rf "$runs/icy_hill_tiny_redrive"
"$tcva" run "$abl" --runs "$runs" > "$run.redrive.log" 2>&1 || { tail -20 "$run.redrive.log"; fail "the re-drive run failed"; }
if grep -q 'job \(collect\|train_\)' "$run.redrive.log"; then fail "the re-drive run collected or trained"; fi
grep -q "job drive_trajectory_attention_seed1_lock_off_test_a: done in" "$run.redrive.log" || fail "the re-drive run did not drive"
grep -q "\"checkpoint\": \"$run/models/trajectory_attention_seed1/best\"" "$runs/icy_hill_tiny_redrive/drive/test_a/trajectory_attention_seed1_lock_off/summary.json" \
  || fail "the re-drive run drove other models than the first run's"
"$tcva" report "$abl" --runs "$runs" > "$run.redrive_report.log" 2>&1 || { tail -5 "$run.redrive_report.log"; fail "tcva report of the re-drive run failed"; }
# paired with the base run (experiment.compare_with), start by start: its expert-lock drive is the base's own
# (the same networks, starts and settings), so it minus the base's planner is the base's planner minus that
# drive, negated
grep -q '^### Paired with icy_hill_tiny.s planners' "$runs/icy_hill_tiny_redrive/report.md" || fail "the re-drive report is not paired with its base"
grep -q '^| test | trajectory attention, lock off | [+-][0-9.]* \[' "$runs/icy_hill_tiny_redrive/report.md" || fail "no paired row of the re-drive's lock-off planner"
python3 - "$run/results.json" "$runs/icy_hill_tiny_redrive/results.json" <<'PY' || fail "the re-drive's expert-lock planner minus the base's is not the base's paired lock-rule cell negated"
import json, sys
base = json.load(open(sys.argv[1]))["drive"]["test"]["trajectory_attention"]["paired_route"]["lock_expert"]
mine = json.load(open(sys.argv[2]))["drive"]["test"]["trajectory_attention_lock_expert"]["paired_with_base"]
assert abs(mine["mean"] + base["mean"]) < 1e-9 and abs(mine["lo"] + base["hi"]) < 1e-9 and abs(mine["hi"] + base["lo"]) < 1e-9, (mine, base)
assert (mine["seeds"], mine["starts"]) == (base["seeds"], base["starts"]), (mine, base)
PY
# ... and the ablation tables' paired column (scripts/readme_table.py) prints that cell as the report does
cell=$(python3 "$src/scripts/readme_table.py" paired "$runs/icy_hill_tiny_redrive" test trajectory_attention_lock_expert) || fail "readme_table.py paired failed"
# (the report's interval, then its seed count in parentheses)
interval=$(sed 's/ ([0-9]* seeds\?)$//' <<< "$cell") seeds=$(sed -n 's/.* (\([0-9]*\) seeds\?)$/\1/p' <<< "$cell")
grep -qF "| test | trajectory attention, lock expert | $interval | $seeds |" "$runs/icy_hill_tiny_redrive/report.md" \
  || fail "the ablation tables' paired cell '$cell' is not the report's"

# experiment.lock_networks shared: one lock network on the whole split locks for every planner, here of
# a type (lock_network_type) that no planner has
sh=$runs/icy_hill_tiny_shared.yaml
printf 'include: %s\nname: icy_hill_tiny_shared\nexperiment:\n  lock_networks: shared\n  lock_network_type: no_attention\n  models: [trajectory_attention]\n  overlays: 0\n  drive_worlds: [train]\n  world_groups: [{name: train, worlds: [train]}]\n  model_locks: [policy]\n  references: []\n  friction_sweep: {values: []}\ndrive: {episodes: 1}\n' "$config" > "$sh"
rm -rf "$runs/icy_hill_tiny_shared"
"$tcva" run "$sh" --runs "$runs" > "$run.shared.log" 2>&1 || { tail -20 "$run.shared.log"; fail "the shared-lock run failed"; }
grep -q "job train_lock_no_attention_seed1: done in" "$run.shared.log" || fail "the shared lock network was not trained"
if grep -q 'job train_lock_\(trajectory_attention\|no_attention_seed1_frac\)' "$run.shared.log"; then fail "a lock network besides the shared one was trained"; fi
if grep -q 'job train_no_attention_seed1' "$run.shared.log"; then fail "the lock network's type was trained as a planner"; fi
grep -q "\"lock_checkpoint\": \"$runs/icy_hill_tiny_shared/models/lock_no_attention_seed1/best\"" \
  "$runs/icy_hill_tiny_shared/drive/train/trajectory_attention_seed1_frac50/summary.json" || fail "a planner did not lock with the shared network"
grep -q '^### Percent of the route to the goal completed' "$runs/icy_hill_tiny_shared/headline.md" || fail "headline.md lacks table III"

# two training seeds: table III's cell is the mean of the seeds' means ± σ over the seeds (each seed's mean over
# its episodes, checked here from the drives' episodes.csv), the pooled tables pool both seeds' drives
two=$runs/icy_hill_tiny_seeds.yaml
printf 'include: %s\nname: icy_hill_tiny_seeds\nexperiment:\n  compare_with: icy_hill_tiny\n  seeds: [1, 2]\n  drive_seeds: [1, 2]\n  models: [trajectory_attention]\n  fractions: []\n  drive_fractions: []\n  overlays: 0\n  drive_worlds: [train]\n  world_groups: [{name: train, worlds: [train]}]\n  model_locks: [policy]\n  references: [never_lock]\n  friction_sweep: {values: []}\ndrive: {episodes: 3, frame_strips: 0}\n' "$config" > "$two"
rm -rf "$runs/icy_hill_tiny_seeds"
"$tcva" run "$two" --runs "$runs" > "$run.seeds.log" 2>&1 || { tail -20 "$run.seeds.log"; fail "the two-seed run failed"; }
expected=$(python3 - "$runs/icy_hill_tiny_seeds/drive/train" <<'PY'
import csv, statistics, sys
means = [statistics.mean(float(r["route_percent"]) for r in csv.DictReader(open(f"{sys.argv[1]}/trajectory_attention_seed{s}/episodes.csv")))
         for s in (1, 2)]
print(f"{statistics.mean(means):.1f} ± {statistics.stdev(means):.1f}")
PY
)
grep -qF "| train (100 % data) | **$expected** |" "$runs/icy_hill_tiny_seeds/headline.md" \
  || { grep 'train (100 % data) |' "$runs/icy_hill_tiny_seeds/headline.md"; fail "table III's two-seed cell is not $expected (the seeds' means ± σ)"; }
grep -q "With 2 training seeds, a model's cell is the mean over seeds" "$runs/icy_hill_tiny_seeds/headline.md" || fail "table III does not say its ± is over seeds"
python3 - "$runs/icy_hill_tiny_seeds" <<'PY' || fail "results.json lacks the two-seed pairing, each seed's own numbers or the seeds' pooled steps"
import json, sys
run = sys.argv[1]
r = json.load(open(f"{run}/results.json"))["drive"]["train"]
p = r["trajectory_attention"]["paired_route"]["never_lock"]
assert (p["seeds"], p["starts"], p["pairs"]) == (2, 3, 6), p
assert r["trajectory_attention_seed1"]["route_percent"]["n"] == 3 and r["trajectory_attention_seed2"]["route_percent"]["n"] == 3, r.keys()
steps = [sum(t["steps"] for t in json.load(open(f"{run}/drive/train/trajectory_attention_seed{s}/summary.json"))["by_terrain"].values())
         for s in (1, 2)]
pooled = sum(t["steps"] for t in r["trajectory_attention"]["by_terrain"].values())
assert pooled == sum(steps) and min(steps) > 0, (pooled, steps)
PY
grep -q '^| train | trajectory attention, seed 2 | ' "$runs/icy_hill_tiny_seeds/report.md" || fail "the endings table has no row of seed 2"
# a retraining ablation beside its base (experiment.compare_with): test accuracy seed by seed, and route start by
# start over the one seed both drove
grep -q '^### Matched comparison with icy_hill_tiny' "$runs/icy_hill_tiny_seeds/report.md" || fail "the two-seed run's report has no matched comparison"
grep -q '^| train | trajectory attention | [+-][0-9.]* \[.*\] .*| 1 |$' "$runs/icy_hill_tiny_seeds/report.md" \
  || fail "the two-seed run's planner is not paired with the base's over the one seed both drove"

# a second run skips every stage
"$tcva" run "$config" --runs "$runs" > "$run.second.log" 2>&1
if grep -q 'done in' "$run.second.log"; then grep 'done in' "$run.second.log"; fail "a second run redid a stage"; fi
echo ok
