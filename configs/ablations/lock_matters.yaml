# is the lock worth anything on the icy hills, before any learning? Drivers
# that steer straight for the goal lock never, always, or by the expert rule,
# on the train and test hills, and again with the ice's friction varied
# (mu 0.9 is the ice as grippy as dirt: the all-dirt control). Drives only:
# nothing is collected or trained.
#   build/tcva run configs/ablations/lock_matters.yaml
include: ../icy_hill.yaml
name: lock_matters
experiment:
  models: []
  paper: ""
  references: [never_lock, always_lock, expert_lock]
  friction_sweep: {terrain: ice, values: [0.1, 0.15, 0.2, 0.3, 0.9]}
  about: >-
    The lock-matters check of the icy-hill experiment (IV-F) and its ice-friction ablation: reference drivers only,
    steering towards the goal, with the lock never, always or by the expert rule. Every hill is measured;
    nothing here is trained or tuned.
drive:
  episodes: 90           # reference drivers are cheap: the paper's 90 per hill
  frame_strips: 0
