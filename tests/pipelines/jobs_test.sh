#!/usr/bin/env bash
# `tcva run` as independent jobs (tests/pipelines/data/jobs.yaml): the job
# list in dependency order; a job whose inputs are missing names them (exit 4);
# two and four processes racing over every job of one run folder, and the GNU
# parallel one-liner of docs/cluster.md, give the serial run's bytes
# (compare_runs.py); a job killed mid-unit leaves a stale claim that the next
# process takes over, with the same result, and so does a job whose process
# stalls past the heartbeat's limit (which then publishes nothing); a drive cut into blocks of
# episodes writes what one uncut drive writes.
#   jobs_test.sh TCVA SOURCE_DIR WORK_DIR
set -euo pipefail
tcva=$1; src=$2; work=$3
cfg=$src/tests/pipelines/data/jobs.yaml
compare() { python3 "$src/tests/pipelines/compare_runs.py" "$@"; }
fail() { echo "jobs_test: $*"; exit 1; }
rm -rf "$work"; mkdir -p "$work"

# the serial run everything is compared with
"$tcva" run "$cfg" --runs "$work/serial" > "$work/serial.log" 2>&1 || { tail -20 "$work/serial.log"; fail "the serial run failed"; }
serial=$work/serial/jobs

# the list: five tab-separated columns, every need listed before it, all todo on a new folder; --json the same jobs
"$tcva" run "$cfg" --runs "$work/race2" --list-jobs > "$work/jobs.tsv"
"$tcva" run "$cfg" --runs "$work/race2" --list-jobs --json > "$work/jobs.json"
python3 - "$work/jobs.tsv" "$work/jobs.json" <<'EOF' || fail "the job list is not in dependency order"
import json, sys
seen, rows = set(), [l.rstrip("\n").split("\t") for l in open(sys.argv[1])]
for r in rows:
    assert len(r) == 5, r
    jid, phase, deps, state, cmd = r
    assert state == "todo", r
    assert cmd.endswith(" --job " + jid), r
    for d in ([] if deps == "-" else deps.split(",")):
        assert d in seen, f"{jid} needs {d}, listed later"
    seen.add(jid)
j = json.load(open(sys.argv[2]))
assert [x["id"] for x in j["jobs"]] == [r[0] for r in rows]
assert all(x["resources"]["cpus"] >= 1 for x in j["jobs"])
kinds = {r[1] for r in rows}
assert {"collect", "train", "evaluate", "drive", "drive_merge", "tune", "tuned_drive", "report"} <= kinds, kinds
EOF
cut -f1 "$work/jobs.tsv" > "$work/ids"
# the serial run's list: every job done
"$tcva" run "$cfg" --runs "$work/serial" --list-jobs | cut -f4 | sort -u | grep -qx done || fail "the serial run's jobs are not all done"
if "$tcva" run "$cfg" --runs "$work/serial" --list-jobs | cut -f4 | grep -vqx done; then fail "a job of the serial run is not done"; fi

# a job whose inputs are missing says which, and exits 4
set +e
"$tcva" run "$cfg" --runs "$work/notready" --job train_trajectory_attention_seed1 > "$work/notready.log" 2>&1
rc=$?
set -e
[ "$rc" -eq 4 ] || { cat "$work/notready.log"; fail "a job without its inputs exited $rc, not 4"; }
grep -q "job train_trajectory_attention_seed1 needs collect first" "$work/notready.log" || fail "the missing input is not named"
grep -q "no job 'nonesuch'" <("$tcva" run "$cfg" --runs "$work/notready" --job nonesuch 2>&1) || fail "an unknown job is not refused"

# N processes racing: each walks every job in order (the others' jobs are
# skipped when done, waited for while in hand)
race() {
  local n=$1 dir=$work/race$1 pids=()
  for k in $(seq "$n"); do
    (while read -r id; do "$tcva" run "$cfg" --runs "$dir" --job "$id" --wait || exit 1; done < "$work/ids") > "$dir.$k.log" 2>&1 &
    pids+=($!)
  done
  for p in "${pids[@]}"; do wait "$p" || { tail -20 "$dir".*.log; fail "a process of the $n-way race failed"; }; done
  compare "$serial" "$dir/jobs" || fail "$n racing processes did not give the serial run's results"
  # every job ran once: one "done in" per job over all the processes
  [ "$(cat "$dir".*.log | grep -c ': done in ')" -eq "$(wc -l < "$work/ids")" ] || fail "a job of the $n-way race ran twice"
}
race 2
race 4

# the one-liner of docs/cluster.md: GNU parallel over the list, torch threads from the job count
jobs=2
threads=$(( $(nproc) / jobs )); [ "$threads" -ge 1 ] || threads=1
"$tcva" run "$cfg" --runs "$work/parallel" --list-jobs | cut -f1 \
  | parallel -j"$jobs" --halt now,fail=1 "$tcva" run "$cfg" --runs "$work/parallel" --set threads=1 --job {} --wait \
  > "$work/parallel.log" 2>&1 || { tail -20 "$work/parallel.log"; fail "the GNU parallel run failed"; }
compare "$serial" "$work/parallel/jobs" || fail "the GNU parallel run did not give the serial run's results"

# the jobs before the training in run folder $1, then the training started in
# the background (pid in $victim, log $1.victim.log) and caught once it has its claim
victim_train() {
  local dir=$1 id
  while read -r id; do
    [ "$id" = train_trajectory_attention_seed1 ] && break
    "$tcva" run "$cfg" --runs "$dir" --job "$id" > /dev/null 2>&1 || fail "job $id failed before the training"
  done < "$work/ids"
  claim=$dir/jobs/stages/train_trajectory_attention_seed1.claim
  "$tcva" run "$cfg" --runs "$dir" --job train_trajectory_attention_seed1 > "$dir.victim.log" 2>&1 &
  victim=$!
  for _ in $(seq 3000); do [ -e "$claim" ] && break; sleep 0.01; done
}

# a job killed mid-unit: its claim is stale (its process is gone) and the next process takes it over
k=$work/kill
victim_train "$k"
kill -9 "$victim"; wait "$victim" 2>/dev/null || true
[ -e "$claim" ] || fail "the killed job left no claim"
[ ! -e "$k/jobs/stages/train_trajectory_attention_seed1.done" ] || fail "the job finished before it was killed: the test proves nothing"
grep -q "pid: $victim" "$claim" || fail "the claim does not name the killed process"
"$tcva" run "$cfg" --runs "$k" --job train_trajectory_attention_seed1 > "$k.takeover.log" 2>&1 || fail "the next process failed"
grep -q "took over a stale claim" "$k.takeover.log" || { cat "$k.takeover.log"; fail "the stale claim was not taken over"; }
[ ! -e "$claim" ] || fail "the claim stayed after the job"
"$tcva" run "$cfg" --runs "$k" --job train_trajectory_attention_seed1 2>&1 | grep -q "up to date, skipped" || fail "a done job was not skipped"
"$tcva" run "$cfg" --runs "$k" > "$k.rest.log" 2>&1 || fail "the rest of the killed run failed"
compare "$serial" "$k/jobs" || fail "the run whose job was killed and taken over differs from the serial run"

# a job whose process stalls (SIGSTOP): its heartbeat stops, after 3 s the
# next process takes the claim over and does the job; the stalled one, let
# go on, finds its claim gone and publishes nothing
st=$work/stall
victim_train "$st"
kill -STOP "$victim"
[ ! -e "$st/jobs/stages/train_trajectory_attention_seed1.done" ] || { kill -9 "$victim"; fail "the job finished before it stalled"; }
"$tcva" run "$cfg" --runs "$st" --job train_trajectory_attention_seed1 > "$st.takeover.log" 2>&1 || { kill -9 "$victim"; fail "the taker failed"; }
grep -q "took over a stale claim" "$st.takeover.log" || { kill -9 "$victim"; fail "the stalled job's claim was not taken over"; }
kill -CONT "$victim"
set +e; wait "$victim"; rc=$?; set -e
[ "$rc" -ne 0 ] || { cat "$st.victim.log"; fail "the stalled process went on as if it still had its claim"; }
grep -Eq "is no longer this process's|took its claim over" "$st.victim.log" || { cat "$st.victim.log"; fail "the stalled process did not say it lost its claim"; }
"$tcva" run "$cfg" --runs "$st" > "$st.rest.log" 2>&1 || fail "the rest of the stalled run failed"
compare "$serial" "$st/jobs" || fail "the run whose job stalled and was taken over differs from the serial run"

# a drive in one piece writes what the drive cut into one-episode blocks wrote
"$tcva" run "$cfg" --runs "$work/uncut" --set cluster.drive_episodes=0 > "$work/uncut.log" 2>&1 || fail "the uncut run failed"
compare --only drive --only tune --skip blocks "$serial" "$work/uncut/jobs" || fail "a drive cut into blocks differs from the drive in one piece"
[ -n "$(find "$serial/drive" -path '*/blocks/*.json')" ] || fail "the serial run's drives were not cut into blocks"
[ -z "$(find "$work/uncut/jobs/drive" -name blocks)" ] || fail "the uncut run cut its drives"
# cutting drives that were done in one piece redoes none of them
"$tcva" run "$cfg" --runs "$work/uncut" > "$work/uncut.cut.log" 2>&1 || fail "the uncut run, cut, failed"
if grep -q "job drive_.*: done in" "$work/uncut.cut.log"; then fail "cutting drives that were done redid them"; fi
# the comparison can fail: a changed weight is found
cp -r "$serial" "$work/changed"
f=$(find "$work/changed/models" -name model.pt | head -1)
printf 'x' >> "$f"
if compare "$serial" "$work/changed" > /dev/null; then fail "compare_runs.py missed a changed checkpoint"; fi
echo ok
