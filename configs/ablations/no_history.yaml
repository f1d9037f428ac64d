# no history network (issue 12, §3): both networks without the last 3
# images, everything else as configs/icy_hill.yaml. Retrains the networks on
# the same data (the data does not depend on the model: tcva run collects its
# own copy, with the same seeds, hence the same samples).
# Reduced: the trajectory-attention planner only, with its own lock network
# as in the main run, so it compares with the main run's
# trajectory-attention row at 100 % data.
#   build/tcva run configs/icy_hill.yaml && build/tcva run configs/ablations/no_history.yaml
include: ../icy_hill.yaml
name: ablation_no_history
model: {history: 0}
lock_model: {history: 0}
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
    What the 3-image history network is worth: the icy-hill experiment retrained with model.history 0 and lock_model.history 0 (no history network in either), everything else as the main run (same data seeds). Reduced to the trajectory-attention planner with its own lock network, as in the main run; compare with the main run's trajectory-attention row at 100 % data. The train hill chose every epoch; the test hills were only measured.
