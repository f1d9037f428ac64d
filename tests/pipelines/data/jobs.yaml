# the run that tests/pipelines/jobs_test.sh and tests/cluster/slurm_test.sh
# cut into jobs: the fault suite's tiny run (worlds, collect, inspect, train,
# evaluate, drive, tune, report), two shards per collect job, one episode per
# drive job (so that drives have blocks and merges), one thread a process,
# and claims that go stale after 3 s without a heartbeat
include: ../../faults/faults.yaml
name: jobs
threads: 1
cluster:
  collect_shards: 2
  drive_episodes: 1
  stale_after: 3
  small: {cpus: 1, memory_mb: 500, minutes: 10}
  collect: {cpus: 1, memory_mb: 1000, minutes: 10}
  train: {cpus: 1, memory_mb: 1000, minutes: 10}
  evaluate: {cpus: 1, memory_mb: 1000, minutes: 10}
  drive: {cpus: 1, memory_mb: 1000, minutes: 10}
  tune: {cpus: 1, memory_mb: 1000, minutes: 10}
