# ice friction x lock policy (issue 12, §3): the trained trajectory-attention
# planner of configs/icy_hill.yaml drives again in copies of every hill with
# the ice's friction changed, with its lock network (policy) and never locked,
# beside the drivers that steer straight for the goal and lock never, always or
# by the expert rule. Re-drives only: the models learned
# on the configured ice (icy_hill.yaml's mu, the unchanged hills), so this asks how a fixed
# planner copes with other ice, not what it would learn on it. The scripted
# reference drivers over the same sweep are configs/ablations/lock_matters.yaml.
# Reduced: one planner, two lock rules for it and 8 episodes per hill and
# training seed (with the main run's three seeds 24 train and 72 test episodes
# per point); lock_matters.yaml drives the scripted drivers 90 per hill.
#   build/tcva run configs/icy_hill.yaml && build/tcva run configs/ablations/ice_friction.yaml
include: ../icy_hill.yaml
name: ablation_ice_friction
experiment:
  models_from: icy_hill
  models: [trajectory_attention]
  paper: ""
  drive_fractions: []
  references: [never_lock, always_lock, expert_lock]
  model_locks: [policy, off]
  friction_sweep: {terrain: ice, values: [0.1, 0.15, 0.2, 0.3]}   # and the hills' own 0.05; 0.2 is where lock_matters finds the lock's worth gone
  about: >-
    Ablation of the icy hill's ice: the main run's trajectory-attention networks (its three training seeds, 100 %
    of the data, each with its own lock network) re-driven with the lock network and never locking, beside the
    reference drivers, in copies of every hill whose ice has friction 0.1, 0.15, 0.2 or 0.3 instead of 0.05: 8
    episodes of 60 s per hill, value and seed from the main run's starts. The networks learned on the configured
    ice, so this asks how a fixed planner copes with other ice, not what it would learn on it. The train hill
    chose every epoch; the test hills were only measured.
drive:
  episodes: 8
  frame_strips: 0
