# the fuzz targets' seed config (tests/fuzz): a valid config the config
# fuzzer's inputs include as base.yaml, and the source of the seed world and
# dataset (tests/fuzz/make_seeds.sh)
name: fuzz
seed: 3
worlds:
  - name: train
    generate:
      generator: trail
      seed: 5
      cell: 1.0
      classes:
        - {name: smooth, friction: 0.9, scenery: forest, appearance: {pattern: noise, scale: 1.5, contrast: 0.15}}
        - {name: rough, friction: 0.8, roughness_amplitude: 0.04, roughness_wavelength: 1.0, scenery: rocky}
      trail: {length: 20, width: 8, margin: 6, end_margin: 6, sections: [smooth, rough]}
  - name: test
    from: train
    swap_classes: [1, 0]
camera: {width: 16, height: 12}
collect: {samples: 8, shard_samples: 8, episode_seconds: 1, worlds: [train]}
model: {horizon: 4, hidden: 16}
train: {world: train, epochs: 1, batch: 8, threads: 1}
