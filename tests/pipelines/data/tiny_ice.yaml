# a small hill of fine dirt and ice patches for the lock tests: the wheels of
# an axle often stand on different ground, so the buggy slips on some steps
# and not on others
name: tiny_ice
seed: 4
worlds:
  - name: train
    generate:
      generator: hill
      seed: 9
      cell: 0.25
      classes:
        - {name: dirt, friction: 0.9, appearance: {pattern: noise, scale: 1.0, contrast: 0.25}}
        - {name: ice, friction: 0.15, appearance: {color: [0.80, 0.86, 0.92], pattern: noise, scale: 2.0, contrast: 0.08}}
      hill: {size: 50, height: 2, radius: 10, patch_wavelength: 1.5, fractions: [0.5, 0.5], tree_density: 0, rock_density: 0,
             spawn_r_min: 4, spawn_r_max: 14}
vehicle: {no_load_speed: 2.7}
sim: {physics_rate: 120, control_rate: 4}
camera: {width: 32, height: 24}
collect:
  samples: 600
  shard_samples: 300
  episode_seconds: 15
  exploration:
    steering: {mode: hold, hold_steps: 3}
    throttle: {mode: constant, value: 1.0}
    lock: {mode: expert, expert_hold_steps: 4}
lock_data: {samples: 600}
