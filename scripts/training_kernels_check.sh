#!/usr/bin/env bash
# Issue 24's accuracy check of a training speed-up, on DEVELOPMENT worlds only
# (the pair of scripts/precision_check.sh: toy_short's generator with trail
# seed 31, sections rough, smooth, and its swapped twin): trajectory attention,
# 6 seeds, trained by two builds of tcva on the same collected samples; the
# second run's report pairs its seeds with the first's (experiment.compare_with).
#   scripts/training_kernels_check.sh BEFORE_TCVA AFTER_TCVA [RUNS_DIR]   (resumable: tcva run)
set -euo pipefail
set -f  # no globbing: the --set values hold brackets
cd "$(dirname "$0")/.."
if [ $# -lt 2 ]; then echo "usage: scripts/training_kernels_check.sh BEFORE_TCVA AFTER_TCVA [RUNS_DIR]" >&2; exit 2; fi
before=$1 after=$2 runs=${3:-runs}
dev=(--set worlds.0.generate.seed=31 --set worlds.0.generate.trail.sections=[rough,smooth]
     --set experiment.models=[trajectory_attention] --set experiment.seeds=[1,2,3,4,5,6] --set experiment.overlays=0)
"$before" run configs/toy_short.yaml --runs "$runs" "${dev[@]}" --set name=dev_kernels_before
"$after" run configs/toy_short.yaml --runs "$runs" "${dev[@]}" --set name=dev_kernels_after --set experiment.compare_with=dev_kernels_before
echo "paired: $runs/dev_kernels_after/report.md (Matched comparison)"
