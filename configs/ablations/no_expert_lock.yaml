# steering data collected without the expert lock (issue 12, §3): the lock
# switches at random during collection, so the steering network rarely sees
# the lock engaged where it is needed. Retrains (new data).
# Reduced: the trajectory-attention planner only, with its own lock network
# as in the main run (trained on lock_data, which this ablation leaves as it is).
#   build/tcva run configs/icy_hill.yaml && build/tcva run configs/ablations/no_expert_lock.yaml
include: ../icy_hill.yaml
name: ablation_no_expert_lock
collect:
  exploration:
    lock: {mode: random, switch_prob: 0.1, random_share: 0}
experiment:
  compare_with: icy_hill   # the report pairs each planner with the main run's, start by start
  paper: ""
  models: [trajectory_attention]
  fractions: []
  drive_fractions: []
  model_locks: [policy, off]   # its planner and the same steering never locking (the main run also drives always locking)
  references: []
  overlays: 0
  about: >-
    What the expert lock in the background of the data collection is worth: the icy-hill experiment with the lock switched at random during collection (switch probability 0.1 per step) instead of by the expert rule, everything else as the main run. Reduced to the trajectory-attention planner with its own lock network as in the main run (trained on the same lock_data, where the lock is a fair coin); compare with the main run's trajectory-attention row at 100 % data. The train hill chose every epoch; the test hills were only measured.
