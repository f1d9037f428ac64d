# ice friction x lock policy (issue 12, §3): the trained models of
# configs/icy_hill.yaml drive again in copies of every hill with the ice's
# friction changed, each with its lock network (policy), the expert rule,
# always and never locked, beside the reference drivers. Re-drives only: the
# models learned on the configured ice, so this asks how a fixed planner copes
# with other ice, not what it would learn on it.
#   build/tcva run configs/icy_hill.yaml && build/tcva run configs/ablations/ice_friction.yaml
include: ../icy_hill.yaml
name: ablation_ice_friction
experiment:
  models_from: icy_hill
  paper: ""
  drive_fractions: []
  model_locks: [policy, expert, on, off]
  friction_sweep: {terrain: ice, values: [0.05, 0.1, 0.2, 0.3]}
drive:
  frame_strips: 0
