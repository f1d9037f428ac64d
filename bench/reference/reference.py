#!/usr/bin/python3
"""The PyTorch reference for `tcva bench train` and `tcva bench plan`.

The same network as learn/src/model.cpp (trajectory attention with its
defaults: no image routes into the LSTMs, footprint-capped sigma, cell-integrated
Gaussian masks with a cutoff, sky cells never attended, conv3 features at stride
8), written the way a PyTorch user would: torch ops, torch.nn.LSTM, torch.optim.Adam.
It is the yardstick of issue 24's ratios, so it is tuned as tcva is: the same
OpenMP OpenBLAS, 2 threads, and the same malloc thresholds (set by the caller
through MALLOC_MMAP_THRESHOLD_ / MALLOC_TRIM_THRESHOLD_, scripts/bench_speed.sh).

  reference.py train --data DIR [--batch 32 --steps 30 --blocks 5]
  reference.py plan  --data DIR [--samples 2048 --iterations 2 --hidden 64]

DIR is a collected world folder (its shards give the images and the camera).
Prints one JSON object with the median, as tcva bench does.
"""
import argparse
import glob
import json
import math
import os
import time

import h5py
import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

HORIZON = 12
GROUND_Z = -0.19
FOOTPRINT = 0.45
CUTOFF = 0.005
STRIDE = 8


def load(data_dir, limit):
    """images [n, h, w, 3] uint8, actions [n, 3], terrain [n], episode starts, camera K and T"""
    shards = sorted(glob.glob(os.path.join(data_dir, "shard_*.h5")))
    if not shards:
        raise SystemExit(f"reference: no shard_*.h5 in {data_dir}")
    images, actions, terrain, pose, episode = [], [], [], [], []
    for s in shards:
        with h5py.File(s, "r") as f:
            K = np.array(f.attrs["camera_K"], dtype=np.float64).reshape(3, 3)
            T = np.array(f.attrs["camera_T_robot_camera"], dtype=np.float64).reshape(4, 4)
            for name in sorted(k for k in f.keys() if k.startswith("episode_")):
                g = f[name]
                images.append(g["image"][...])
                actions.append(g["action"][...])
                terrain.append(g["terrain"][...])
                pose.append(g["pose"][...])
                episode.append(np.full(len(g["action"]), len(episode)))
        if sum(len(a) for a in actions) >= limit:
            break
    return (np.concatenate(images)[:limit], np.concatenate(actions)[:limit], np.concatenate(terrain)[:limit],
            np.concatenate(pose)[:limit], np.concatenate(episode)[:limit], K, T)


class Camera:
    def __init__(self, K, T, h, w):
        self.K = torch.tensor(K, dtype=torch.float32)
        R, t = T[:3, :3], T[:3, 3]
        self.R_cr = torch.tensor(R.T, dtype=torch.float32)
        self.t_cr = torch.tensor(-R.T @ t, dtype=torch.float32)
        self.gh, self.gw = (h + STRIDE - 1) // STRIDE, (w + STRIDE - 1) // STRIDE
        # a feature cell is attendable when no pixel of its receptive field looks above the horizon
        v, u = np.mgrid[0:h, 0:w]
        ry, rx = (v + 0.5 - K[1, 2]) / K[1, 1], (u + 0.5 - K[0, 2]) / K[0, 0]
        above = (T[2, 0] * rx + T[2, 1] * ry + T[2, 2]) >= 0
        ok = np.zeros((self.gh, self.gw), dtype=np.float32)
        for i in range(self.gh):
            for j in range(self.gw):
                block = above[max(0, STRIDE * i - STRIDE):STRIDE * i + STRIDE + 1, max(0, STRIDE * j - STRIDE):STRIDE * j + STRIDE + 1]
                ok[i, j] = 1.0 if block.mean() <= 0 else 0.0
        self.attendable = torch.tensor(ok.reshape(-1))


class Model(nn.Module):
    def __init__(self, camera, hidden, classes):
        super().__init__()
        self.cam = camera
        self.conv1 = nn.Conv2d(3, 32, 5, 2, 2)
        self.conv2 = nn.Conv2d(32, 64, 3, 2, 1)
        self.conv3 = nn.Conv2d(64, 64, 3, 2, 1)
        self.conv4 = nn.Conv2d(64, 128, 3, 2, 1)
        self.embed = nn.Linear(128, 128)
        self.action1 = nn.Linear(3, 16)
        self.action2 = nn.Linear(16, 16)
        self.lower = nn.LSTM(16, hidden, batch_first=True)
        self.attention_head = nn.Linear(hidden, 3)
        self.upper = nn.LSTM(64 + 16, hidden, batch_first=True)
        self.heads = nn.ModuleList([nn.Linear(hidden, c) for c in classes])

    bf16 = False  # tcva's train.precision bf16: the encoder's convolutions autocast to bfloat16, channels-last

    def encode(self, images):
        x = images.permute(0, 3, 1, 2).float().div(255.0).sub(0.5)
        with torch.autocast("cpu", dtype=torch.bfloat16, enabled=self.bf16):
            if self.bf16:
                x = x.contiguous(memory_format=torch.channels_last)
            x = F.relu(self.conv2(F.relu(self.conv1(x))))
            f = F.relu(self.conv3(x))
            e = F.relu(self.conv4(f)).mean((2, 3))
            e = F.relu(self.embed(e))
        return f.flatten(2).transpose(1, 2).contiguous().float(), e.float()

    def masks(self, o):
        cam = self.cam
        xy, predicted = o[..., :2], o[..., 2]
        # sigma: the predicted one, capped at the footprint's size on the grid at the point's depth
        r = cam.R_cr[2]
        depth = (xy[..., 0] * r[0] + xy[..., 1] * r[1] + (r[2] * GROUND_Z + cam.t_cr[2])).clamp_min(0.05)
        footprint = 2 * torch.log(FOOTPRINT * cam.K[0, 0] / (depth * STRIDE))
        log_sigma2 = torch.minimum(predicted, footprint).clamp_min(2 * math.log(0.05))
        p = torch.cat([xy, torch.full_like(xy[..., :1], GROUND_Z)], -1)
        pc = p @ cam.R_cr.T + cam.t_cr
        uv = pc[..., :2] / pc[..., 2:3].clamp_min(0.05) * torch.stack([cam.K[0, 0], cam.K[1, 1]]) + torch.stack([cam.K[0, 2], cam.K[1, 2]])
        grid = (uv - 0.5) / STRIDE
        inv = torch.exp(-0.5 * log_sigma2).unsqueeze(-1) * math.sqrt(0.5)

        def factor(centre, cells):
            d = torch.arange(cells, dtype=o.dtype) - centre
            return 0.5 * (torch.erf((d + 0.5) * inv) - torch.erf((d - 0.5) * inv))

        m = (factor(grid[..., 1:2], cam.gh).unsqueeze(-1) * factor(grid[..., 0:1], cam.gw).unsqueeze(-2)).flatten(-2)
        m = m * (m >= CUTOFF).to(m.dtype)
        return xy, m * cam.attendable

    def forward(self, images, actions, per=1):
        features, _ = self.encode(images)
        a = self.action2(F.relu(self.action1(actions)))
        lower, _ = self.lower(a)
        xy, m = self.masks(self.attention_head(lower))
        B, N, H = features.size(0), actions.size(0), actions.size(1)
        attended = torch.matmul(m.view(B, per * H, -1), features).view(N, H, -1)
        hs, _ = self.upper(torch.cat([attended, a], -1))
        return xy, [head(hs) for head in self.heads]


def median(v):
    v = sorted(v)
    n = len(v)
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


def bench_train(args):
    images, actions, terrain, pose, episode, K, T = load(args.data, args.samples)
    n, h, w = images.shape[:3]
    classes = int(terrain.max()) + 1
    # each sample: the next H actions, terrains and positions of its episode, padded with a mask
    idx = np.arange(n)[:, None] + np.arange(HORIZON)[None, :]
    valid = (idx < n) & (episode[np.minimum(idx, n - 1)] == episode[:, None])
    idx = np.minimum(idx, n - 1)
    all_actions = torch.tensor(actions[idx] * valid[..., None], dtype=torch.float32)
    all_labels = torch.tensor(terrain[idx] * valid, dtype=torch.int64)
    all_mask = torch.tensor(valid, dtype=torch.float32)
    # positions in the start pose's frame
    yaw = pose[:, 5]
    d = pose[idx, :2] - pose[:, None, :2]
    c, s = np.cos(yaw)[:, None], np.sin(yaw)[:, None]
    all_pos = torch.tensor(np.stack([c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1]], -1), dtype=torch.float32)
    all_images = torch.from_numpy(images)

    torch.manual_seed(1)
    model = Model(Camera(K, T, h, w), args.hidden, [classes])
    model.bf16 = args.precision == "bf16"
    opt = torch.optim.Adam(model.parameters(), lr=1e-3, weight_decay=1e-4)
    order = torch.randperm(n, generator=torch.Generator().manual_seed(7))
    cursor = [0]

    def step():
        b = order[torch.arange(cursor[0], cursor[0] + args.batch) % n]
        cursor[0] += args.batch
        imgs, acts, labels, mask, pos = all_images[b], all_actions[b], all_labels[b], all_mask[b], all_pos[b]
        xy, (logits,) = model(imgs, acts)
        ce = F.cross_entropy(logits.flatten(0, 1), labels.flatten(), reduction="none").view_as(mask)
        loss = (ce * mask).sum() / args.batch + ((xy - pos).pow(2).sum(-1) * mask).sum() / args.batch
        opt.zero_grad()
        loss.backward()
        opt.step()

    for _ in range(5):
        step()
    rates = []
    for _ in range(args.blocks):
        t0 = time.perf_counter()
        for _ in range(args.steps):
            step()
        rates.append(args.steps * args.batch / (time.perf_counter() - t0))
    return {"samples_per_s": median(rates), "per_block": sorted(rates), "batch": args.batch, "hidden": args.hidden,
            "threads": torch.get_num_threads(), "precision": args.precision, "dataset_samples": n, "statistic": f"median over {args.blocks} blocks"}


def bench_plan(args):
    images, *_, K, T = load(args.data, 1)
    h, w = images.shape[1:3]
    torch.manual_seed(1)
    model = Model(Camera(K, T, h, w), args.hidden, [3, 2]).eval()
    g = torch.Generator().manual_seed(7)
    image = torch.randint(0, 256, (1, h, w, 3), dtype=torch.uint8, generator=g)
    N, H, elite = args.samples, HORIZON, max(1, round(0.05 * args.samples))

    def plan():
        t0 = time.perf_counter()
        with torch.inference_mode():
            features, _ = model.encode(image)
            mean, std = torch.zeros(H), torch.full((H,), 0.5)
            for _ in range(args.iterations):
                steer = (mean + std * torch.randn(N, H, generator=g)).clamp(-1, 1)
                actions = torch.stack([steer, torch.ones_like(steer), torch.zeros_like(steer)], -1)
                a = model.action2(F.relu(model.action1(actions)))
                lower, _ = model.lower(a)
                _, m = model.masks(model.attention_head(lower))
                hs, _ = model.upper(torch.cat([torch.matmul(m, features[0]), a], -1))
                turbulence, collision = (torch.softmax(head(hs), -1) for head in model.heads)
                # eq. 11: -sum_i (1 - c_i) E[class_i] + c_i K
                cls = (turbulence * torch.arange(3.0)).sum(-1)
                c = collision[..., 1]
                reward = (-((1 - c) * cls + c * 3)).sum(-1)
                top = steer[reward.topk(elite).indices]
                mean, std = top.mean(0), top.std(0).clamp_min(0.02)
        return 1000 * (time.perf_counter() - t0)

    for _ in range(3):
        plan()
    ms = [plan() for _ in range(args.repeats)]
    return {"ms_per_plan": median(ms), "ms_per_plan_min": min(ms), "ms_per_plan_max": max(ms), "hidden": args.hidden,
            "samples": N, "horizon": H, "iterations": args.iterations, "threads": torch.get_num_threads(),
            "repeats": args.repeats, "statistic": "median"}


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("target", choices=["train", "plan"])
    p.add_argument("--data", required=True, help="a collected world folder (shard_*.h5)")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--batch", type=int, default=32)
    p.add_argument("--steps", type=int, default=30, help="train: steps per timed block")
    p.add_argument("--blocks", type=int, default=5, help="train: timed blocks")
    p.add_argument("--samples", type=int, default=None, help="train: samples loaded (default 6000); plan: CEM rollouts (2048)")
    p.add_argument("--hidden", type=int, default=64)
    p.add_argument("--precision", choices=["fp32", "bf16"], default="fp32", help="train: the encoder's convolutions")
    p.add_argument("--iterations", type=int, default=2)
    p.add_argument("--repeats", type=int, default=20)
    args = p.parse_args()
    torch.set_num_threads(args.threads)
    if args.samples is None:
        args.samples = 6000 if args.target == "train" else 2048
    print(json.dumps(bench_train(args) if args.target == "train" else bench_plan(args)))


if __name__ == "__main__":
    main()
