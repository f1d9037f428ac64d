# Table II with issue 23's mast camera (0.8 m above the mount, pitched 14°,
# the toys' camera) instead of the low one (0.25 m, 10°). On the low camera
# trajectory attention's masks read ground on 2 of its 12 steps (the cells of
# the far steps see the horizon, which its ground-cell rule excludes), so the
# off-road run tests its constraint on the first ~5 m only. Here every model is
# retrained on the same exploration (collection is seeded by the world's name:
# the same actions and starts, other pictures) and drives default CEM on the
# same starts; no tuning, no fig. 6 and no reference policies (their drives do
# not read the camera). 3 seeds; an estimated 7-8 hours of both cores here.
#   build/tcva run configs/ablations/offroad_mast_camera.yaml
include: ../offroad.yaml
name: ablation_offroad_mast_camera
camera:
  mount: {x: 0.2, z: 0.8, pitch_deg: 14}
experiment:
  paper: ""
  fractions: []
  references: []
  tune: false
  overlays: 4
  about: >-
    Ablation of Table II's camera: the off-road experiment with the toys' mast camera (0.8 m, pitched 14°) for every
    model, everything else as configs/offroad.yaml (the same worlds, exploration actions, training, 3 seeds, 90
    episodes of 30 s per world from the same starts, default CEM). It asks whether trajectory attention's constraint
    pays once its far steps can read ground. The train world trains the models and chooses every epoch; the test
    world is only measured.
