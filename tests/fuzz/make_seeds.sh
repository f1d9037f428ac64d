#!/usr/bin/env bash
# Makes what the fuzz targets start from, in OUT (the fuzz_seeds test writes
# build-asan/fuzz/start/): seeds/ (config_base.yaml, a world folder, a
# dataset folder and a checkpoint made from it by a Release tcva), corpus/<target>/ (every
# seed file as a starting input) and <target>.dict (the key names). Nothing of
# it is committed: the shard and maps are generated, the same bytes each time.
#   tests/fuzz/make_seeds.sh TCVA OUT
set -euo pipefail
tcva=${1:?usage: make_seeds.sh TCVA OUT}
out=${2:?usage: make_seeds.sh TCVA OUT}
src=$(cd "$(dirname "$0")" && pwd)
[ -x "$tcva" ] || { echo "make_seeds: no tcva at $tcva (scripts/setup.sh builds build/tcva)"; exit 2; }
mkdir -p "$out"
here=$(cd "$out" && pwd)
mkdir -p "$here/seeds"
cp "$src/seeds/config_base.yaml" "$here/seeds/"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$tcva" worldgen "$here/seeds/config_base.yaml" --out "$tmp/worlds" > /dev/null
"$tcva" collect "$here/seeds/config_base.yaml" --out "$tmp/data" > /dev/null
"$tcva" train "$here/seeds/config_base.yaml" --data "$tmp/data/train" --out "$tmp/model" > /dev/null 2>&1
rm -rf "$here/seeds/world" "$here/seeds/dataset" "$here/seeds/checkpoint"
mkdir -p "$here/seeds/world" "$here/seeds/dataset" "$here/seeds/checkpoint"
cp "$tmp/model/best/"{state.json,checksums.json,model.pt} "$here/seeds/checkpoint/"
cp "$tmp/worlds/train/"{world.yaml,heightmap.png,classes.png} "$here/seeds/world/"
cp "$tmp/data/train/"{manifest.json,shard_00000.json,shard_00000.h5} "$here/seeds/dataset/"
# corpora: every seed file as a starting input
c=$here/corpus
rm -rf "$c"
mkdir -p "$c/world_folder" "$c/shard" "$c/config" "$c/actions_csv" "$c/checkpoint"
k=0
for f in world.yaml heightmap.png classes.png; do
  { printf "\\x$(printf %02x $k)"; cat "$here/seeds/world/$f"; } > "$c/world_folder/$f"
  k=$((k + 1))
done
k=0
for f in manifest.json shard_00000.json shard_00000.h5; do
  { printf "\\x$(printf %02x $k)"; cat "$here/seeds/dataset/$f"; } > "$c/shard/$f"
  k=$((k + 1))
done
k=0
for f in state.json checksums.json model.pt; do
  { printf "\\x$(printf %02x $k)"; cat "$here/seeds/checkpoint/$f"; } > "$c/checkpoint/$f"
  k=$((k + 1))
done
printf 'include: base.yaml\nname: x\n' > "$c/config/include"
printf 'include: base.yaml\n--set collect.samples=16\n--set worlds.0.generate.seed=9\n' > "$c/config/overrides"
cp "$here/seeds/config_base.yaml" "$c/config/whole"
printf 't,steer,throttle,lock\n0,0,1,0\n0.1666667,-0.5,1,1\n0.3333333,0.25,0.5,0\n' > "$c/actions_csv/three_steps"
printf 't,steer,throttle,lock\n' > "$c/actions_csv/header_only"
echo "make_seeds: $(find "$here/seeds" "$c" -type f | wc -l) files"
# dictionaries: the config's key names (from `tcva config --explain`), the
# world file's and the CSV's
{
  echo '# every key name of the config, from `tcva config --explain` (tests/fuzz/make_seeds.sh)'
  "$tcva" config --explain | awk 'NF > 0 {print $1}' | tr '.' '\n' | sed 's/\[\]//g' | grep -E '^[a-z_]+$' | sort -u |
    sed 's/.*/"&:"/'
  printf '"include:"\n"--set "\n"- "\n"{"\n"}"\n"["\n"]"\n"~"\n"&a"\n"*a"\n"!!"\n'
} > "$here/config.dict"
{
  echo '# the world file'\''s keys (tests/fuzz/make_seeds.sh)'
  grep -oE '^ *[a-z_]+:' "$here/seeds/world/world.yaml" | tr -d ' ' | sort -u | sed 's/.*/"&"/'
  printf '"IHDR"\n"IDAT"\n"IEND"\n"\\x89PNG\\x0d\\x0a\\x1a\\x0a"\n'
} > "$here/world_folder.dict"
printf '# the actions CSV (tests/fuzz/make_seeds.sh)\n"t,steer,throttle,lock"\n","\n"\\x0a"\n"nan"\n"inf"\n"-1e308"\n"1e999"\n' > "$here/actions_csv.dict"
