#!/usr/bin/env bash
# A real single-node Slurm (CTest label `cluster`): starts munge (unless it
# runs), slurmctld and slurmd on this host with state, spool and logs in a
# temporary folder; submits tests/pipelines/data/jobs.yaml with
# scripts/slurm_submit.sh, one job array per phase chained by afterok, with a
# tune task made to fail once; checks that the later phases were held, that the
# resubmission submits only the failed phase and those after it, and that the
# finished run folder equals a serial run's (compare_runs.py); then stops
# everything it started. Needs root (slurmd) and Debian's slurm-wlm and munge
# (scripts/setup.sh installs them).
#   slurm_test.sh TCVA SOURCE_DIR WORK_DIR
set -euo pipefail
tcva=$(realpath "$1"); src=$(realpath "$2"); work=$3
cfg=$src/tests/pipelines/data/jobs.yaml
fail() { echo "slurm_test: $*"; [ -n "${state:-}" ] && tail -5 "$state"/*.log 2>/dev/null; exit 1; }
[ "$(id -u)" -eq 0 ] || { echo "slurm_test: needs root to start slurmd; skipped"; exit 77; }
for cmd in slurmctld slurmd sbatch squeue sinfo munged parallel; do command -v "$cmd" > /dev/null || fail "no $cmd (scripts/setup.sh installs it)"; done
rm -rf "$work"; mkdir -p "$work"; work=$(realpath "$work")

# unix sockets live in the spool folder: a short path under /tmp
state=$(mktemp -d /tmp/tcva-slurm.XXXXXX)
started_munge=0
stop() {
  set +e
  [ -n "${SLURM_CONF:-}" ] && scancel --name=tcva-jobs-worlds,tcva-jobs-collect > /dev/null 2>&1
  for p in slurmd slurmctld; do [ -f "$state/$p.pid" ] && kill "$(cat "$state/$p.pid")" 2> /dev/null; done
  sleep 1
  for p in slurmd slurmctld; do [ -f "$state/$p.pid" ] && kill -9 "$(cat "$state/$p.pid")" 2> /dev/null; done
  [ "$started_munge" = 1 ] && kill "$(cat /run/munge/munged.pid)" 2> /dev/null
  cp "$state"/*.log "$work/" 2> /dev/null
  rm -rf "$state"
}
trap stop EXIT
trap 'exit 1' INT TERM

# munge: the node's authentication
if ! munge -n 2> /dev/null | unmunge > /dev/null 2>&1; then
  mkdir -p /run/munge && chown munge:munge /run/munge
  [ -s /etc/munge/munge.key ] || { mungekey --create && chown munge:munge /etc/munge/munge.key; }
  runuser -u munge -- /usr/sbin/munged
  started_munge=1
  for _ in $(seq 50); do munge -n 2> /dev/null | unmunge > /dev/null 2>&1 && break; sleep 0.1; done
  munge -n | unmunge > /dev/null || fail "munged did not start"
fi

# slurm.conf: this host as controller and only node, on two free ports
host=$(hostname -s)
read -r ctld_port d_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("", 0))
print(*[x.getsockname()[1] for x in s])')
mem=$(( $(awk '/MemTotal/ {print int($2 / 1024)}' /proc/meminfo) / 2 ))
mkdir -p "$state/ctld" "$state/spool"
cat > "$state/slurm.conf" <<EOF
ClusterName=tcvatest
SlurmctldHost=$host
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$state/ctld
SlurmdSpoolDir=$state/spool
SlurmctldPidFile=$state/slurmctld.pid
SlurmdPidFile=$state/slurmd.pid
SlurmctldLogFile=$state/slurmctld.log
SlurmdLogFile=$state/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
# pending jobs whose dependency was met start within a second or two, not at the next minute
SchedulerParameters=sched_interval=1,bf_interval=1,sched_min_interval=100000
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
MinJobAge=600
NodeName=$host CPUs=$(nproc) RealMemory=$mem State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$state/slurm.conf
slurmctld -c -i
slurmd -N "$host"
for _ in $(seq 100); do sinfo -h -o %t 2> /dev/null | grep -q idle && break; sleep 0.2; done
sinfo -h -o %t | grep -q idle || fail "the node did not come up: $(sinfo 2>&1 | tail -2)"

# a serial run to compare with
"$tcva" run "$cfg" --runs "$work/serial" > "$work/serial.log" 2>&1 || fail "the serial run failed"

# first submission: the tune task fails once (an injected failure), so the
# phases after it stay pending on a dependency that can never be met
flag=$work/fail_tune
touch "$flag"
cat > "$work/tcva_flaky" <<EOF
#!/usr/bin/env bash
for a in "\$@"; do
  if [[ \$a == tune_* && -e $flag ]]; then rm -f $flag; echo "slurm_test: an injected failure of \$a" >&2; exit 1; fi
done
exec $tcva "\$@"
EOF
chmod +x "$work/tcva_flaky"
t0=$(date +%s)
"$src/scripts/slurm_submit.sh" "$cfg" --runs "$work/runs" --tcva "$work/tcva_flaky" > "$work/submit1.log" 2>&1 || fail "the first submission failed: $(cat "$work/submit1.log")"
cat "$work/submit1.log"
grep -q "phase collect: 4 tasks" "$work/submit1.log" || fail "collect was not one array of 4 tasks"
# wait until the tune phase has failed and the rest is held
for _ in $(seq 600); do
  squeue -h -o %r | grep -q DependencyNeverSatisfied && break
  sleep 1
done
squeue -h -o '%j %r' | grep -q 'tcva-jobs-tuned_drive DependencyNeverSatisfied' || fail "the phases after the failed one are not held: $(squeue)"
[ ! -e "$work/runs/jobs/stages/report.done" ] || fail "the report ran after a failed phase"

# the resubmission: only the failed phase and those after it
"$src/scripts/slurm_submit.sh" "$cfg" --runs "$work/runs" --tcva "$work/tcva_flaky" --wait > "$work/submit2.log" 2>&1 \
  || fail "the resubmission failed: $(cat "$work/submit2.log"; tail -3 "$work"/runs/jobs/logs/slurm/*.out)"
cat "$work/submit2.log"
t1=$(date +%s)
grep -q "cancelling .* jobs left waiting on a failed phase" "$work/submit2.log" || fail "the held jobs were not cancelled"
if grep -qE "phase (worlds|collect|dataset|train|evaluate|drive|drive_merge):" "$work/submit2.log"; then fail "the resubmission redid a phase that had succeeded"; fi
grep -q "phase tune: 1 tasks" "$work/submit2.log" || fail "the failed tune task was not resubmitted"
grep -q "run 'jobs' is done" "$work/submit2.log" || fail "the run did not finish"
ls "$work/runs/jobs/logs/slurm/"collect_*_0.out > /dev/null || fail "no per-task logs in the run folder"

python3 "$src/tests/pipelines/compare_runs.py" "$work/serial/jobs" "$work/runs/jobs" || fail "the Slurm run differs from the serial run"
# nothing is left to submit
"$src/scripts/slurm_submit.sh" "$cfg" --runs "$work/runs" | grep -q "every job of run 'jobs' is done" || fail "a finished run was submitted again"
echo "slurm_test: ok ($((t1 - t0)) s from the first submission to the finished run)"
