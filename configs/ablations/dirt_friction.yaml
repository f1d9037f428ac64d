# dirt friction varied (issue 12, §3): the trained models of
# configs/icy_hill.yaml and the reference drivers in copies of every hill
# whose dirt is less grippy. Re-drives only.
#   build/tcva run configs/ablations/dirt_friction.yaml   (after configs/icy_hill.yaml)
include: ../icy_hill.yaml
name: ablation_dirt_friction
experiment:
  models_from: icy_hill
  paper: ""
  drive_fractions: []
  friction_sweep: {terrain: dirt, values: [0.4, 0.6]}
drive:
  frame_strips: 0
