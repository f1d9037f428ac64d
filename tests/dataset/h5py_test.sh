#!/usr/bin/env bash
# a Python user opens a collected shard with h5py alone, using docs/read_episode.py
set -euo pipefail
tcva="$1"; source_dir="$2"; out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
"$tcva" collect "$source_dir/tests/pipelines/data/tiny.yaml" --out "$out" --workers 1 > /dev/null 2>&1
# Debian's interpreter, where python3-h5py installs (a pyenv python3 may come first on PATH)
/usr/bin/python3 "$source_dir/docs/read_episode.py" "$out/train/shard_00000.h5" | tee "$out/log"
grep -q "(.*, 72, 96, 3) (.*, 3) \['" "$out/log"
