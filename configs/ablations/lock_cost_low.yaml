# the lock planner's usage cost (issue 12, §3) at a tenth of icy_hill.yaml's
# 0.1: how much more it locks and what that buys in route (compare with
# lock_cost_high.yaml and the main run). Re-drives only: the cost is a
# planner setting, the networks are the main run's.
include: ../icy_hill.yaml
name: ablation_lock_cost_low
plan:
  lock_stage:
    rewards: [{term: slip, event: traction_deficit, weight: 1.0}, {term: lock_usage, weight: 0.01}]
experiment:
  compare_with: icy_hill   # the report pairs each planner with the main run's, start by start
  models_from: icy_hill
  paper: ""
  drive_fractions: []
  references: []
  model_locks: [policy]   # never locking would repeat the main run's drives: the cost prices the lock alone
  about: >-
    Ablation of the icy hill's lock price: the main run's networks (every model, its three training seeds, 100 %
    of the data) re-driven with the lock stage's usage cost at 0.01 a locked step instead of 0.1, each planner with
    its own lock network, 90 episodes of 60 s on the train hill and on each test hill from the main run's starts.
    No never-locking drives, no reference drivers and no fig. 9 of its own (the main run's are the comparison).
    The train hill chose every epoch; the test hills were only measured.
drive:
  frame_strips: 0
