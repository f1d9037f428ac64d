#!/bin/sh
# tcva drive and tcva tune from the command line, on the model quickstart_run trained
set -eu
tcva=$1; src=$2; runs=$3
ckpt=$runs/quickstart/models/trajectory_attention_seed1/best
out=$runs/quickstart-drive
rm -rf "$out"
"$tcva" drive "$src/configs/quickstart.yaml" --runs "$runs" --checkpoint "$ckpt" --episodes 2 --seconds 3 \
  --set plan.cem.samples=256 --out "$out/drive" --json > "$out.summary.json"
for f in summary.json episodes.csv steps.csv paths.png frames_000.png frames_001.png episodes/000_seed1.csv; do
  test -s "$out/drive/$f" || { echo "drive wrote no $f"; exit 1; }
done
# the planner's closed loop replays exactly: same config and seeds, same bytes
"$tcva" drive "$src/configs/quickstart.yaml" --runs "$runs" --checkpoint "$ckpt" --episodes 2 --seconds 3 \
  --set plan.cem.samples=256 --out "$out/drive-again" > /dev/null
# (all but the measured planning times, the columns whose name ends in ms)
without_ms() { awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) keep[i] = ($i !~ /ms$/) }
  { line = ""; for (i = 1; i <= NF; ++i) if (keep[i]) line = line $i ","; print line }' "$1"; }
for f in steps.csv episodes.csv; do
  without_ms "$out/drive/$f" > "$out/a.csv"; without_ms "$out/drive-again/$f" > "$out/b.csv"
  cmp "$out/a.csv" "$out/b.csv" || { echo "a second planner drive wrote another $f"; exit 1; }
done
# every plan scored its rollouts (a NaN model would leave -inf)
if awk -F, 'NR > 1 && ($NF == "-inf" || $NF == "nan")' "$out/drive/steps.csv" | grep -q .; then
  echo "steps.csv has plans without a finite predicted reward"; exit 1
fi
"$tcva" tune "$src/configs/quickstart.yaml" --runs "$runs" --checkpoint "$ckpt" --out "$out/tune" \
  --set tune.evaluations=4 --set tune.seconds=1 --set 'tune.seeds=[1]' --set 'tune.parameters=[{name: samples, lo: 64, hi: 512}]'
test "$(wc -l < "$out/tune/trace.csv")" -eq 5 || { echo "trace.csv should have a header and 4 evaluations"; cat "$out/tune/trace.csv"; exit 1; }
# the best parameters feed back into drive
"$tcva" drive "$src/configs/quickstart.yaml" --runs "$runs" --checkpoint "$ckpt" --episodes 1 --seconds 1 \
  --include "$out/tune/best.yaml" --out "$out/drive-tuned" > /dev/null
grep -q "samples" "$out/tune/best.yaml"
# bad input: exit 2 with the key named
if "$tcva" drive "$src/configs/quickstart.yaml" --runs "$runs" --checkpoint "$ckpt" --set plan.cem.samples=0 > "$out.err" 2>&1; then
  echo "samples=0 was accepted"; exit 1
fi
grep -q "plan.cem.samples" "$out.err" || { cat "$out.err"; exit 1; }

# default paths are the run folder's, as tcva run writes them: drive/<world>/<who>/,
# tune/<who>/ and models/<type>_seed<s>/ (a drive reference and a one-epoch training)
run=$runs/quickstart
rm -rf "$run/drive/test/straight" "$run/models/no_attention_seed3"
"$tcva" drive "$src/configs/quickstart.yaml" --runs "$runs" --policy straight --episodes 1 --seconds 1 > /dev/null
test -s "$run/drive/test/straight/summary.json" || { echo "tcva drive --policy straight wrote nothing in drive/test/straight/"; exit 1; }
# (the checkpoint copied under another seed, so that the run's own drive stays as it was)
mkdir -p "$out/models/trajectory_attention_seed9" && cp -r "$ckpt" "$out/models/trajectory_attention_seed9/best"
"$tcva" drive "$src/configs/quickstart.yaml" --runs "$runs" --checkpoint "$out/models/trajectory_attention_seed9/best" \
  --episodes 1 --seconds 1 --set plan.cem.samples=64 > "$out.default.log" 2>&1
grep -q "drive: 1 episodes -> $run/drive/test/trajectory_attention_seed9" "$out.default.log" \
  || { cat "$out.default.log"; echo "a planner drive's default folder is not drive/<world>/<type>_seed<s>"; exit 1; }
"$tcva" train "$src/configs/quickstart.yaml" --runs "$runs" --model no_attention --seed 3 --set train.epochs=1 > "$out.train.log" 2>&1 \
  || { cat "$out.train.log"; exit 1; }
test -d "$run/models/no_attention_seed3/best" || { cat "$out.train.log"; echo "tcva train's default folder is not models/<type>_seed<s>"; exit 1; }
rm -rf "$run/drive/test/straight" "$run/drive/test/trajectory_attention_seed9" "$run/models/no_attention_seed3"
echo ok
