#!/usr/bin/env python3
"""Writes a committed experiment's headline table into README.md between its
markers, from the experiment's results.json (so that the README's figures are
the measured ones, never typed by hand).
    scripts/readme_table.py toy_swap
    scripts/readme_table.py offroad    (pastes the run's own headline.md, which tcva report writes)
    scripts/readme_table.py ablations/lock_matters
    scripts/readme_table.py ablations/lock_cost   (the lock-usage cost: ablations/lock_cost/{low,high} beside icy_hill)
    scripts/readme_table.py ablations/recipe      (the retrained ablations: ablations/{no_history,open_differential,
                                                   no_expert_lock} beside icy_hill's trajectory attention)
"""
import csv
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


# the icy hill's rows: the train hill, and the three test hills pooled
hill_groups = [("train", ["train"]), ("test", ["test_a", "test_b", "test_c"])]


def sd(v):
    """the sample standard deviation (0 for one value)"""
    return statistics.stdev(v) if len(v) > 1 else 0.0


def episode_rows(run, worlds, who):
    """the episodes.csv rows of one driver, over several drive worlds of a run"""
    rows = []
    for w in worlds:
        with open(run / "drive" / w / who / "episodes.csv") as f:
            rows += list(csv.DictReader(f))
    return rows


def lock_cost_table():
    """Route and lock use of the icy hill's planners (100 % data) under three lock-usage costs,
    pooled over the episodes of the train hill and of the three test hills."""
    runs = [("0.01 (×0.1)", root / "docs/results/ablations/lock_cost/low"), ("0.1 (icy_hill)", root / "docs/results/icy_hill"),
            ("1.0 (×10)", root / "docs/results/ablations/lock_cost/high")]
    lines = ["The lock planner's usage cost (`plan.lock_stage.rewards` lock_usage weight) varied; the same trained networks "
             "re-driven from the same starts (`experiment.models_from: icy_hill`); route and lock use per episode, mean ± σ "
             "(sample), lock use per class pooled over steps.", "",
             "| world | model | lock cost | route [%] | lock use | locked on dirt | locked on ice |", "|---|---|---:|---:|---:|---:|---:|"]
    for group, worlds in hill_groups:
        for model, label in zip(models, labels):
            for cost, run in runs:
                rows = episode_rows(run, worlds, f"{model}_seed1")
                route = [float(r["route_percent"]) for r in rows]
                use = [float(r["lock_usage"]) for r in rows]
                steps = {}
                for w in worlds:
                    d = run / "drive" / w / f"{model}_seed1"
                    for cls, t in json.loads((d / "summary.json").read_text())["by_terrain"].items():
                        n, locked = steps.get(cls, (0, 0.0))
                        steps[cls] = (n + t["steps"], locked + t["lock_usage"] * t["steps"])
                on = {c: (locked / n if n else 0.0) for c, (n, locked) in steps.items()}
                lines.append(f"| {group} | {label} | {cost} | {statistics.mean(route):.1f} ± {sd(route):.1f} | "
                             f"{statistics.mean(use):.2f} ± {sd(use):.2f} | {on.get('dirt', 0):.2f} | {on.get('ice', 0):.2f} |")
    return lines


def recipe_table():
    """The trajectory-attention planner (100 % data) of the icy hill beside the same planner retrained without
    one ingredient of the paper's recipe: route, rate and lock use per episode pooled over the train hill and over
    the three test hills, and the terrain accuracy of fig. 9 on the test set."""
    runs = [("icy_hill (the recipe)", root / "docs/results/icy_hill"),
            ("no history network", root / "docs/results/ablations/no_history"),
            ("open differentials only", root / "docs/results/ablations/open_differential"),
            ("steering data without the expert lock", root / "docs/results/ablations/no_expert_lock")]
    lines = ["The trajectory-attention planner (100 % data) retrained without one ingredient of the recipe, driven from "
             "the same starts as the main run; per episode mean ± σ (sample), train hill and the three test hills pooled; "
             "terrain accuracy on the test set (fig. 9).", "",
             "| ablation | train route [%] | test route [%] | test rate to goal [m/s] | test lock use | test terrain acc. [%] |",
             "|---|---:|---:|---:|---:|---:|"]
    for label, run in runs:
        if not run.exists():
            lines.append(f"| {label} | not run | | | | |")
            continue
        cells = {}
        for group, worlds in hill_groups:
            rows = episode_rows(run, worlds, "trajectory_attention_seed1")
            cells[group] = {k: [float(r[k]) for r in rows] for k in ("route_percent", "rate_to_goal", "lock_usage")}
        acc = json.loads((run / "results.json").read_text())["models"]["trajectory_attention"]["test"]["terrain"]["accuracy"]
        def ms(v, digits=1):
            return f"{statistics.mean(v):.{digits}f} ± {sd(v):.{digits}f}"
        lines.append(f"| {label} | {ms(cells['train']['route_percent'])} | {ms(cells['test']['route_percent'])} | "
                     f"{ms(cells['test']['rate_to_goal'], 2)} | {ms(cells['test']['lock_usage'], 2)} | {100 * acc[0]:.1f} |")
    return lines


models = ["no_attention", "self_attention", "trajectory_attention"]
labels = ["no-attention", "self-attention", "trajectory attention"]
if name == "ablations/lock_cost":
    paste(lock_cost_table())
    sys.exit(0)
if name == "ablations/recipe":
    paste(recipe_table())
    sys.exit(0)
headline = root / "docs" / "results" / name / "headline.md"
if headline.exists():
    # the report's own tables: nothing here restates a figure; its images are linked from the README's folder
    lines = [("#" + l if l.startswith("### ") else l) for l in headline.read_text().rstrip("\n").splitlines()]
    paste([l.replace("](plots/", f"](docs/results/{name}/plots/") for l in lines])
    sys.exit(0)
results = json.loads((root / "docs" / "results" / name / "results.json").read_text())
timing = json.loads((root / "docs" / "results" / name / "timing.json").read_text())
paper = {"validation": ["93.40 ± 0.91", "94.23 ± 1.00", "95.00 ± 0.46"], "test": ["46.16 ± 4.44", "58.06 ± 7.13", "87.69 ± 1.55"]}


def cell(values):
    m = 100 * statistics.mean(values)
    return f"{m:.1f} ± {100 * statistics.stdev(values):.1f}" if len(values) > 1 else f"{m:.1f}"


seeds = results["seeds"]
lines = [f"Terrain accuracy (%), mean ± σ (sample) over {len(seeds)} seeds"
         + (f" (**{len(seeds)} of the {len(results['seeds_configured'])} configured seeds**)" if len(seeds) < len(results["seeds_configured"]) else "")
         + ", this machine's run beside the paper's:", "",
         "| set | " + " | ".join(labels) + " | majority class | constant class (oracle) | scenery only |",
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
