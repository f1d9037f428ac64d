# the lock planner's usage cost (issue 12, §3) at ten times icy_hill.yaml's
# 0.1: a lock that must buy a lot of predicted traction deficit. Re-drives only.
include: ../icy_hill.yaml
name: ablation_lock_cost_high
plan:
  lock_stage:
    rewards: [{term: slip, event: traction_deficit, weight: 1.0}, {term: lock_usage, weight: 1.0}]
experiment:
  models_from: icy_hill
  paper: ""
  drive_fractions: []
  references: []
  model_locks: [policy]   # never locking would repeat the main run's drives: the cost prices the lock alone
drive:
  frame_strips: 0
