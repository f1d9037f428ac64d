#!/usr/bin/env python3
"""Writes a committed experiment's tables between their markers, from the experiment's committed results
(results.json, headline.md, episodes.csv; so that no figure on a page is typed by hand): the full table into
the experiment's page docs/results/<experiment>/README.md (the ablations' into docs/results/ablations/README.md),
and a small headline table into the front page, README.md.
    scripts/readme_table.py toy_swap      (a toy: the report's own headline.md when the run has one, else table I
                                           from results.json; the front page's test row from results.json)
    scripts/readme_table.py toy_short     (the same, once docs/results/toy_short/ is published)
    scripts/readme_table.py offroad       (pastes the run's own headline.md, which tcva report writes)
    scripts/readme_table.py icy_hill      (the same)
    scripts/readme_table.py ablations/lock_matters   (also ablations/dirt_friction, ablations/ice_friction: headline.md)
    scripts/readme_table.py ablations/lock_cost   (the lock-usage cost: ablations/lock_cost/{low,high} beside icy_hill)
    scripts/readme_table.py ablations/recipe      (the retrained ablations: ablations/{no_history,open_differential,
                                                   no_expert_lock} beside icy_hill's trajectory attention)
    scripts/readme_table.py headlines     (the front page's headline tables alone, of every published experiment)
    scripts/readme_table.py all           (every published experiment's tables, then the front page's)
    scripts/readme_table.py verdicts offroad|icy_hill REPORT.md   (prints the front page's verdicts on the test
                                           world(s) that a report's paired tables give, and changes nothing)
    scripts/readme_table.py paired RUN_DIR WORLD_GROUP DRIVER_KEY   (prints one cell of the ablation tables' paired
                                           column from a run's results.json, and changes nothing)
"""
import csv
import functools
import json
import math
import os
import re
import statistics
import sys
from pathlib import Path

root = Path(__file__).resolve().parent.parent
results_dir = root / "docs" / "results"
front = root / "README.md"

models = ["no_attention", "self_attention", "trajectory_attention"]
labels = ["no-attention", "self-attention", "trajectory attention"]
# table I's published cells (the paper's Table I)
paper = {"validation": ["93.40 ± 0.91", "94.23 ± 1.00", "95.00 ± 0.46"], "test": ["46.16 ± 4.44", "58.06 ± 7.13", "87.69 ± 1.55"]}
toys = ["toy_swap", "toy_short"]
drives = ["offroad", "icy_hill"]
ablations = ["ablations/lock_matters", "ablations/lock_cost", "ablations/dirt_friction", "ablations/ice_friction",
             "ablations/recipe"]
# the front page's headline tables, in its order
headlines = toys + drives + ["ablations"]


def page_of(name):
    """the page that holds an experiment's full tables"""
    if name.startswith("ablations/"):
        return results_dir / "ablations" / "README.md"
    return results_dir / name / "README.md"


def paste(path, start, end, lines, create=None):
    """replaces what stands between the markers start and end in path with lines"""
    if not path.exists() and create is not None:
        path.write_text(create)
    text = path.read_text()
    pattern = re.compile(re.escape(start) + ".*?" + re.escape(end), re.S)
    if not pattern.search(text):
        sys.exit(f"readme_table: {path.relative_to(root)} has no markers {start}")
    path.write_text(pattern.sub(lambda _: start + "\n" + "\n".join(lines) + "\n" + end, text))
    print(f"== {path.relative_to(root)}")
    print("\n".join(lines))


def paste_table(name, lines):
    """an experiment's full table into its page"""
    start = f"<!-- {name} table: written by scripts/readme_table.py from docs/results/{name}/ -->"
    end = f"<!-- /{name} table -->"
    stub = f"# {name}\n\nThe full report: [report.md](report.md).\n\n{start}\n{end}\n"
    paste(page_of(name), start, end, lines, create=stub if name in toys else None)


def paste_headline(name, lines):
    """an experiment's headline table into the front page"""
    paste(front, f"<!-- {name} headline: written by scripts/readme_table.py from docs/results/{name}/ -->",
          f"<!-- /{name} headline -->", lines)


def published(name):
    if name.startswith("ablations"):
        return (results_dir / "ablations").exists()
    return (results_dir / name / "results.json").exists()


# the icy hill's rows: the train hill, and the three test hills pooled
hill_groups = [("train", ["train"]), ("test", ["test_a", "test_b", "test_c"])]


def sd(v):
    """the sample standard deviation (0 for one value)"""
    return statistics.stdev(v) if len(v) > 1 else 0.0


def ms(v, digits=1):
    return f"{statistics.mean(v):.{digits}f} ± {sd(v):.{digits}f}"


def drive_seeds(run, world, model):
    """the training seeds whose model (100 % data, its own lock rule) drove on a world: drive/<world>/<model>_seed<k>"""
    found = [re.fullmatch(re.escape(model) + r"_seed(\d+)", d.name) for d in (run / "drive" / world).iterdir()]
    return {int(m.group(1)) for m in found if m}


def common_seeds(runs, model):
    """the training seeds whose model drove every hill in every one of runs (those that exist), so that runs compared
    in one table pool the same seeds' drives"""
    seeds = None
    for run in runs:
        if run.exists():
            for _, worlds in hill_groups:
                for w in worlds:
                    seeds = drive_seeds(run, w, model) if seeds is None else seeds & drive_seeds(run, w, model)
    if not seeds:
        sys.exit(f"readme_table: no training seed of {model} drove every hill in each of "
                 + ", ".join(str(r.relative_to(root)) for r in runs if r.exists()))
    return sorted(seeds)


def seeds_text(seeds):
    return f"training seed{'s' if len(seeds) > 1 else ''} {', '.join(map(str, seeds))}"


def episode_rows(run, worlds, model, seeds):
    """the episodes.csv rows of one model's drives by the given training seeds, over several drive worlds of a run"""
    rows = []
    for w in worlds:
        for k in seeds:
            with open(run / "drive" / w / f"{model}_seed{k}" / "episodes.csv") as f:
                rows += list(csv.DictReader(f))
    return rows


@functools.cache  # a run's results.json, read once however many cells it fills
def results_of(run):
    return json.loads((run / "results.json").read_text())


def lock_cost(run):
    """the lock stage's usage cost a run was driven with (its config.yaml's plan.lock_stage lock_usage weight)"""
    import yaml  # python3-yaml (scripts/setup.sh)
    rewards = yaml.safe_load((run / "config.yaml").read_text())["plan"]["lock_stage"]["rewards"]
    return next(r["weight"] for r in rewards if r["term"] == "lock_usage")


@functools.cache
def lock_cost_runs():
    """(label, run) of the lock-cost comparison, each labelled with the cost its config.yaml records"""
    main = results_dir / "icy_hill"
    main_cost = lock_cost(main) if (main / "config.yaml").exists() else None
    out = []
    for run in (results_dir / "ablations/lock_cost/low", main, results_dir / "ablations/lock_cost/high"):
        if not (run / "config.yaml").exists() or not main_cost:
            out.append((run.name, run))
        elif run == main:
            out.append((f"{main_cost} (icy_hill)", run))
        else:
            cost = lock_cost(run)
            out.append((f"{cost} (×{cost / main_cost:g})", run))
    return out


# the config file each ablation folder was run from (what it changes of configs/icy_hill.yaml)
ablation_sources = {"ablations/lock_cost/low": "lock_cost_low", "ablations/lock_cost/high": "lock_cost_high",
                    "ablations/no_history": "no_history", "ablations/open_differential": "open_differential",
                    "ablations/no_expert_lock": "no_expert_lock"}
# the sections of a run's config.yaml that decide what it measures (not how it is labelled, scheduled or reported)
measured_sections = ["worlds", "vehicle", "sim", "camera", "collect", "lock_data", "model", "lock_model", "train", "plan"]


@functools.cache  # every table asks for each run, and the answer reads three YAML files
def differs_from_main(run):
    """the sections of an ablation's resolved config.yaml that differ from the published icy_hill's, among those its own
    config file does not set: an ablation run before the main run was re-run (other hills, another lock) measures
    something else, and its row is not set beside the main run's"""
    import yaml  # python3-yaml (scripts/setup.sh)
    rel = run.relative_to(results_dir).as_posix()
    if rel not in ablation_sources:
        return []
    own = yaml.safe_load((root / "configs" / "ablations" / f"{ablation_sources[rel]}.yaml").read_text()) or {}
    mine = yaml.safe_load((run / "config.yaml").read_text())
    main = yaml.safe_load((results_dir / "icy_hill" / "config.yaml").read_text())
    return [k for k in measured_sections if k not in own and mine.get(k) != main.get(k)]


def not_compared(label, diff, columns):
    return f"| {label} | run on another configuration than icy_hill's ({', '.join(diff)} differ): not compared |" + " |" * (columns - 2)


def paired_with_main(run, group, model):
    """an ablation's planner minus the main run's of the same type, seed and share, start by start, as its report gives
    it (results.json's paired_with_base, experiment.compare_with: icy_hill): the mean route difference and its 95 %
    interval over the seeds both runs drove and the starts; – for the main run itself and for a run reported before
    the pairing existed"""
    if run == results_dir / "icy_hill":
        return "–"
    p = results_of(run).get("drive", {}).get(group, {}).get(model, {}).get("paired_with_base")
    if not p or p["pairs"] < 2 or p["lo"] is None or p["hi"] is None:  # undefined (one start): null in results.json
        return "–"
    measured = p["lo"] > 0 or p["hi"] < 0
    return (f"{p['mean']:+.1f} [{p['lo']:+.1f}, {p['hi']:+.1f}]" + ("" if measured else " (within noise)")
            + f" ({p['seeds']} seed{'s' if p['seeds'] > 1 else ''})")


def lock_cost_table():
    """Route and lock use of the icy hill's planners (100 % data) under three lock-usage costs,
    pooled over the episodes of the train hill and of the three test hills."""
    runs = [run for _, run in lock_cost_runs() if not differs_from_main(run)]
    seeds_of = {m: common_seeds(runs, m) for m in models}
    lines = ["The lock planner's usage cost (`plan.lock_stage.rewards` lock_usage weight) varied; the same trained networks "
             "re-driven from the same starts (`experiment.models_from: icy_hill`); route and lock use per episode, mean ± σ "
             "(sample), lock use per class pooled over steps; a model's rows pool the drives of the training seeds that "
             "every run drove (" + "; ".join(f"{label}: {seeds_text(seeds_of[m])}" for m, label in zip(models, labels))
             + "); the paired column is the run's report's, over the seeds it and icy_hill both drove (counted in the cell).", "",
             "| world | model | lock cost | route [%] | route − icy_hill's, paired by start [95 %] | lock use | locked on dirt | "
             "locked on ice |", "|---|---|---:|---:|---:|---:|---:|---:|"]
    for group, worlds in hill_groups:
        for model, label in zip(models, labels):
            seeds = seeds_of[model]
            for cost, run in lock_cost_runs():
                if run not in runs:
                    lines.append(not_compared(f"{group} | {label} | {cost}", differs_from_main(run), 6))
                    continue
                rows = episode_rows(run, worlds, model, seeds)
                route = [float(r["route_percent"]) for r in rows]
                use = [float(r["lock_usage"]) for r in rows]
                steps = {}
                for d in (run / "drive" / w / f"{model}_seed{k}" for w in worlds for k in seeds):
                    for cls, t in json.loads((d / "summary.json").read_text())["by_terrain"].items():
                        n, locked = steps.get(cls, (0, 0.0))
                        steps[cls] = (n + t["steps"], locked + t["lock_usage"] * t["steps"])
                on = {c: (locked / n if n else 0.0) for c, (n, locked) in steps.items()}
                lines.append(f"| {group} | {label} | {cost} | {statistics.mean(route):.1f} ± {sd(route):.1f} | "
                             f"{paired_with_main(run, group, model)} | {statistics.mean(use):.2f} ± {sd(use):.2f} | "
                             f"{on.get('dirt', 0):.2f} | {on.get('ice', 0):.2f} |")
    return lines


recipe_runs = [("icy_hill (the recipe)", results_dir / "icy_hill"),
               ("no history network", results_dir / "ablations/no_history"),
               ("open differentials only", results_dir / "ablations/open_differential"),
               ("steering data without the expert lock", results_dir / "ablations/no_expert_lock")]


def recipe_table():
    """The trajectory-attention planner (100 % data) of the icy hill beside the same planner retrained without
    one ingredient of the paper's recipe: route, rate and lock use per episode pooled over the train hill and over
    the three test hills, and the terrain accuracy of fig. 9 on the test set."""
    compared = [(label, run) for label, run in recipe_runs if run.exists() and not differs_from_main(run)]
    seeds = common_seeds([run for _, run in compared], "trajectory_attention")
    lines = ["The trajectory-attention planner (100 % data) retrained without one ingredient of the recipe, driven from "
             "the same starts as the main run; per episode mean ± σ (sample), train hill and the three test hills pooled, the "
             f"drives of {seeds_text(seeds)} (those every run drove) pooled; terrain accuracy on the test set (fig. 9), "
             "mean ± σ over those seeds; the paired column is the run's report's, over the seeds it and icy_hill both "
             "drove (counted in the cell).", "",
             "| ablation | train route [%] | test route [%] | test route − icy_hill's, paired by start [95 %] | "
             "test rate to goal [m/s] | test lock use | test terrain acc. [%] |",
             "|---|---:|---:|---:|---:|---:|---:|"]
    for label, run in recipe_runs:
        if not run.exists():
            lines.append(f"| {label} | not run | | | | | |")
            continue
        if differs_from_main(run):
            lines.append(not_compared(label, differs_from_main(run), 7))
            continue
        cells = {}
        for group, worlds in hill_groups:
            rows = episode_rows(run, worlds, "trajectory_attention", seeds)
            cells[group] = {k: [float(r[k]) for r in rows] for k in ("route_percent", "rate_to_goal", "lock_usage")}
        results = results_of(run)
        acc = [a for k, a in zip(results["seeds"], results["models"]["trajectory_attention"]["test"]["terrain"]["accuracy"])
               if k in seeds]
        lines.append(f"| {label} | {ms(cells['train']['route_percent'])} | {ms(cells['test']['route_percent'])} | "
                     f"{paired_with_main(run, 'test', 'trajectory_attention')} | {ms(cells['test']['rate_to_goal'], 2)} | {ms(cells['test']['lock_usage'], 2)} | {cell(acc)} |")
    return lines


def headline_lines(name):
    """the report's own headline.md, its images linked from the page that shows it"""
    lines = [("#" + l if l.startswith("### ") else l) for l in (results_dir / name / "headline.md").read_text().rstrip("\n").splitlines()]
    rel = os.path.relpath(results_dir / name, page_of(name).parent).replace(os.sep, "/")
    return lines if rel == "." else [l.replace("](plots/", f"]({rel}/plots/") for l in lines]


def cell(values):
    """a toy's accuracy cell in %: mean ± σ over seeds (undefined seeds, null in results.json, left out)"""
    values = [v for v in values if v is not None and not (isinstance(v, float) and math.isnan(v))]
    if not values:
        return "–"
    m = 100 * statistics.mean(values)
    return f"{m:.1f} ± {100 * statistics.stdev(values):.1f}" if len(values) > 1 else f"{m:.1f}"


def seeds_note(results):
    seeds = results["seeds"]
    return (f"{len(seeds)} seeds" + (f" (**{len(seeds)} of the {len(results['seeds_configured'])} configured seeds**)"
                                     if len(seeds) < len(results["seeds_configured"]) else ""))


def toy_table(name):
    """table I from results.json, for a toy whose report wrote no headline.md"""
    results = json.loads((results_dir / name / "results.json").read_text())
    timing = json.loads((results_dir / name / "timing.json").read_text())
    lines = [f"Terrain accuracy (%), mean ± σ (sample) over {seeds_note(results)}, this machine's run beside the paper's:", "",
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
    return lines


def toy_headline(name):
    """the front page's row of a toy: the test world per model beside the constant-class oracle, and the paper's"""
    results = json.loads((results_dir / name / "results.json").read_text())
    ev = [results["models"][m]["test"]["terrain"] for m in models]
    means = [statistics.mean(e["accuracy"]) for e in ev]
    row = [f"**{cell(e['accuracy'])}**" if mu == max(means) else cell(e["accuracy"]) for e, mu in zip(ev, means)]
    lines = [f"Terrain accuracy (%) on the test world, mean ± σ (sample) over {seeds_note(results)}:", "",
             "| test world | " + " | ".join(labels) + " | constant class (oracle) |", "|---|---:|---:|---:|---:|",
             "| all steps | " + " | ".join(row) + f" | {cell(ev[0]['baseline_constant_class'])} |"]
    if all("terrain_change" in e for e in ev):
        changed = [cell(e["terrain_change"].get("changed_accuracy", [])) for e in ev]
        lines.append("| changed steps | " + " | ".join(changed) + " | "
                     + cell(ev[0]["terrain_change"].get("changed_baseline_constant_class", [])) + " |")
    if name == "toy_swap":  # the paper's toy; toy_short is not in the paper
        lines.append("| all steps, paper | " + " | ".join(paper["test"]) + " | |")
    return lines


def table_after(text, heading):
    """the lines of the first markdown table after line `heading`"""
    table = []
    for l in text[heading + 1:]:
        if l.startswith("|"):
            table.append(l)
        elif table:
            break
    return table


def drive_headline(name):
    """the front page's rows of a closed-loop experiment: the test rows of the first table of the report's headline.md"""
    text = (results_dir / name / "headline.md").read_text().splitlines()
    title = next(l[4:] for l in text if l.startswith("### "))
    table = table_after(text, text.index("### " + title))
    rows = [l for l in table[2:] if l.split("|")[1].strip().startswith("test")]
    return [f"{title}, test world{'s' if name == 'icy_hill' else ''}:", ""] + table[:2] + rows + verdicts(name, text)


def verdicts(name, text):
    """a closed-loop experiment's verdicts on its test world(s), from its report's paired tables"""
    return hill_verdicts(text) if name == "icy_hill" else paired_verdicts(text)


def paired_verdicts(text):
    """the headline's paired differences on the test world (default CEM), each with its verdict as the report's
    numbers give it: a difference is measured only where its 95 % interval excludes 0 (older reports: where the mean
    is more than 1.96 standard errors from 0), so that no sentence about table II is typed beside the table"""
    heading = next((k for k, l in enumerate(text) if l.startswith("### Paired differences in return")), None)
    if heading is None:
        return []
    table = table_after(text, heading)
    header = [c.strip() for c in table[0].strip("|").split("|")]
    if "test" not in header:
        return []
    col = header.index("test")
    out = ["", "Paired differences in return on the test world (a − b on the same starts, default CEM), as the report gives them:", ""]
    for row in table[2:]:
        cells = [c.strip() for c in row.strip("|").split("|")]
        value = cells[col]
        if "[" in value:
            verdict = "within noise" if "within noise" in value else "a measured difference"
            value = value.replace(" (within noise)", "")
        elif "±" in value:
            mean, se = (float(x) for x in value.split("±"))
            verdict = "a measured difference" if abs(mean) > 1.96 * se else "within noise (within 1.96 standard errors of 0)"
        else:
            value, verdict = "–", "not measured (fewer than 2 starts driven by both)"
        out.append(f"- {cells[0]}: {value}, {verdict}")
    return out


def hill_verdicts(text):
    """the headline's paired comparisons on the test hills, as the report gives them (a difference is measured only
    where its 95 % interval over seeds and starts excludes 0): table III's models against each other, and each
    model's planner against its own steering never and always locking and against the scripted always-lock driver,
    the comparisons issue 27 names;
    one column per share of the training data"""
    cells, shares, order = {}, [], []

    def put(label, share, value):
        if share not in shares:
            shares.append(share)
        if label not in order:
            order.append(label)
        cells[(label, share)] = value

    models_at = next((k for k, l in enumerate(text) if l.startswith("### Paired differences in route")), None)
    if models_at is not None:
        for row in table_after(text, models_at)[2:]:
            world, pair, value = [c.strip() for c in row.strip("|").split("|")]
            m = re.fullmatch(r"test \((.*) data\)", world)
            if m:
                put(pair, m.group(1), value)
    locks_at = next((k for k, l in enumerate(text) if l.startswith("### The lock rules paired by start")), None)
    if locks_at is not None:
        for row in table_after(text, locks_at)[2:]:
            world, a, b, value = [c.strip() for c in row.strip("|").split("|")]
            against = {"the same steering, lock off": "the same steering never locking",
                       "the same steering, lock on": "the same steering always locking",
                       "to the goal, always lock": "the scripted always-lock driver"}
            if world != "test" or b not in against:
                continue
            # "<model>[, <share> data][, lock <rule>]" (driver_label)
            m = re.fullmatch(r"(.*?)(?:, (\S+ %) data)?(, lock \S+)?", a)
            model, share = m.group(1) + (m.group(3) or ""), m.group(2) or "100 %"
            put(f"{model}, its lock − {against[b]}", share, value)
    if not cells:
        return []
    out = ["", "Paired differences in route on the test hills (a − b on the same starts, percentage points, 95 % "
           "interval over seeds and starts), as the report gives them:", "",
           "| a − b | " + " | ".join(f"{s} data" for s in shares) + " |", "|---|" + "---:|" * len(shares)]
    for label in order:
        out.append(f"| {label} | " + " | ".join(cells.get((label, s), "–") for s in shares) + " |")
    return out


def ablations_headline():
    """the front page's rows of the icy hill's ablations: the trajectory-attention planner's route without one
    ingredient of the recipe, and under the lock costs (the same cells as the ablations page's tables)"""
    runs = [run for _, run in recipe_runs + lock_cost_runs() if run.exists() and not differs_from_main(run)]
    seeds = common_seeds(runs, "trajectory_attention")
    lines = ["The icy hill's trajectory-attention planner (100 % data), percent of the route, per episode mean ± σ "
             f"(sample), the train hill and the three test hills pooled, the drives of {seeds_text(seeds)} pooled; the "
             "paired column is each run's report's, over the seeds it and icy_hill both drove (counted in the cell):", "",
             "| ablation | train route [%] | test route [%] | test route − icy_hill's, paired by start [95 %] |",
             "|---|---:|---:|---:|"]
    for label, run in recipe_runs:
        if run.exists() and run not in runs:
            lines.append(not_compared(label, differs_from_main(run), 4))
        elif run.exists():
            lines.append(f"| {label} | " + " | ".join(ms([float(r["route_percent"]) for r in
                                                          episode_rows(run, worlds, "trajectory_attention", seeds)])
                                                      for _, worlds in hill_groups)
                         + f" | {paired_with_main(run, 'test', 'trajectory_attention')} |")
    for cost, run in lock_cost_runs():
        if run.parent.name == "lock_cost" and run.exists() and run not in runs:
            lines.append(not_compared(f"lock cost {cost}, the same networks re-driven", differs_from_main(run), 4))
        elif run.parent.name == "lock_cost" and run.exists():
            lines.append(f"| lock cost {cost}, the same networks re-driven | " +
                         " | ".join(ms([float(r["route_percent"]) for r in episode_rows(run, worlds, "trajectory_attention", seeds)])
                                    for _, worlds in hill_groups)
                         + f" | {paired_with_main(run, 'test', 'trajectory_attention')} |")
    return lines


def experiment(name):
    """an experiment's full table on its page"""
    if name == "ablations/lock_cost":
        paste_table(name, lock_cost_table())
    elif name == "ablations/recipe":
        paste_table(name, recipe_table())
    elif (results_dir / name / "headline.md").exists():
        # the report's own tables: nothing here restates a figure
        paste_table(name, headline_lines(name))
    else:
        paste_table(name, toy_table(name))


def headline(name):
    """an experiment's headline table on the front page"""
    if name in toys:
        paste_headline(name, toy_headline(name))
    elif name in drives:
        paste_headline(name, drive_headline(name))
    else:
        paste_headline(name, ablations_headline())


name = sys.argv[1] if len(sys.argv) > 1 else "toy_swap"
if name == "paired":  # one cell of the ablation tables' paired column, for a run folder (tests)
    if len(sys.argv) != 5:
        sys.exit("readme_table: usage: readme_table.py paired RUN_DIR WORLD_GROUP DRIVER_KEY")
    print(paired_with_main(Path(sys.argv[2]), sys.argv[3], sys.argv[4]))
    sys.exit(0)
if name == "verdicts":
    if len(sys.argv) != 4 or sys.argv[2] not in drives:
        sys.exit("readme_table: usage: readme_table.py verdicts offroad|icy_hill REPORT.md")
    text = Path(sys.argv[3]).read_text().splitlines()
    print("\n".join(verdicts(sys.argv[2], text)))
    sys.exit(0)
if name in ("all", "headlines"):
    for n in (toys + drives + ablations if name == "all" else []):
        if published(n):
            experiment(n)
        else:
            print(f"== {n}: docs/results/{n}/ is not published yet; skipped")
    for n in headlines:
        if published(n):
            headline(n)
        else:
            print(f"== {n}: docs/results/{n}/ is not published yet; its front-page headline left as it is")
    sys.exit(0)
if not published(name):
    sys.exit(f"readme_table: docs/results/{name}/ is not published yet")
experiment(name)
headline(name.split("/")[0] if name.startswith("ablations/") else name)
