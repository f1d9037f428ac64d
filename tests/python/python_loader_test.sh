#!/usr/bin/env bash
# python/tcva_dataset.py on a collected tiny dataset, against what tcva train makes of it
# (tests/python/window_dump), under Debian's interpreter (where python3-h5py installs)
set -euo pipefail
tcva=$1; dump=$2; src=$3
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$tcva" collect "$src/tests/pipelines/data/tiny.yaml" --out "$out/data" --workers 1 > /dev/null 2>&1
"$dump" "$out/data/train" 4 3 > "$out/dump.json"
/usr/bin/python3 "$src/tests/python/tcva_dataset_test.py" "$src" "$out/data/train" "$out/dump.json" 3
