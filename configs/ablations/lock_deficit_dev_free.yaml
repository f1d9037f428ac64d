# lock_deficit_dev's networks re-driven with the lock free (lock_usage weight
# 0): the lock stage locks wherever its network predicts any lower deficit.
# Is there a benefit the lock network could buy at a lower price? The train
# hill only (development), the two-stage planner alone.
#   build/tcva run configs/ablations/lock_deficit_dev.yaml && build/tcva run configs/ablations/lock_deficit_dev_free.yaml
include: lock_deficit_dev.yaml
name: lock_deficit_dev_free
plan:
  lock_stage:
    rewards: [{term: slip, event: traction_deficit}, {term: lock_usage, weight: 0.0}]
experiment:
  models_from: lock_deficit_dev
  model_locks: [policy]
  references: []
  about: >-
    lock_deficit_dev's trajectory-attention networks re-driven on the train hill with the lock stage's usage price
    at 0 instead of 0.1: it locks wherever the lock network predicts a lower traction deficit. Same 24 starts.
    Development only.
drive:
  frame_strips: 0
