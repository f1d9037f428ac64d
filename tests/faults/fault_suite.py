#!/usr/bin/env python3
"""The fault-injection suite (CTest label `faults`).

Runs the long commands (run, collect, train, drive, tune) on
tests/faults/faults.yaml, hurts them (Ctrl-C to the
process group, SIGTERM to the process, a second Ctrl-C, SIGKILL, a disk that
fills up) at fixed and at seeded random moments, resumes each with the same
command, and checks that the result equals an uninterrupted run's: the same
shard hashes in every manifest, the same checkpoint weights at every epoch,
the same episode and step rows (timing columns aside), the same tuning trace.
Writes every case to results.json, which scripts/reliability_table.py turns
into docs/reliability.md's table.

  fault_suite.py TCVA SOURCE_DIR WORK_DIR [--random N] [--seed S]
"""
import argparse
import csv
import hashlib
import io
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

# columns that hold wall-clock measurements, not results
TIMING_COLUMNS = {"mean_plan_ms", "plan_ms", "ms_per_plan", "seconds"}


def sha256(path):
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def rows_without_timing(path):
    text = Path(path).read_text()
    reader = csv.DictReader(io.StringIO(text))
    keep = [c for c in reader.fieldnames if c not in TIMING_COLUMNS]
    return [",".join(keep)] + [",".join(r[c] for c in keep) for r in reader]


def fingerprint(root):
    """what a finished run (or a part of one) has that must not depend on interruptions"""
    root = Path(root)
    fp = {}
    for m in sorted(root.rglob("manifest.json")):
        j = json.loads(m.read_text())
        fp[str(m.relative_to(root))] = {"samples": j["samples"], "episodes": j["episodes"],
                                        "shards": [(s["file"], s["samples"], s["sha256"]) for s in j["shards"]]}
    # the weights; not optimizer.pt, whose bytes name LibTorch's tensor addresses
    for pt in sorted(root.rglob("model.pt")):
        if ".tmp" not in str(pt):
            fp[str(pt.relative_to(root))] = sha256(pt)
    for name in ("episodes.csv", "steps.csv", "trace.csv", "metrics.csv"):
        for f in sorted(root.rglob(name)):
            fp[str(f.relative_to(root))] = rows_without_timing(f)
    for f in sorted(root.rglob("best.yaml")):
        fp[str(f.relative_to(root))] = f.read_text()
    for f in sorted(root.rglob("evaluation.json")):
        j = json.loads(f.read_text())
        fp[str(f.relative_to(root))] = {k: v for k, v in j.items() if k not in ("checkpoint", "data")}  # paths
    return fp


def differences(a, b):
    keys = sorted(set(a) | set(b))
    return [k for k in keys if a.get(k) != b.get(k)]


def wait_for_handlers(p, timeout=60):
    """until process p catches SIGINT and SIGTERM (its SigCgt mask in /proc), or it ends"""
    want = (1 << (signal.SIGINT - 1)) | (1 << (signal.SIGTERM - 1))
    t0 = time.monotonic()
    while p.poll() is None and time.monotonic() - t0 < timeout:
        try:
            for line in Path(f"/proc/{p.pid}/status").read_text().splitlines():
                if line.startswith("SigCgt:") and int(line.split()[1], 16) & want == want:
                    return
        except (FileNotFoundError, ProcessLookupError):
            return
        time.sleep(0.005)


def leftovers(root):
    """temporary files and folders a hard kill left (never read as results)"""
    return sorted(str(p.relative_to(root)) for p in Path(root).rglob("*") if ".tmp" in p.name)


class Suite:
    def __init__(self, tcva, src, work, seed):
        self.tcva, self.src, self.work = tcva, Path(src), Path(work)
        self.config = str(self.src / "tests/faults/faults.yaml")
        self.rng = random.Random(seed)
        self.cases = []
        self.shim = os.environ.get("TCVA_FAIL_WRITES_SO", "")

    def command(self, kind, out):
        """the command line of a long command writing into `out`"""
        if kind == "run":
            return [self.tcva, "run", self.config, "--runs", str(out)]
        # the standalone commands a little longer than in the run, for more moments to fall in
        if kind == "collect":
            return [self.tcva, "collect", self.config, "--out", str(out), "--set", "collect.samples=300"]
        if kind == "train":
            return [self.tcva, "train", self.config, "--data", str(self.reference_run / "data" / "train"), "--out", str(out),
                    "--model", "trajectory_attention", "--set", "train.epochs=8"]
        # the reference run's model, in its train world
        model = str(self.reference_run / "models" / "trajectory_attention_seed1" / "best")
        world = str(self.reference_run / "worlds" / "train")
        if kind == "drive":
            return [self.tcva, "drive", self.config, "--policy", "planner", "--checkpoint", model, "--world", world,
                    "--episodes", "3", "--out", str(out)]
        if kind == "tune":
            return [self.tcva, "tune", self.config, "--checkpoint", model, "--world", world, "--out", str(out)]
        raise ValueError(kind)

    def result_dir(self, kind, out):
        return Path(out) / "faults" if kind == "run" else Path(out)

    def run(self, cmd, env=None, log=None):
        """exit code, and seconds from when its handlers were installed to its end"""
        with open(log, "w") as f:
            p = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT, env=env)
            wait_for_handlers(p)
            t0 = time.monotonic()
            p.wait()
        return p.returncode, time.monotonic() - t0

    def reference(self, kind):
        """an uninterrupted run, twice: the second checks the comparison itself is stable"""
        out = self.work / f"reference_{kind}"
        shutil.rmtree(out, ignore_errors=True)
        rc, seconds = self.run(self.command(kind, out), log=str(out) + ".log")
        if rc != 0:
            sys.exit(f"fault_suite: the uninterrupted {kind} failed ({rc}), see {out}.log")
        again = self.work / f"reference_{kind}_again"
        shutil.rmtree(again, ignore_errors=True)
        rc, _ = self.run(self.command(kind, again), log=str(again) + ".log")
        a, b = fingerprint(self.result_dir(kind, out)), fingerprint(self.result_dir(kind, again))
        if rc != 0 or differences(a, b):
            sys.exit(f"fault_suite: two uninterrupted {kind}s differ ({differences(a, b)[:5]}): no case can be judged")
        if kind == "run":
            self.reference_run = self.result_dir(kind, out)
        return a, seconds

    def case(self, kind, fault, at, ref):
        """one command hurt by `fault` at `at` seconds, then resumed; recorded in self.cases"""
        name = f"{kind}_{fault}_{len(self.cases)}"
        out = self.work / name
        shutil.rmtree(out, ignore_errors=True)
        cmd = self.command(kind, out)
        env = dict(os.environ)
        expected = {"sigint": 130, "sigterm": 143, "sigint_twice": 130, "sigkill": -signal.SIGKILL, "disk_full": 2}[fault]
        latency = None
        if fault == "disk_full":
            env["LD_PRELOAD"] = self.shim
            env["TCVA_FAULT_WRITE_BUDGET"] = str(int(at))
            rc, _ = self.run(cmd, env=env, log=str(out) + ".log")
        else:
            log = open(str(out) + ".log", "w")
            p = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
            wait_for_handlers(p)
            finished_first = False
            try:
                p.wait(timeout=at)
                finished_first = True
            except subprocess.TimeoutExpired:
                pass
            if not finished_first:
                t_signal = time.monotonic()
                if fault in ("sigint", "sigint_twice"):
                    os.killpg(p.pid, signal.SIGINT)  # Ctrl-C: the whole foreground group
                    if fault == "sigint_twice":
                        time.sleep(0.01)
                        try:
                            os.killpg(p.pid, signal.SIGINT)
                        except ProcessLookupError:
                            pass
                elif fault == "sigterm":
                    os.kill(p.pid, signal.SIGTERM)  # `kill`: this process alone
                else:
                    os.kill(p.pid, signal.SIGKILL)
                p.wait()
                latency = time.monotonic() - t_signal
            log.close()
            rc = p.returncode
        text = Path(str(out) + ".log").read_text(errors="replace")
        message_ok = True
        if rc == 0:
            outcome = "finished before the fault"
        elif rc != expected:
            outcome = f"exit {rc}, expected {expected}"
        else:
            outcome = "stopped as expected"
            # run, collect and train go on where they stopped; a drive or tuning starts again, and says so
            hint = "To start again:" if kind in ("drive", "tune") else "To go on:"
            if fault in ("sigint", "sigterm") and hint not in text:
                message_ok, outcome = False, f"no '{hint}' hint"
            if fault == "disk_full" and "No space left on device" not in text:
                message_ok, outcome = False, "no disk-full message"
        left = leftovers(self.result_dir(kind, out)) if self.result_dir(kind, out).exists() else []
        # resume: the same command, no fault
        rc2, _ = self.run(cmd, log=str(out) + ".resume.log")
        left_after = leftovers(self.result_dir(kind, out))
        diff = differences(ref, fingerprint(self.result_dir(kind, out))) if rc2 == 0 else ["(resume failed)"]
        ok = (rc == 0 or rc == expected) and message_ok and rc2 == 0 and not diff
        self.cases.append({"case": name, "command": kind, "fault": fault, "at": round(at, 3),
                           "at_unit": "bytes" if fault == "disk_full" else "seconds", "exit": rc, "expected_exit": expected,
                           "outcome": outcome, "stop_seconds": None if latency is None else round(latency, 3),
                           "leftover_temporaries": len(left), "temporaries_after_resume": left_after, "resume_exit": rc2, "differences": diff[:10], "ok": ok})
        print(f"{name}: at {at:.2f} -> exit {rc} ({outcome}); resumed {rc2}; "
              f"{'equal' if not diff else 'DIFFERS: ' + ', '.join(diff[:3])}", flush=True)
        if ok:
            shutil.rmtree(out, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("tcva")
    ap.add_argument("source_dir")
    ap.add_argument("work_dir")
    ap.add_argument("--random", type=int, default=2, help="seeded random moments per command and signal")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--commands", default="run,collect,train,drive,tune",
                    help="the commands to hurt, comma-separated (run always runs: the others use its results)")
    a = ap.parse_args()
    work = Path(a.work_dir)
    work.mkdir(parents=True, exist_ok=True)
    s = Suite(a.tcva, a.source_dir, work, a.seed)
    t0 = time.monotonic()
    commands = ["run"] + [k for k in a.commands.split(",") if k != "run"]
    refs = {}
    for kind in commands:
        refs[kind] = s.reference(kind)
        print(f"reference {kind}: {refs[kind][1]:.1f} s", flush=True)
    for kind in commands:
        if kind == "run" and "run" not in a.commands.split(","):
            continue
        ref, seconds = refs[kind]
        signals = ("sigint", "sigterm", "sigint_twice", "sigkill") if kind == "run" else ("sigint", "sigkill")
        for fault in signals:
            # fixed moments (a third and two thirds of the way), then seeded random ones, counted
            # from when main() has installed its handlers (before that, while LibTorch loads for
            # ~0.5 s, a signal ends the process by the default action, before it writes anything)
            moments = [seconds / 3, 2 * seconds / 3] + [s.rng.uniform(0.05, 0.95) * seconds for _ in range(a.random)]
            for at in moments:
                s.case(kind, fault, at, ref)
    # a disk that fills up after a seeded number of bytes, through the whole run
    if s.shim and "run" in a.commands.split(","):
        total = sum(p.stat().st_size for p in (work / "reference_run").rglob("*") if p.is_file())
        for frac in [0.002, 0.05, 0.3] + [s.rng.uniform(0.0, 1.0) for _ in range(a.random)]:
            s.case("run", "disk_full", frac * total, refs["run"][0])
    summary = {"seed": a.seed, "seconds": round(time.monotonic() - t0, 1), "config": "tests/faults/faults.yaml",
               "reference_seconds": {k: round(v[1], 2) for k, v in refs.items()}, "cases": s.cases}
    (work / "results.json").write_text(json.dumps(summary, indent=2) + "\n")
    bad = [c for c in s.cases if not c["ok"]]
    print(f"fault_suite: {len(s.cases)} cases, {len(bad)} failed, {summary['seconds']} s -> {work / 'results.json'}")
    for c in bad:
        print(f"  FAILED {c['case']}: {c['outcome']}, resume exit {c['resume_exit']}, differences {c['differences']}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
