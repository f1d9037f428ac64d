#!/usr/bin/env python3
"""Compares two run folders file by file: byte for byte, except what measures
wall-clock time rather than results.

  compare_runs.py [--only DIR ...] [--skip NAME ...] RUN_A RUN_B
    --only DIR: compare only these top-level folders; --skip NAME: leave out folders of this name wherever they are

Left out: the logs (run.log, logs/), the per-job seconds and timing.json, the
claims' traces; optimizer.pt, whose bytes name LibTorch's tensor addresses,
and checksums.json, which holds its SHA-256 (the weights, model.pt, are compared). Compared without their timing fields:
the CSV columns and JSON keys of TIMING (plan and tuning milliseconds, wall
seconds; a drive block's steps rows without their plan_ms), report.md without
its wall-time lines and its tables' "ms" columns. report.html is report.md
rendered, git.diff records the source tree when the run began, and stages/
holds bookkeeping (a stamp digests a checkpoint's state, which records its
epochs' wall seconds): of these, only the names are compared. Either
folder's own path is read as <RUN> in both, and a checkpoint's config_hash
(a digest of its data folders' paths) is left out. Exits 1 listing every
difference.
"""
import argparse
import csv
import io
import json
import re
import sys
from pathlib import Path

# wall-clock measurements, not results
TIMING = {"mean_plan_ms", "plan_ms", "ms_per_plan", "seconds"}
SKIP_NAMES = {"run.log", "timing.json", "optimizer.pt", "checksums.json"}
NAMES_ONLY = ("report.html", "git.diff")  # git.diff: the source tree when the run began
PATH_DIGESTS = {"config_hash"}  # a checkpoint's: digests the config with the data folders' paths
STEPS_PLAN_MS = 14  # the column of plan_ms in steps.csv (a block's steps_rows have no header)
SKIP_DIRS = {"logs", "slurm"}
SKIP_SUFFIXES = (".seconds", ".log", ".out")


def skipped(rel, skip=()):
    parts = rel.parts
    return (parts[0] in SKIP_DIRS or any(p in skip for p in parts[:-1]) or rel.name in SKIP_NAMES
            or rel.name.endswith(SKIP_SUFFIXES))


def without_timing_json(x):
    if isinstance(x, dict):
        out = {}
        for k, v in x.items():
            if k in TIMING or k in PATH_DIGESTS:
                continue
            if k == "steps_rows":
                v = "\n".join(",".join(f for i, f in enumerate(r.split(",")) if i != STEPS_PLAN_MS) for r in v.splitlines())
            elif k == "metrics" and isinstance(v, str):
                v = without_timing_csv(v)  # a checkpoint's state.json holds its metrics.csv
            out[k] = without_timing_json(v)
        return out
    if isinstance(x, list):
        return [without_timing_json(v) for v in x]
    return x


def without_timing_csv(text):
    reader = csv.DictReader(io.StringIO(text))
    if not reader.fieldnames:
        return text
    keep = [c for c in reader.fieldnames if c not in TIMING]
    return "\n".join([",".join(keep)] + [",".join(r[c] or "" for c in keep) for r in reader])


# report lines that carry measured times: the wall-time table, the machine line, ms per plan
REPORT_TIMING = re.compile(r"(seconds|minutes|\bms\b|ms/plan|wall time|\*\*total\*\*|cores|GiB|^\| (collect|train|evaluate|drive|tune|"
                           r"inspect|overlays|report|worldgen|provenance)[^|]*\| [0-9.]+ \| [0-9.]+ \|)", re.I)


def without_timing_report(text):
    out, drop = [], set()
    for line in text.splitlines():
        if line.startswith("|"):
            cells = line.split("|")
            if not drop and not set(line) <= set("|-: ") and any(" ms" in c or c.strip().startswith("ms") for c in cells):
                drop = {i for i, c in enumerate(cells) if " ms" in c or c.strip().startswith("ms")}  # a header with ms columns
            line = "|".join(c for i, c in enumerate(cells) if i not in drop)
        else:
            drop = set()
        if not REPORT_TIMING.search(line):
            out.append(line)
    return "\n".join(out)


def content(path, root):
    name = path.name
    # the run folder's own path, where a file names it (evaluations, plot scripts), is the same in both
    data = path.read_bytes().replace(str(root.resolve()).encode(), b"<RUN>")
    if name.endswith(".json"):
        try:
            return json.dumps(without_timing_json(json.loads(data)), sort_keys=True)
        except ValueError:
            return data
    if name.endswith(".csv"):
        return without_timing_csv(data.decode())
    if name in ("report.md", "headline.md"):
        return without_timing_report(data.decode())
    return data


def files(root, skip, only):
    return {p.relative_to(root) for p in root.rglob("*")
            if p.is_file() and not skipped(p.relative_to(root), skip) and (not only or p.relative_to(root).parts[0] in only)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--skip", action="append", default=[])
    ap.add_argument("--only", action="append", default=[])
    ap.add_argument("a", type=Path)
    ap.add_argument("b", type=Path)
    args = ap.parse_args()
    a, b = args.a, args.b
    fa, fb = (files(r, set(args.skip), set(args.only)) for r in (a, b))
    diffs = [f"only in {a}: {p}" for p in sorted(fa - fb)] + [f"only in {b}: {p}" for p in sorted(fb - fa)]
    same = 0
    for p in sorted(fa & fb):
        if p.parts[0] == "stages" or p.name in NAMES_ONLY:
            same += 1
        elif content(a / p, a) != content(b / p, b):
            diffs.append(f"differs: {p}")
        else:
            same += 1
    for d in diffs:
        print(d)
    print(f"compare_runs: {same} files the same, {len(diffs)} differences ({a} vs {b})")
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main())
