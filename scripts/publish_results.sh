#!/usr/bin/env bash
# Copies what a run folder's report shows into a folder for the repository
# (docs/results/<experiment>/): the report, its figures and overlays, the
# per-epoch metrics, results.json, timing and provenance. Never datasets,
# shards or checkpoints.
#   scripts/publish_results.sh runs/toy_swap docs/results/toy_swap
set -euo pipefail
run=${1:?usage: publish_results.sh RUN_DIR DEST}
dest=${2:?usage: publish_results.sh RUN_DIR DEST}
[ -s "$run/report.md" ] || { echo "publish_results: $run has no report.md (tcva run or tcva report first)"; exit 2; }
mkdir -p "$dest"
dest=$(cd "$dest" && pwd)
cd "$run"
# the report and every file it links, then the numbers behind it
{
  echo report.md; echo report.html
  grep -o '](\([^)]*\))' report.md | sed 's/^](//; s/)$//'
  for f in results.json headline.md timing.json config.yaml provenance.yaml; do [ -e "$f" ] && echo "$f"; done
  ls plots/*.gp 2>/dev/null || true
  ls data/*/inspect.json models/*/metrics.csv models/*/*/evaluation.json 2>/dev/null || true
  ls drive/*/*/summary.json drive/*/*/episodes.csv tune/*/trace.csv tune/*/tune.json tune/*/best.yaml 2>/dev/null || true
} | sort -u | while read -r f; do
  case "$f" in *.h5|*/checkpoints/*|*/best/*) continue ;; esac
  [ -e "$f" ] || { echo "publish_results: the report links $f, which does not exist"; exit 1; }
  mkdir -p "$dest/$(dirname "$f")"
  cp "$f" "$dest/$f"
done
echo "publish_results: $(find "$dest" -type f | wc -l) files, $(du -sh "$dest" | cut -f1) in $dest"
