"""python/tcva_dataset.py against the C++ side (CTest python_loader, under Debian's /usr/bin/python3):
the sample count, the first window byte for byte, the train/validation split of a seed, and the
refusal of a damaged shard.
    tcva_dataset_test.py SOURCE_DIR DATASET_DIR DUMP_JSON SEED"""
import json
import os
import shutil
import sys
import tempfile

source, folder, dump_file, seed = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
sys.path.insert(0, os.path.join(source, "python"))
import numpy as np  # noqa: E402
import tcva_dataset  # noqa: E402

with open(dump_file) as f:
    cpp = json.load(f)
horizon = len(bytes.fromhex(cpp["mask"])) // 4
events = ["terrain", "collision", "delta_position"]
failures = []


def check(what, ok):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


ds = tcva_dataset.open_dataset(folder)
check(f"the manifest's sample count is tcva's ({ds.samples} = {cpp['samples']})", ds.samples == cpp["samples"])
episodes = list(ds.episodes())
check("episodes add up to the samples", sum(len(e["speed"]) for e in episodes) == cpp["samples"])
windows = tcva_dataset.WindowDataset(ds, horizon, events)
check(f"one window per sample ({len(windows)})", len(windows) == cpp["samples"])
image, actions, mask, labels = windows[0]
check("the first window's image, byte for byte", image.numpy().tobytes().hex() == cpp["image"])
check("its actions, byte for byte", actions.numpy().astype(np.float32).tobytes().hex() == cpp["actions"])
check("its mask, byte for byte", mask.numpy().astype(np.float32).tobytes().hex() == cpp["mask"])
for e in events:
    check(f"its {e} labels, byte for byte", labels[e].numpy().astype(np.float32).tobytes().hex() == cpp["labels"][e])
train, validation = tcva_dataset.split(cpp["samples"], seed)
check(f"the train split of seed {seed} ({len(train)} samples)", train == cpp["train"])
check(f"the validation split ({len(validation)} samples)", validation == cpp["validation"])
check("WindowDataset's validation subset is that split",
      tcva_dataset.WindowDataset(ds, horizon, events, subset="validation", seed=seed).index == cpp["validation"])

# a truncated shard is refused, naming it
with tempfile.TemporaryDirectory() as tmp:
    bad = os.path.join(tmp, "data")
    shutil.copytree(folder, bad)
    shard = os.path.join(bad, ds.manifest["shards"][0]["file"])
    with open(shard, "r+b") as f:
        f.truncate(os.path.getsize(shard) // 2)
    try:
        tcva_dataset.open_dataset(bad)
        check("a truncated shard is refused", False)
    except tcva_dataset.DatasetError as e:
        check("a truncated shard is refused, naming it", shard in str(e) and "truncated" in str(e))
sys.exit(1 if failures else 0)
