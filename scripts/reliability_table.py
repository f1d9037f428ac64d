#!/usr/bin/env python3
"""The reliability tables of docs/reliability.md, from the fault suite's last results.json.

  scripts/reliability_table.py [RESULTS_DIR] [--readme]

RESULTS_DIR defaults to docs/results/reliability/, which holds the committed
copies of the last runs: faults.json (build/test-runs/faults/results.json,
written by `ctest -L faults`) and fuzz/<target>.json (build-asan/fuzz/, written
by the fuzz tests of scripts/sanitize.sh). First the fuzzed inputs: each
target's executions, corpus and findings; then the faults.
One row per command and fault: the cases tried, how the command ended, how
long it took to stop (median), whether every resumed result equalled the
uninterrupted run's, and the temporaries (`.tmp` files and folders, never
read as results) the fault left and those still there after the resume.
--readme also writes it into docs/reliability.md between its reliability markers.
"""
import json
import re
import statistics
import sys
from collections import OrderedDict
from pathlib import Path

INPUTS = {
    "config": "YAML config (includes, `--set`)",
    "world_folder": "world folder (world.yaml, PNG maps)",
    "shard": "dataset folder (manifest, sidecar, HDF5 shard)",
    "actions_csv": "actions CSV of `tcva sim`",
    "checkpoint": "checkpoint folder (state.json, checksums.json, model.pt)",
}

FAULTS = {
    "sigint": "Ctrl-C (SIGINT to the group)",
    "sigterm": "SIGTERM to the process",
    "sigint_twice": "Ctrl-C twice",
    "sigkill": "SIGKILL",
    "disk_full": "disk full (writes fail with ENOSPC)",
}


def exits(cases):
    counts = OrderedDict()
    for c in cases:
        key = "finished first" if c["exit"] == 0 else f"exit {c['exit']}"
        counts[key] = counts.get(key, 0) + 1
    return ", ".join(f"{n}× {k}" for k, n in counts.items())


def fuzz_table(runs):
    lines = ["| input | fuzz target | executions | seconds | corpus (seeds → now) | regression inputs | findings |",
             "|---|---|---:|---:|---|---:|---|"]
    for f in runs:
        found = "none" if f["exit"] == 0 and f["artifacts"] == 0 else f"exit {f['exit']}, {f['artifacts']} inputs saved"
        lines.append(f"| {INPUTS.get(f['target'], f['target'])} | `fuzz_{f['target']}` | {f['executions']:,} | {f['seconds']} | "
                     f"{f['seed_files']} → {f['corpus_files']} | {f['regression_inputs']} | {found} |")
    return lines


def table(r):
    groups = OrderedDict()
    for c in r["cases"]:
        groups.setdefault((c["command"], c["fault"]), []).append(c)
    lines = ["| command | fault | cases | how it ended | median stop [s] | resumed = uninterrupted | temporaries left: by the fault, after the resume |",
             "|---|---|---:|---|---:|---|---:|"]
    for (command, fault), cases in groups.items():
        stops = [c["stop_seconds"] for c in cases if c["stop_seconds"] is not None and c["exit"] != 0]
        stop = f"{statistics.median(stops):.2f}" if stops else "–"
        equal = sum(1 for c in cases if not c["differences"] and c["resume_exit"] == 0)
        left = sum(c["leftover_temporaries"] for c in cases)
        after = sum(len(c.get("temporaries_after_resume", [])) for c in cases)
        lines.append(f"| tcva {command} | {FAULTS.get(fault, fault)} | {len(cases)} | {exits(cases)} | {stop} | "
                     f"{equal} of {len(cases)} | {left}, {after} |")
    ok = sum(1 for c in r["cases"] if c["ok"])
    lines += ["", f"{ok} of {len(r['cases'])} cases passed; suite seed {r['seed']}, {r['seconds']:.0f} s, "
              f"on `{r['config']}` (uninterrupted, from the handlers' installation to the end: " +
              ", ".join(f"{k} {v:.1f} s" for k, v in r["reference_seconds"].items()) + ")."]
    return lines


def main():
    args = [a for a in sys.argv[1:] if a != "--readme"]
    root = Path(args[0] if args else "docs/results/reliability")
    fuzz = [json.loads(p.read_text()) for p in sorted((root / "fuzz").glob("*.json"))]
    lines = (fuzz_table(fuzz) + [""] if fuzz else []) + table(json.loads((root / "faults.json").read_text()))
    if "--readme" in sys.argv:
        readme = Path(__file__).resolve().parent.parent / "docs" / "reliability.md"
        start, end = "<!-- reliability table: written by scripts/reliability_table.py --readme -->", "<!-- /reliability table -->"
        text = readme.read_text()
        pattern = re.compile(re.escape(start) + ".*?" + re.escape(end), re.S)
        if not pattern.search(text):
            sys.exit("reliability_table: docs/reliability.md has no reliability markers")
        readme.write_text(pattern.sub(lambda _: start + "\n" + "\n".join(lines) + "\n" + end, text))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
