#!/usr/bin/env python3
"""Writes a committed experiment's headline table into README.md between its
markers, from the experiment's results.json (so that the README's figures are
the measured ones, never typed by hand).
    scripts/readme_table.py toy_swap
    scripts/readme_table.py offroad    (pastes the run's own headline.md, which tcva report writes)
    scripts/readme_table.py ablations/lock_matters
"""
import json
import re
import statistics
import sys
from pathlib import Path

root = Path(__file__).resolve().parent.parent
name = sys.argv[1] if len(sys.argv) > 1 else "toy_swap"
def paste(lines):
    readme = (root / "README.md").read_text()
    start = f"<!-- {name} table: written by scripts/readme_table.py from docs/results/{name}/ -->"
    end = f"<!-- /{name} table -->"
    pattern = re.compile(re.escape(start) + ".*?" + re.escape(end), re.S)
    if not pattern.search(readme):
        sys.exit(f"readme_table: README.md has no markers for {name}")
    (root / "README.md").write_text(pattern.sub(lambda _: start + "\n" + "\n".join(lines) + "\n" + end, readme))
    print("\n".join(lines))


headline = root / "docs" / "results" / name / "headline.md"
if headline.exists():
    # the report's own tables: nothing here restates a figure; its images are linked from the README's folder
    lines = [("#" + l if l.startswith("### ") else l) for l in headline.read_text().rstrip("\n").splitlines()]
    paste([l.replace("](plots/", f"](docs/results/{name}/plots/") for l in lines])
    sys.exit(0)
results = json.loads((root / "docs" / "results" / name / "results.json").read_text())
timing = json.loads((root / "docs" / "results" / name / "timing.json").read_text())
paper = {"validation": ["93.40 ± 0.91", "94.23 ± 1.00", "95.00 ± 0.46"], "test": ["46.16 ± 4.44", "58.06 ± 7.13", "87.69 ± 1.55"]}
models = ["no_attention", "self_attention", "trajectory_attention"]
labels = ["no-attention", "self-attention", "trajectory attention"]


def cell(values):
    m = 100 * statistics.mean(values)
    return f"{m:.1f} ± {100 * statistics.stdev(values):.1f}" if len(values) > 1 else f"{m:.1f}"


seeds = results["seeds"]
lines = [f"Terrain accuracy (%), mean ± σ (sample) over {len(seeds)} seeds"
         + (f" (**{len(seeds)} of the {len(results['seeds_configured'])} configured seeds**)" if len(seeds) < len(results["seeds_configured"]) else "")
         + ", this machine's run beside the paper's:", "",
         "| set | " + " | ".join(labels) + " | majority class | constant class | scenery only |",
         "|---|---:|---:|---:|---:|---:|---:|"]
for s in ["train", "validation", "test"]:
    ev = [results["models"][m][s]["terrain"] for m in models]
    means = [statistics.mean(e["accuracy"]) for e in ev]
    row = [f"**{cell(e['accuracy'])}**" if mu == max(means) else cell(e["accuracy"]) for e, mu in zip(ev, means)]
    base = ev[0]
    row += [cell(base["baseline_majority"]), cell(base["baseline_constant_class"]), cell(base["baseline_scenery_only"])]
    lines.append(f"| {s} | " + " | ".join(row) + " |")
    if s in paper:
        lines.append(f"| {s}, paper | " + " | ".join(paper[s]) + " | | | |")
total = sum(timing.values())
lines += ["", f"Wall time on this 2-core machine: {total / 60:.0f} min of work in all (collect {timing.get('collect', 0):.0f} s, "
          f"training and evaluation {sum(v for k, v in timing.items() if k.startswith(('train', 'evaluate'))) / 60:.0f} min; "
          "per stage in the report). Measured while other jobs shared the cores at times, so a quiet machine is faster."]
paste(lines)
