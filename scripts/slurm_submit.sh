#!/usr/bin/env bash
# Submits a tcva run to Slurm: one job array per phase of `tcva run --list-jobs`
# (worlds, collect, dataset, train, evaluate, drive, drive_merge, tune,
# tuned_drive, tuned_drive_merge, report), each array waiting for the one before
# with --dependency=afterok, each task `tcva run CONFIG --job ID --wait`, with
# the phase's cpus, memory and time from the config's `cluster:` section, and a
# log per task in <run>/logs/slurm/. Jobs already done are not submitted, so
# running it again after a failure resubmits only what failed (and what waited
# on it). The run folder must be on a filesystem every node sees (docs/cluster.md).
#
#   scripts/slurm_submit.sh CONFIG [--runs DIR] [--set KEY=VALUE ...] [--tcva PATH] [--wait] [-- SBATCH_ARGS ...]
#
#   --wait: stay until every submitted task has ended; exit 0 only if the report is done
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
usage() { sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
[ $# -ge 1 ] || usage
config=$(realpath "$1"); shift
[ -f "$config" ] || { echo "slurm_submit: no config file $config" >&2; exit 2; }
runs=runs; tcva=$here/build/tcva; wait_end=0; sets=(); extra=()
while [ $# -gt 0 ]; do
  case $1 in
    --runs) runs=$2; shift 2 ;;
    --set) sets+=(--set "$2"); shift 2 ;;
    --tcva) tcva=$2; shift 2 ;;
    --wait) wait_end=1; shift ;;
    --) shift; extra=("$@"); break ;;
    *) echo "slurm_submit: unknown argument '$1'" >&2; usage ;;
  esac
done
runs=$(realpath -m "$runs"); tcva=$(realpath "$tcva")
for cmd in sbatch squeue scancel; do
  command -v "$cmd" > /dev/null || { echo "slurm_submit: no $cmd on PATH (Debian: slurm-client)" >&2; exit 2; }
done

# the jobs, their states and each phase's resources
listing=$(mktemp); trap 'rm -f "$listing"' EXIT
"$tcva" run "$config" --runs "$runs" "${sets[@]}" --list-jobs --json > "$listing"
eval "$(python3 - "$listing" <<'PY'
import json, shlex, sys
j = json.load(open(sys.argv[1]))
print(f"run={shlex.quote(j['run'])}; name={shlex.quote(j['name'])}; partition={shlex.quote(j['partition'])}")
PY
)"
slurm=$run/slurm
mkdir -p "$slurm" "$run/logs/slurm"
prefix="tcva-$name-"

# a run already in the queue is not submitted twice. When a phase failed, the
# array after it waits on a dependency that can never be met
# (DependencyNeverSatisfied), and the arrays after that on it: the phases form
# one chain, so all of the run's pending arrays are cancelled, to be submitted anew
queued=$(squeue --me -h -o '%i %j %T %r' | awk -v p="$prefix" 'index($2, p) == 1')
if echo "$queued" | grep -q DependencyNeverSatisfied; then
  pending=$(echo "$queued" | awk '$3 == "PENDING" {print $1}' | sort -u)
  echo "slurm_submit: cancelling $(echo $pending | wc -w) jobs left waiting on a failed phase"
  scancel $pending
  queued=$(echo "$queued" | awk '$3 != "PENDING"')
fi
live=$(echo "$queued" | awk 'NF {print $1}')
if [ -n "$live" ]; then
  echo "slurm_submit: run '$name' is in the queue already (jobs $(echo $live | tr '\n' ' ')); scancel them first" >&2
  exit 2
fi

# one array per phase with jobs to do, in order
python3 - "$listing" "$slurm" <<'PY' > "$slurm/phases"
import json, sys
j = json.load(open(sys.argv[1]))
todo = {}
for x in j["jobs"]:
    if x["state"] != "done":
        todo.setdefault(x["phase"], (x["resources"], []))[1].append(x["id"])
for phase in j["phases"]:
    if phase in todo:
        r, ids = todo[phase]
        open(f"{sys.argv[2]}/{phase}.ids", "w").write("\n".join(ids) + "\n")
        print(phase, len(ids), r["cpus"], r["memory_mb"], r["minutes"])
PY
if [ ! -s "$slurm/phases" ]; then echo "slurm_submit: every job of run '$name' is done"; exit 0; fi

quoted_sets=""; [ ${#sets[@]} -gt 0 ] && quoted_sets=$(printf ' %q' "${sets[@]}")
dependency=""; submitted=()
while read -r phase n cpus mem minutes; do
  script=$slurm/$phase.sbatch
  cat > "$script" <<SH
#!/usr/bin/env bash
# task \$SLURM_ARRAY_TASK_ID of phase $phase: the job on that line of $phase.ids
set -euo pipefail
id=\$(sed -n "\$((SLURM_ARRAY_TASK_ID + 1))p" $(printf '%q' "$slurm/$phase.ids"))
exec $(printf '%q' "$tcva") run $(printf '%q' "$config") --runs $(printf '%q' "$runs")$quoted_sets --job "\$id" --wait
SH
  args=(--parsable --job-name="$prefix$phase" --array="0-$((n - 1))" --cpus-per-task="$cpus" --mem="$mem" --time="$minutes"
        --output="$run/logs/slurm/${phase}_%A_%a.out" --chdir="$run" --export=ALL)
  [ -n "$partition" ] && args+=(--partition="$partition")
  [ -n "$dependency" ] && args+=(--dependency="afterok:$dependency" --kill-on-invalid-dep=no)
  id=$(sbatch "${args[@]}" "${extra[@]}" "$script")
  id=${id%%;*}
  echo "slurm_submit: phase $phase: $n tasks, array job $id${dependency:+ after $dependency}"
  submitted+=("$id"); dependency=$id
done < "$slurm/phases"
printf '%s\n' "${submitted[@]}" > "$slurm/submitted"

if [ "$wait_end" = 1 ]; then
  while [ -n "$(squeue -h -j "$(IFS=,; echo "${submitted[*]}")" 2> /dev/null)" ]; do sleep 2; done
  state=$("$tcva" run "$config" --runs "$runs" "${sets[@]}" --list-jobs | awk -F'\t' '$1 == "report" {print $4}')
  [ "$state" = done ] || { echo "slurm_submit: the run ended without its report (logs in $run/logs/slurm/)" >&2; exit 1; }
  echo "slurm_submit: run '$name' is done"
fi
