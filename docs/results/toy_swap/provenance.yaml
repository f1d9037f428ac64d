tcva_version: 0.1.0
build_commit: 0cdda2ded31b
source_commit: 0cdda2ded31b
config_file: configs/toy_swap.yaml
config_digest: 5f9e11b1d83d5d1c
