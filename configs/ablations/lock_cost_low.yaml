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
  models_from: icy_hill
  paper: ""
  drive_fractions: []
  references: []
  model_locks: [policy]   # never locking would repeat the main run's drives: the cost prices the lock alone
drive:
  frame_strips: 0
