#!/usr/bin/python3
"""the buggy's speed on flat ground of each terrain class of a world, straight
ahead and in a full-lock turn, at full throttle (docs/physics.md's table):
each class alone on a flat 120 m world without obstacles, driven by `tcva sim`
from the world's own vehicle and sim settings; steady state is the mean over
the last 4 s of a 12 s drive.
    scripts/speed_per_class.py [CONFIG] [WORLD]     (default configs/offroad.yaml train)
Needs build/tcva and Debian's python3-yaml (scripts/setup.sh installs both)."""
import csv, math, os, statistics, subprocess, sys, tempfile

import yaml

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
tcva = os.path.join(root, "build", "tcva")
config = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "configs", "offroad.yaml")
world_name = sys.argv[2] if len(sys.argv) > 2 else "train"
SECONDS, STEADY = 12.0, 4.0


def run(*args):
    r = subprocess.run([tcva, *args], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"speed_per_class: tcva {' '.join(args)} failed:\n{r.stderr[-2000:]}")
    return r.stdout


resolved = yaml.safe_load(run("config", config))
worlds = {w["name"]: w for w in resolved["worlds"]}
if world_name not in worlds or not worlds[world_name].get("generate"):
    sys.exit(f"speed_per_class: {config} has no generated world '{world_name}'")
classes = worlds[world_name]["generate"]["classes"]
rate = resolved["sim"]["control_rate"]

rows = []
with tempfile.TemporaryDirectory() as tmp:
    steps = int(round(SECONDS * rate))
    for name, steer in (("straight", 0.0), ("lock", 1.0)):
        with open(os.path.join(tmp, f"{name}.csv"), "w") as f:
            f.write("t,steer,throttle,lock\n")
            for k in range(steps):
                f.write(f"{k / rate},{steer},1,0\n")
    for cls in classes:
        flat = {"name": "flat", "seed": 1, "vehicle": resolved["vehicle"], "sim": resolved["sim"],
                "train": {"world": "flat"}, "drive": {"world": "flat"},
                "worlds": [{"name": "flat", "generate": {
                    "generator": "patches", "seed": 1, "cell": 0.25, "classes": [cls],
                    "hills": {"amplitude": 0.0, "wavelength": 45.0},
                    "patches": {"size": 120, "patch_wavelength": 30, "tree_density": 0, "rock_density": 0,
                                "foliage_density": 0, "outcrop_density": 0, "scenery_correlation": 0, "border": 5}}}]}
        cfg = os.path.join(tmp, f"{cls['name']}.yaml")
        with open(cfg, "w") as f:
            yaml.safe_dump(flat, f)
        run("worldgen", cfg, "--out", os.path.join(tmp, cls["name"]))
        result = {}
        for name, start in (("straight", "-45,0,0"), ("lock", "0,0,0")):
            out = os.path.join(tmp, f"{cls['name']}_{name}.csv")
            run("sim", os.path.join(tmp, cls["name"], "flat"), "--config", cfg, "--actions", os.path.join(tmp, f"{name}.csv"),
                "--out", out, "--start", start)
            with open(out) as f:
                recs = [r for r in csv.DictReader(f) if float(r["t"]) >= SECONDS - STEADY]
            v = statistics.mean(abs(float(r["speed"])) for r in recs)
            w = statistics.mean(abs(float(r["yaw_rate"])) for r in recs)
            slip = statistics.mean(float(r["slip_fraction"]) for r in recs)
            result[name] = (v, w, slip)
        v, _, slip = result["straight"]
        vl, wl, slipl = result["lock"]
        rows.append(f"| {cls['name']} | {cls['friction']:g} | {cls.get('roughness_amplitude', 0):g} | {v:.2f} | {100 * slip:.0f} | "
                    f"{vl:.2f} | {vl / wl if wl > 1e-6 else math.inf:.1f} | {100 * slipl:.0f} |")
print(f"`scripts/speed_per_class.py {os.path.relpath(config, root)} {world_name}`: flat ground, full throttle, "
      f"no_load_speed {resolved['vehicle']['no_load_speed']:g} m/s, the mean over the last {STEADY:g} s of {SECONDS:g} s")
print()
print("| class | friction | roughness [m] | straight [m/s] | slip [% of substeps] | full lock [m/s] | turn radius [m] | slip, full lock [%] |")
print("|---|---:|---:|---:|---:|---:|---:|---:|")
print("\n".join(rows))
