# issue 27's lock on the development hill, before any run at power: does a
# lock network trained on its own randomised data (lock_data) to predict the
# traction deficit lock where locking helps, and does the two-stage planner
# with it beat the same steering network never locking? The train hill only
# (it trains the networks and is the development world; the test hills are
# not driven or collected here), one planner, its lock rules beside the
# scripted drivers, on shared starts.
#   build/tcva run configs/ablations/lock_deficit_dev.yaml
include: ../icy_hill.yaml
name: lock_deficit_dev
collect:
  worlds: [train]
train:
  test_world: ""
experiment:
  paper: ""
  models: [trajectory_attention]
  fractions: []
  drive_fractions: []
  overlays: 0
  drive_worlds: [train]
  world_groups: [{name: train, worlds: [train]}]
  model_locks: [policy, off, on]
  references: [never_lock, always_lock, expert_lock]
  about: >-
    A development check of issue 27's lock on the train hill only: the trajectory-attention steering network and
    its own lock network (H = 2, the traction deficit, trained on lock_data, where the lock is a fair coin every
    step), driven two-stage (policy), never locked (off) and always locked (on), beside the scripted drivers, 24
    episodes of 60 s from shared starts. One training seed, 3 epochs, 72,000 steering and 36,000 lock samples. The
    train hill is where the networks were trained and epochs chosen: nothing here measures generalisation.
drive:
  frame_strips: 1
