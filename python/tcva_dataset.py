"""Read tcva datasets from Python.

A dataset folder is what `tcva collect` writes for one world: manifest.json and
HDF5 shards (docs/dataset.md). This module opens one, checks every shard's size
and SHA-256 against the manifest, iterates its episodes, and gives a PyTorch
Dataset of the windows `tcva train` learns from: the image before step t, the
actions of steps t .. t+H-1, and each event's label after those steps, with
the same order of samples and the same train/validation split as `tcva train`.

It needs Debian's python3-h5py and python3-numpy (python3-torch for
WindowDataset), which install for Debian's interpreter: run it with
/usr/bin/python3 (a pyenv or conda python3 first on PATH does not see them).

    import sys; sys.path.insert(0, "python")
    import tcva_dataset
    ds = tcva_dataset.open_dataset("runs/quickstart/data/train")
    for episode in ds.episodes():
        print(episode["image"].shape, episode["end_reason"])
    windows = tcva_dataset.WindowDataset(ds, horizon=12, events=["terrain"], subset="train", seed=1)
    image, actions, mask, labels = windows[0]

Past an episode's end, `tcva train` fills a window's actions with random
ones (BADGR's padding, from its own seeded generator); here they are zeros.
Either way `mask` is 0 there and the labels hold the last step's.
"""
import hashlib
import json
import os

import h5py
import numpy as np

FORMAT_VERSION = 1
# per-step arrays and the events tcva train can predict from them (learn/src/samples.cpp)
DISCRETE_EVENTS = ("terrain", "turbulence_class", "collision", "stuck", "slip")
CONTINUOUS_EVENTS = ("turbulence", "traction_deficit", "delta_position")
CRASH_ENDS = ("collision", "out_of_bounds")  # dataset/episode_end.h is_crash()


class DatasetError(Exception):
    """a dataset folder that cannot be read as one: the message names the file"""


def _sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


class Dataset:
    """one world's dataset folder, checked against its manifest on opening"""

    def __init__(self, folder, verify=True):
        self.folder = folder
        path = os.path.join(folder, "manifest.json")
        if not os.path.isfile(path):
            raise DatasetError(f"{path}: missing: not a dataset folder (tcva collect writes one per world)")
        try:
            with open(path) as f:
                self.manifest = json.load(f)
            shards = self.manifest["shards"]
            version = self.manifest["format_version"]
        except (ValueError, KeyError) as e:
            raise DatasetError(f"{path}: unreadable: {e}") from e
        if version != FORMAT_VERSION:
            raise DatasetError(f"{path}: format_version {version} is not {FORMAT_VERSION}")
        if len(shards) < self.manifest.get("expected_shards", 0):
            raise DatasetError(f"{path}: incomplete: {len(shards)} of {self.manifest['expected_shards']} shards "
                               "(run `tcva collect` again to complete it)")
        self.shards = []
        for rec in shards:
            shard = os.path.join(folder, rec["file"])
            if not os.path.isfile(shard):
                raise DatasetError(f"{shard}: missing (listed in manifest.json)")
            size = os.path.getsize(shard)
            if size != rec["bytes"]:
                raise DatasetError(f"{shard}: is {size} bytes, manifest.json says {rec['bytes']} (truncated or replaced)")
            if verify and _sha256(shard) != rec["sha256"]:
                raise DatasetError(f"{shard}: SHA-256 does not match manifest.json")
            self.shards.append((shard, rec["episodes"]))
        if not self.shards:
            raise DatasetError(f"{path}: no shards")
        with h5py.File(self.shards[0][0], "r") as f:
            self.attributes = {k: f.attrs[k] for k in f.attrs}
        self.class_names = [_text(c) for c in self.attributes["class_names"]]
        self.samples = sum(int(r["samples"]) for r in shards)

    def episodes(self):
        """every episode in tcva's order (shard by shard, episode_00000 first): a dict of
        numpy arrays (image uint8 [T, H, W, 3], action float32 [T, 3], pose, terrain, ...)
        and its attributes (end_reason, index, start_pose)"""
        for shard, count in self.shards:
            with h5py.File(shard, "r") as f:
                for e in range(count):
                    name = f"episode_{e:05d}"
                    if name not in f:
                        raise DatasetError(f"{shard}: missing group {name}")
                    g = f[name]
                    episode = {k: g[k][:] for k in g.keys()}
                    episode.update({"end_reason": _text(g.attrs["end_reason"]), "index": int(g.attrs["index"]),
                                    "start_pose": g.attrs["start_pose"][:], "shard": shard, "name": name})
                    yield episode

    def event_classes(self, event):
        """classes of a discrete event (0 for a continuous one), as tcva train counts them"""
        if event == "terrain":
            return len(self.class_names)
        if event == "turbulence_class":
            return len(self.attributes["turbulence_bins"]) + 1
        if event in ("collision", "stuck", "slip"):
            return 2
        if event in CONTINUOUS_EVENTS:
            return 0
        raise DatasetError(f"model.events: unknown event '{event}'")


def open_dataset(folder, verify=True):
    """a dataset folder, every shard's size (and with verify its SHA-256) checked against manifest.json"""
    return Dataset(folder, verify)


def _label(episode, event, k, t):
    if event == "collision":
        # leaving the world is a crash too, on the step that left it
        return np.float32(1.0 if episode["collision"][k] or episode["out_of_bounds"][k] else 0.0)
    if event == "traction_deficit" and event not in episode:
        raise DatasetError(f"{episode['shard']}:{episode['name']}: no 'traction_deficit' (collected before tcva recorded it; "
                           "collect again)")
    if event in DISCRETE_EVENTS or event in ("turbulence", "traction_deficit"):
        return np.float32(episode[event][k])
    # delta_position: the change of position during step k, in the robot frame at t
    yaw = float(episode["pose"][t, 5])
    c, s = np.cos(yaw), np.sin(yaw)
    dx = float(episode["pose_after"][k, 0]) - float(episode["pose"][k, 0])
    dy = float(episode["pose_after"][k, 1]) - float(episode["pose"][k, 1])
    return np.array([c * dx + s * dy, -s * dx + c * dy], dtype=np.float32)


def windows(dataset, horizon, events=("terrain",)):
    """every sample of the dataset in tcva train's order: (image uint8 [H, W, 3],
    actions float32 [horizon, 3], mask float32 [horizon], labels {event: float32 [horizon] or [horizon, 2]})"""
    for episode in dataset.episodes():
        T = len(episode["speed"])
        crashed = episode["end_reason"] in CRASH_ENDS
        for t in range(T):
            actions = np.zeros((horizon, 3), dtype=np.float32)
            mask = np.zeros(horizon, dtype=np.float32)
            labels = {e: [] for e in events}
            for i in range(horizon):
                k = t + i
                real = k < T
                kk = k if real else T - 1
                if real:
                    actions[i] = episode["action"][k]
                    mask[i] = 1.0
                for e in events:
                    v = _label(episode, e, kk, t)
                    # after a crash the collision label stays 1 to the end of the horizon
                    if not real and e == "collision":
                        v = np.float32(1.0 if crashed else 0.0)
                    labels[e].append(v)
            yield episode["image"][t], actions, mask, {e: np.array(v, dtype=np.float32) for e, v in labels.items()}


# tcva's random numbers (base/rng.h): splitmix64 seeding, xoshiro256**
_MASK = (1 << 64) - 1


def _mix64(x):
    x = (x + 0x9E3779B97F4A7C15) & _MASK
    x = ((x ^ (x >> 30)) * 0xBF58476D1CE4E5B9) & _MASK
    x = ((x ^ (x >> 27)) * 0x94D049BB133111EB) & _MASK
    return x ^ (x >> 31)


def _derive_seed(seed, stream):
    return _mix64(seed ^ _mix64((stream + 0x632BE59BD9B4E019) & _MASK))


class _Rng:
    def __init__(self, seed):
        self.s = []
        x = seed
        for _ in range(4):
            x = (x + 0x9E3779B97F4A7C15) & _MASK
            self.s.append(_mix64(x))

    def next(self):
        s = self.s
        rotl = lambda v, k: ((v << k) | (v >> (64 - k))) & _MASK
        result = (rotl((s[1] * 5) & _MASK, 7) * 9) & _MASK
        t = (s[1] << 17) & _MASK
        s[2] ^= s[0]
        s[3] ^= s[1]
        s[1] ^= s[2]
        s[0] ^= s[3]
        s[2] ^= t
        s[3] = rotl(s[3], 45)
        return result

    def below(self, n):
        return 0 if n == 0 else self.next() % n


def _lround(x):
    return int(np.floor(x + 0.5)) if x >= 0 else -int(np.floor(-x + 0.5))


def split(n, seed, validation_fraction=0.2, fraction=1.0):
    """(train, validation) sample indices as tcva train splits n samples (train.seed,
    train.validation_fraction, train.fraction; learn/src/trainer.cpp)"""
    order = list(range(n))
    rng = _Rng(_derive_seed(seed, 0x5E11))
    for k in range(n, 1, -1):
        j = rng.below(k)
        order[k - 1], order[j] = order[j], order[k - 1]
    nv = _lround(validation_fraction * n)
    validation, train = order[:nv], order[nv:]
    return train[:max(1, _lround(fraction * len(train)))], validation


try:
    import torch
    from torch.utils.data import Dataset as _TorchDataset
except ImportError:  # the loader works without PyTorch; WindowDataset needs it
    torch = None
    _TorchDataset = object


class WindowDataset(_TorchDataset):
    """a PyTorch Dataset of a dataset's windows at horizon H: (image uint8 tensor [H, W, 3],
    actions float32 [horizon, 3], mask float32 [horizon], labels {event: tensor}); subset
    'all', 'train' or 'validation' as tcva train splits them for a seed"""

    def __init__(self, dataset, horizon, events=("terrain",), subset="all", seed=1, validation_fraction=0.2, fraction=1.0):
        if torch is None:
            raise DatasetError("WindowDataset needs PyTorch (Debian: apt-get install python3-torch)")
        self.items = list(windows(dataset, horizon, events))
        if subset == "all":
            self.index = list(range(len(self.items)))
        else:
            train, validation = split(len(self.items), seed, validation_fraction, fraction)
            self.index = {"train": train, "validation": validation}[subset]

    def __len__(self):
        return len(self.index)

    def __getitem__(self, k):
        image, actions, mask, labels = self.items[self.index[k]]
        return (torch.from_numpy(np.ascontiguousarray(image)), torch.from_numpy(actions), torch.from_numpy(mask),
                {e: torch.from_numpy(v) for e, v in labels.items()})
