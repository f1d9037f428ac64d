# lock_deficit_dev on a slicker train hill (ice friction 0.05, lock_deficit_dev's
# 0.15; icy_hill.yaml took 0.05 from this): lock_deficit_dev_ice found the lock worth +23 route points to the
# learned planner's steering there (always against never locked) and nothing
# at 0.15. Trained and driven on this hill, does the lock network learn to
# lock where it helps, and does the two-stage planner beat the same steering
# never locking? A development world: the test hills are neither collected
# nor driven.
#   build/tcva run configs/ablations/lock_deficit_dev_slick.yaml
include: lock_deficit_dev.yaml
name: lock_deficit_dev_slick
worlds:
  - name: train
    generate:
      generator: hill
      seed: 21
      cell: 0.25
      hills: {amplitude: 0.6, wavelength: 30}
      classes:
        - name: dirt
          friction: 0.9
          roughness_amplitude: 0.01
          appearance: {color: [0.42, 0.33, 0.24], pattern: noise, scale: 1.0, contrast: 0.25}
        - name: ice
          friction: 0.05   # lock_deficit_dev: 0.15
          appearance: {color: [0.80, 0.86, 0.92], pattern: noise, scale: 2.0, contrast: 0.08}
      hill:
        size: 190
        height: 12
        radius: 45
        patch_wavelength: 1.5
        fractions: [1.0, 0.0]       # at the base: dirt
        fractions_top: [0.4, 0.6]   # on top: 60 % ice
        tree_density: 6
        rock_density: 5
        spawn_r_min: 72
        spawn_r_max: 82
experiment:
  about: >-
    A development check of issue 27's lock on a slicker copy of the train hill (ice friction 0.05 instead of
    0.15, everything else the same): the trajectory-attention steering network and its own lock network (H = 2,
    the traction deficit, trained on lock_data, the lock a fair coin every step), driven two-stage (policy), never
    locked (off) and always locked (on), beside the scripted drivers, 24 episodes of 60 s from shared starts.
    One training seed, 3 epochs, 72,000 steering and 36,000 lock samples. Nothing here measures generalisation.
