#!/usr/bin/env bash
# Copies what a run folder's report shows into a folder for the repository
# (docs/results/<experiment>/): the report, its figures and overlays, the
# per-epoch metrics, results.json, timing and provenance, with every PNG
# quantised to a palette (pngquant: a third of the bytes). Never datasets,
# shards, checkpoints or report.html (its images are the PNGs, embedded again;
# `tcva report` rebuilds it). A figure another committed folder already has
# is linked there instead of copied again (scripts/lean_results.py dedup),
# and the JSON is unindented (lean_results.py json: a value per line);
# --thin keeps only the figures in plots/ (an ablation whose page shows its
# tables and sweeps). Ends with the results budget check.
#   scripts/publish_results.sh runs/toy_swap docs/results/toy_swap [--thin]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
command -v pngquant > /dev/null || { echo "publish_results: no pngquant (Debian package pngquant; scripts/setup.sh --tests installs it)"; exit 2; }
run=${1:?usage: publish_results.sh RUN_DIR DEST}
dest=${2:?usage: publish_results.sh RUN_DIR DEST [--thin]}
thin=${3:-}
[ -z "$thin" ] || [ "$thin" = --thin ] || { echo "publish_results: unknown option $thin (only --thin)"; exit 2; }
[ -s "$run/report.md" ] || { echo "publish_results: $run has no report.md (tcva run or tcva report first)"; exit 2; }
mkdir -p "$dest"
dest=$(cd "$dest" && pwd)
copied=$(mktemp)
trap 'rm -f "$copied"' EXIT
rm -f "$dest/report.html"
cd "$run"
# the report and every file it links, then the numbers behind it
{
  echo report.md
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
  echo "$dest/$f" >> "$copied"
done
# a palette of up to 256 colours, kept only where it reaches quality 60-90 (else the PNG stays as it was)
# (pngquant exits 98 or 99 when it keeps the original); only the PNGs copied now, never twice. The maps of
# the episodes (paths.png: the class colours, a few path colours, markers) take 32 colours whatever the
# quality score says: no visible change, half the bytes of 256
grep '\.png$' "$copied" | while read -r png; do
  rc=0
  case "$(basename "$png")" in
    paths.png) palette=(32) ;;
    *) palette=(--quality=60-90) ;;
  esac
  pngquant "${palette[@]}" --speed 3 --strip -f --ext .png "$png" || rc=$?
  case "$rc" in 0|98|99) ;; *) echo "publish_results: pngquant failed on $png ($rc)"; exit 1 ;; esac
done
[ -z "$thin" ] || /usr/bin/python3 "$here/lean_results.py" thin "$dest"
/usr/bin/python3 "$here/lean_results.py" dedup "$here/../docs/results"
/usr/bin/python3 "$here/lean_results.py" json "$dest"
echo "publish_results: $(find "$dest" -type f | wc -l) files, $(du -sh "$dest" | cut -f1) in $dest"
"$here/check_results_budget.sh"
