# open differentials only (issue 12, §3): the lock action removed from
# collection, training and planning, so the steering network learns the hill
# as an open buggy meets it. Retrains (new data, new networks): the main
# run's steering network was trained with the lock as an input.
# Reduced: the trajectory-attention planner only (no lock network: plan.lock off).
#   build/tcva run configs/icy_hill.yaml && build/tcva run configs/ablations/open_differential.yaml
include: ../icy_hill.yaml
name: ablation_open_differential
collect:
  exploration:
    lock: {mode: off, random_share: 0}
plan:
  lock: off
experiment:
  compare_with: icy_hill   # the report pairs each planner with the main run's, start by start
  model_locks: [policy]   # the policy is off: a second, never-locking drive would repeat it
  paper: ""
  models: [trajectory_attention]
  fractions: []
  drive_fractions: []
  references: []
  overlays: 0
  about: >-
    What the lock is worth to a learned planner: the icy-hill experiment with the lock action removed from collection, training and planning (open differentials throughout), everything else as the main run. Reduced to the trajectory-attention planner; compare with the main run's trajectory-attention row at 100 % data and with its never-lock reference driver. The train hill chose every epoch; the test hills were only measured.
