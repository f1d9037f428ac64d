# the lock planner's usage cost (issue 12, §3) at three times icy_hill.yaml's
# 0.1: a lock that must buy at least 0.3 of predicted traction deficit a step.
# Not 1.0: the deficit is a share of the demand (0-1 a step), so at a cost of
# 1.0 a lock can never pay, the planner never locks, and its drives repeat the
# main run's never-locking ones (lock use 0.00 on every hill when run so).
# Re-drives only: the cost is a planner setting, the networks are the main run's.
include: ../icy_hill.yaml
name: ablation_lock_cost_high
plan:
  lock_stage:
    rewards: [{term: slip, event: traction_deficit, weight: 1.0}, {term: lock_usage, weight: 0.3}]
experiment:
  compare_with: icy_hill   # the report pairs each planner with the main run's, start by start
  models_from: icy_hill
  paper: ""
  drive_fractions: []
  references: []
  model_locks: [policy]   # never locking would repeat the main run's drives: the cost prices the lock alone
  about: >-
    Ablation of the icy hill's lock price: the main run's networks (every model, its three training seeds, 100 %
    of the data) re-driven with the lock stage's usage cost at 0.3 a locked step instead of 0.1, each planner with
    its own lock network, 90 episodes of 60 s on the train hill and on each test hill from the main run's starts.
    No never-locking drives, no reference drivers and no fig. 9 of its own (the main run's are the comparison).
    The train hill chose every epoch; the test hills were only measured.
drive:
  frame_strips: 0
