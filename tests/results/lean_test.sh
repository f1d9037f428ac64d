#!/usr/bin/env bash
# scripts/lean_results.py: dedup removes a figure another folder already has
# and points every link at the copy that stays (main runs before ablations);
# thin removes what is outside plots/ and names it in the report instead of
# leaving a broken link, and the gnuplot scripts; json unindents the JSON;
# all run twice without changing anything more.
set -euo pipefail
src=$1
lean="/usr/bin/python3 $src/scripts/lean_results.py"
fail() { echo "lean_test: $*"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
r=$tmp/results
mkdir -p "$r/hill/worlds/train" "$r/ablations/cost/worlds/train" "$r/ablations/cost/plots" "$r/ablations/cost/drive/a"
printf 'same picture' > "$r/hill/worlds/train/preview.png"
cp "$r/hill/worlds/train/preview.png" "$r/ablations/cost/worlds/train/preview.png"
printf 'a map' > "$r/ablations/cost/drive/a/paths.png"
printf '<svg/>' > "$r/ablations/cost/plots/sweep.svg"
printf 'plot "-"' > "$r/ablations/cost/plots/sweep.gp"
cat > "$r/ablations/cost/report.md" <<'MD'
![the world](worlds/train/preview.png)
![a map](drive/a/paths.png)
![the sweep](plots/sweep.svg)
[a page](https://example.org/x.png)
MD

$lean dedup "$r" > "$tmp/out" || { cat "$tmp/out"; fail "dedup failed"; }
test -e "$r/hill/worlds/train/preview.png" || fail "dedup removed the main run's copy"
test ! -e "$r/ablations/cost/worlds/train/preview.png" || fail "dedup kept the ablation's duplicate"
grep -qF '![the world](../../hill/worlds/train/preview.png)' "$r/ablations/cost/report.md" \
  || { cat "$r/ablations/cost/report.md"; fail "the link does not point at the copy that stays"; }

$lean thin "$r/ablations/cost" > "$tmp/out" || { cat "$tmp/out"; fail "thin failed"; }
test ! -e "$r/ablations/cost/drive/a/paths.png" || fail "thin kept a map outside plots/"
test -e "$r/ablations/cost/plots/sweep.svg" || fail "thin removed a figure in plots/"
test ! -e "$r/ablations/cost/plots/sweep.gp" || fail "thin kept a gnuplot script"
grep -qF '*(figure `drive/a/paths.png` not committed' "$r/ablations/cost/report.md" \
  || { cat "$r/ablations/cost/report.md"; fail "the report does not name the figure left out"; }
grep -qF '![the sweep](plots/sweep.svg)' "$r/ablations/cost/report.md" || fail "thin touched a kept figure's link"
grep -qF '[a page](https://example.org/x.png)' "$r/ablations/cost/report.md" || fail "thin touched a web link"

# json: the same values, one per line, no indentation; the non-ASCII kept
printf '{\n  "b": [\n    1.5,\n    2\n  ],\n  "a": "μ 0.3"\n}\n' > "$r/ablations/cost/results.json"
$lean json "$r" > "$tmp/out" || { cat "$tmp/out"; fail "json failed"; }
printf '{\n"b": [\n1.5,\n2\n],\n"a": "μ 0.3"\n}\n' | cmp -s - "$r/ablations/cost/results.json" \
  || { cat "$r/ablations/cost/results.json"; fail "json did not unindent to one value per line"; }
printf '{"a": ' > "$r/hill/broken.json"
if $lean json "$r" > "$tmp/out" 2>&1; then fail "json accepted a broken file"; fi
grep -q "broken.json: not JSON" "$tmp/out" || { cat "$tmp/out"; fail "the error does not name the file"; }
rm "$r/hill/broken.json"

# idempotent
cp "$r/ablations/cost/report.md" "$tmp/before.md"
cp "$r/ablations/cost/results.json" "$tmp/before.json"
$lean dedup "$r" > /dev/null && $lean thin "$r/ablations/cost" > /dev/null && $lean json "$r" > /dev/null
cmp -s "$tmp/before.json" "$r/ablations/cost/results.json" || fail "a second json pass changed the file"
cmp -s "$tmp/before.md" "$r/ablations/cost/report.md" || fail "a second pass changed the report"
# bad input exits non-zero naming the problem
if $lean thin "$tmp/nowhere" > "$tmp/out" 2>&1; then fail "thin of a missing folder succeeded"; fi
grep -q "existing results folder" "$tmp/out" || { cat "$tmp/out"; fail "the error does not say what is wrong"; }
echo ok
