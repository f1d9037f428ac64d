#!/usr/bin/env python3
"""A projection, not a measurement: the wall time of a run on a cluster of N
nodes like the machine that measured it, from the seconds of work per job in
its timing.json. Phases run one after the other (scripts/slurm_submit.sh
chains them with afterok); within a phase the jobs are put on the nodes
longest first (LPT), each node running one job at a time with the cores the
job had when it was measured; each phase boundary adds the scheduler's
latency. Jobs' times on a busy node, the shared filesystem and queueing
behind other users are not in it.

  cluster_projection.py TIMING_JSON [--nodes 1,2,6,18] [--latency S] [--markdown]

A timing.json of a serial run from before runs were cut into jobs has one
`collect` entry for all shards: give --collect-jobs K to spread it over K jobs.
"""
import argparse
import heapq
import json
import re

# the phase of a job, from its ID (pipelines/run/include/tcva/pipelines/run/jobs.h, kPhases)
PHASES = ["worlds", "collect", "dataset", "train", "evaluate", "drive", "drive_merge", "tune", "tuned_drive",
          "tuned_drive_merge", "report"]


def phase_of(job, ids):
    if job in ("provenance", "worldgen", "friction_worlds"):
        return "worlds"
    if re.fullmatch(r"collect_.+_\d+-\d+", job):
        return "collect"
    if job in ("collect", "collect_lock"):
        return "dataset"
    if job == "inspect" or job.startswith("train_"):
        return "train"
    if job.startswith("evaluate_") or job == "overlays":
        return "evaluate"
    if job.startswith("tune_"):
        return "tune"
    if job.startswith("drive_"):
        tuned = "_tuned" in job
        block = re.search(r"_ep\d+-\d+$", job) is not None
        merge = not block and any(i.startswith(job + "_ep") for i in ids)
        return ("tuned_drive" if tuned else "drive") + ("_merge" if merge else "")
    return "report"


def makespan(times, nodes):
    loads = [0.0] * nodes
    heapq.heapify(loads)
    for t in sorted(times, reverse=True):
        heapq.heappush(loads, heapq.heappop(loads) + t)
    return max(loads) if times else 0.0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("timing")
    ap.add_argument("--nodes", default="1,2,6,18")
    ap.add_argument("--latency", type=float, default=0.0, help="scheduler seconds per phase boundary")
    ap.add_argument("--collect-jobs", type=int, default=0)
    ap.add_argument("--markdown", action="store_true")
    a = ap.parse_args()
    timing = json.load(open(a.timing))
    if a.collect_jobs and not any(phase_of(j, timing) == "collect" for j in timing):
        t = timing.pop("collect")
        for k in range(a.collect_jobs):
            timing[f"collect_all_{k}-{k}"] = t / a.collect_jobs
        timing["collect"] = 0.0
    by_phase = {}
    for job, s in timing.items():
        by_phase.setdefault(phase_of(job, timing), []).append(s)
    rows = []
    for n in [int(x) for x in a.nodes.split(",")]:
        spans = {p: makespan(by_phase[p], n) for p in PHASES if p in by_phase}
        total = sum(spans.values()) + a.latency * max(0, len(spans) - 1)
        rows.append((n, total, spans))
    work = sum(timing.values())
    if a.markdown:
        print("| nodes | projected wall time [min] | of it: training phase | speed-up over 1 node |")
        print("|---:|---:|---:|---:|")
        for n, total, spans in rows:
            print(f"| {n} | {total / 60:.1f} | {spans.get('train', 0) / 60:.1f} | {rows[0][1] / total:.1f}× |")
        print(f"\nWork: {work / 60:.1f} min in {len(timing)} jobs; scheduler latency {a.latency:g} s per phase boundary.")
    else:
        print(json.dumps({"work_s": work, "jobs": len(timing), "latency_s": a.latency,
                          "projection": [{"nodes": n, "wall_s": round(t, 1), "phases": {k: round(v, 1) for k, v in s.items()}}
                                         for n, t, s in rows]}, indent=2))


if __name__ == "__main__":
    main()
