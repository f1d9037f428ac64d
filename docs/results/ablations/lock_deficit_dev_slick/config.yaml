name: lock_deficit_dev_slick
seed: 1
threads: 0
worlds:
  - name: train
    from: ""
    swap_classes: []
    reseed: ~
    generate:
      generator: hill
      seed: 21
      cell: 0.25
      classes:
        - name: dirt
          friction: 0.9
          roughness_amplitude: 0.01
          roughness_wavelength: 0.8
          scenery: none
          appearance:
            color: [0.42, 0.33, 0.24]
            pattern: noise
            scale: 1.0
            contrast: 0.25
        - name: ice
          friction: 0.05
          roughness_amplitude: 0.0
          roughness_wavelength: 0.8
          scenery: none
          appearance:
            color: [0.8, 0.86, 0.92]
            pattern: noise
            scale: 2.0
            contrast: 0.08
      hills:
        amplitude: 0.6
        wavelength: 30.0
        octaves: 3
      trail:
        length: 150.0
        width: 20.0
        margin: 25.0
        end_margin: 20.0
        sections: [smooth, rough, smooth]
        section_length: [0.0, 0.0]
        tree_spacing: 4.0
        canopy_spacing: 5.0
        canopy_height: 5.5
        outcrop_spacing: 9.0
        foliage_spacing: 2.5
      patches:
        size: 190.0
        patch_wavelength: 30.0
        fractions: []
        tree_density: 8.0
        rock_density: 6.0
        foliage_density: 30.0
        outcrop_density: 4.0
        scenery_correlation: 0.0
        border: 0.0
        border_spacing: 1.6
      hill:
        size: 190.0
        height: 12.0
        radius: 45.0
        patch_wavelength: 1.5
        fractions: [1.0, 0.0]
        fractions_top: [0.4, 0.6]
        tree_density: 6.0
        rock_density: 5.0
        rock_radius_min: 0.6
        rock_radius_max: 1.6
        spawn_r_min: 72.0
        spawn_r_max: 82.0
      palette:
        trunk: [0.24, 0.16, 0.09]
        canopy: [0.09, 0.25, 0.07]
        canopy_shape: 0.85
        rock: [0.33, 0.32, 0.3]
        scenery_canopy: [0.08, 0.24, 0.06]
        foliage: [0.14, 0.34, 0.1]
        outcrop: [0.36, 0.31, 0.26]
        sky_zenith: [0.33, 0.52, 0.82]
        sky_horizon: [0.74, 0.8, 0.86]
    palette: ~
vehicle:
  mass: 10.0
  length: 0.8
  width: 0.45
  height: 0.18
  com_drop: 0.04
  wheelbase: 0.56
  track: 0.44
  wheel_radius: 0.1
  connection_height: -0.04
  suspension:
    rest_length: 0.1
    stiffness: 45.0
    damping_compression: 2.4
    damping_relaxation: 3.4
    max_travel: 0.08
    max_force: 800.0
    roll_influence: 0.25
  max_steer_deg: 28.0
  steer_rate_deg: 360.0
  drive: awd
  differential: open
  max_drive_force: 60.0
  no_load_speed: 2.7
  rolling_resistance: 0.05
  drag: 0.05
  lock_coupling: 150.0
  obstacle_friction: 0.8
sim:
  physics_rate: 120.0
  control_rate: 4.0
  settle_time: 0.5
  sensors:
    stuck_speed: 0.3
    stuck_time: 1.5
    stuck_throttle: 0.1
    slip_margin: 0.05
    slip_skid_threshold: 0.1
    slip_min_fraction: 0.25
    turbulence_rate_weight: 1.0
    turbulence_bins: [1.5, 4.0]
    flip_angle_deg: 70.0
camera:
  width: 96
  height: 72
  hfov_deg: 90.0
  near: 0.05
  far: 120.0
  mount:
    x: 0.2
    y: 0.0
    z: 0.25
    pitch_deg: 10.0
    yaw_deg: 0.0
    roll_deg: 0.0
render:
  fog_start: 30.0
  fog_end: 80.0
  sun_direction: [0.45, 0.3, 0.84]
  ambient: 0.5
  diffuse: 0.6
  chunk_cells: 32
  lod_distances: [2.0, 6.0, 14.0, 30.0]
  anisotropy: 1
  threads: 0
collect:
  worlds: [train]
  samples: 72000
  shard_samples: 1000
  episode_seconds: 60.0
  compression: 1
  exploration:
    steering:
      mode: hold
      hold_steps: 3
      ou_theta: 1.5
      ou_sigma: 1.2
    throttle:
      mode: constant
      value: 1.0
      target_speed: 6.9
      gain: 0.5
    lock:
      mode: expert
      switch_prob: 0.1
      expert_hold_steps: 4
      random_share: 0.2
model:
  type: trajectory_attention
  horizon: 16
  hidden: 64
  action_embedding: 16
  image_embedding: 128
  events:
    - name: collision
      weight: 1.0
      positive_weight: 1.0
    - name: stuck
      weight: 1.0
      positive_weight: 1.0
    - name: terrain
      weight: 0.5
      positive_weight: 1.0
    - name: delta_position
      weight: 0.5
      positive_weight: 1.0
  sigma_max: 3.0
  ground_z: -0.19
  upper_init_from_image: true
  max_sky_fraction: 1.0
  feature_stride: 8
  cells_at_receptive_fields: true
  attention_weight: 1.0
  trajectory:
    image_init: none
    sigma: footprint_cap
    footprint: 0.45
    mask_cutoff: 0.005
    max_sky_fraction: 0.0
  history: 3
  history_hidden: 256
lock_model:
  type: trajectory_attention
  horizon: 2
  hidden: 64
  action_embedding: 16
  image_embedding: 128
  events:
    - name: traction_deficit
      weight: 1.0
      positive_weight: 1.0
  sigma_max: 3.0
  ground_z: -0.19
  upper_init_from_image: true
  max_sky_fraction: 1.0
  feature_stride: 8
  cells_at_receptive_fields: true
  attention_weight: 1.0
  trajectory:
    image_init: none
    sigma: footprint_cap
    footprint: 0.45
    mask_cutoff: 0.005
    max_sky_fraction: 0.0
  history: 3
  history_hidden: 256
lock_data:
  samples: 36000
  lock:
    mode: random
    switch_prob: 0.5
    expert_hold_steps: 4
    random_share: 0.0
train:
  world: train
  test_world: ""
  batch: 32
  epochs: 3
  learning_rate: 0.001
  weight_decay: 1e-04
  weight_decay_no_attention: 5e-04
  validation_fraction: 0.2
  fraction: 1.0
  patience: 0
  threads: 0
  test_every: 1
  test_samples: 4000
  precision: auto
  seed: 1
experiment:
  models: [trajectory_attention]
  seeds: [1]
  overlays: 0
  paper: ""
  about: "A development check of issue 27's lock on a slicker copy of the train hill (ice friction 0.05 instead of 0.15, everything else the same): the trajectory-attention steering network and its own lock network (H = 2, the traction deficit, trained on lock_data, the lock a fair coin every step), driven two-stage (policy), never locked (off) and always locked (on), beside the scripted drivers, 24 episodes of 60 s from shared starts. One training seed, 3 epochs, 72,000 steering and 36,000 lock samples. Nothing here measures generalisation."
  fractions: []
  fraction_seeds: [1]
  drive_worlds: [train]
  drive_seeds: [1]
  references: [never_lock, always_lock, expert_lock]
  tune: false
  drive_fractions: []
  model_locks: [policy, off, on]
  lock_networks: each
  lock_network_type: ""
  world_groups:
    - name: train
      worlds: [train]
  friction_sweep:
    terrain: ""
    values: []
  models_from: ""
  compare_with: ""
plan:
  cem:
    samples: 256
    iterations: 2
    elite_fraction: 0.05
    init_std: 0.5
    min_std: 0.02
    smoothing: 0.0
    lock_init_prob: 0.5
    lock_min_prob: 0.02
    warm_start: true
  rewards:
    - term: hill
      weight: 1.0
      event: delta_position
      hazards: [collision, stuck]
  steer_min: -1.0
  steer_max: 1.0
  lock: two_stage
  lock_stage:
    cem:
      samples: 64
      iterations: 2
      elite_fraction: 0.1
      init_std: 0.5
      min_std: 0.02
      smoothing: 0.0
      lock_init_prob: 0.5
      lock_min_prob: 0.02
      warm_start: false
    rewards:
      - term: slip
        weight: 1.0
        event: traction_deficit
        hazards: [collision]
      - term: lock_usage
        weight: 0.1
        event: ""
        hazards: [collision]
  top_rollouts: 5
drive:
  world: train
  episodes: 24
  seeds: []
  seconds: 60.0
  policy: planner
  lock: policy
  goal_gain: 1.5
  frame_strips: 1
  strip_frames: 8
  strip_every: 6
tune:
  algorithm: LN_BOBYQA
  parameters:
    - name: samples
      lo: 64.0
      hi: 2048.0
    - name: elite_fraction
      lo: 0.01
      hi: 0.3
    - name: init_std
      lo: 0.1
      hi: 1.5
  evaluations: 20
  world: train
  seeds: [1, 2, 3]
  seconds: 15.0
  budget_ms: 0.0
  penalty_per_ms: 0.0
cluster:
  collect_shards: 8
  drive_episodes: 0
  stale_after: 120.0
  partition: ""
  small:
    cpus: 1
    memory_mb: 4000
    minutes: 60
  collect:
    cpus: 2
    memory_mb: 8000
    minutes: 240
  train:
    cpus: 2
    memory_mb: 8000
    minutes: 480
  evaluate:
    cpus: 2
    memory_mb: 8000
    minutes: 60
  drive:
    cpus: 2
    memory_mb: 8000
    minutes: 240
  tune:
    cpus: 2
    memory_mb: 8000
    minutes: 480
