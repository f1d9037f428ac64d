#!/usr/bin/env bash
# Issue 24's accuracy check of train.precision, on DEVELOPMENT worlds only:
# toy_short's generator with trail seed 31 and sections rough, smooth (the
# short pair of scripts/path_reading_design.sh; configs/toy_short.yaml reports
# seed 8), trajectory attention, 3 seeds, once in fp32 and once in bf16. The
# bf16 run's report pairs its seeds with the fp32 run's (experiment.compare_with).
#   scripts/precision_check.sh [RUNS_DIR]      (resumable: tcva run; TCVA=path picks the binary)
set -euo pipefail
set -f  # no globbing: the --set values hold brackets
cd "$(dirname "$0")/.."
runs=${1:-runs}
tcva=${TCVA:-build/tcva}
dev=(--set worlds.0.generate.seed=31 --set worlds.0.generate.trail.sections=[rough,smooth]
     --set experiment.models=[trajectory_attention] --set experiment.seeds=[1,2,3] --set experiment.overlays=0)
"$tcva" run configs/toy_short.yaml --runs "$runs" "${dev[@]}" --set name=dev_precision_fp32 --set train.precision=fp32
"$tcva" run configs/toy_short.yaml --runs "$runs" "${dev[@]}" --set name=dev_precision_bf16 --set train.precision=bf16 \
  --set experiment.compare_with=dev_precision_fp32
for p in fp32 bf16; do echo "$p: $runs/dev_precision_$p/report.md"; done
