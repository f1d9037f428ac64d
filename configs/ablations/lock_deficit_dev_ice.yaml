# lock_deficit_dev's networks re-driven on copies of the train hill with
# slicker ice (mu 0.1 and 0.05; the networks were trained at 0.15): does the
# lock matter to the learned planner where the ice leaves its steering no way
# round? Each lock rule of the same steering beside the scripted drivers, on
# the same starts. The train hill only (development).
#   build/tcva run configs/ablations/lock_deficit_dev.yaml && build/tcva run configs/ablations/lock_deficit_dev_ice.yaml
include: lock_deficit_dev.yaml
name: lock_deficit_dev_ice
experiment:
  models_from: lock_deficit_dev
  friction_sweep: {terrain: ice, values: [0.05, 0.1]}
  about: >-
    lock_deficit_dev's trajectory-attention networks re-driven on the train hill and on copies of it whose ice has
    friction 0.1 and 0.05 (trained at 0.15), two-stage (policy), never locked (off) and always locked (on), beside
    the scripted drivers, 24 episodes per world from shared starts. Development only.
drive:
  frame_strips: 0
