#!/bin/sh
# tcva drive and tcva tune from the command line, on the model quickstart_run trained
set -eu
tcva=$1; src=$2; runs=$3
ckpt=$runs/quickstart/models/trajectory_attention_seed1/best
out=$runs/quickstart-drive
rm -rf "$out"
"$tcva" drive "$src/configs/quickstart.yaml" --runs "$runs" --checkpoint "$ckpt" --episodes 2 --seconds 3 \
  --set plan.cem.samples=256 --out "$out/drive" > "$out.summary.json"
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
echo ok
