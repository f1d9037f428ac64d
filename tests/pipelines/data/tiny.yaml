# a tiny run for tests: a short trail and its swapped twin, one short drive each
name: tiny
seed: 3
worlds:
  - name: train
    generate:
      generator: trail
      seed: 5
      cell: 0.5
      classes:
        - {name: smooth, friction: 0.9, scenery: forest, appearance: {pattern: noise, scale: 1.5, contrast: 0.15}}
        - {name: rough, friction: 0.8, roughness_amplitude: 0.04, roughness_wavelength: 1.0, scenery: rocky,
           appearance: {pattern: cobble, scale: 0.35, contrast: 0.45}}
      trail: {length: 40, width: 10, margin: 6, end_margin: 6, sections: [smooth, rough]}
  - name: test
    from: train
    swap_classes: [1, 0]
collect:
  samples: 60
  shard_samples: 25
  episode_seconds: 5
model: {horizon: 4, hidden: 16}
train: {world: train, test_world: test, epochs: 1, batch: 8, threads: 1}
experiment: {models: [trajectory_attention], overlays: 2}
