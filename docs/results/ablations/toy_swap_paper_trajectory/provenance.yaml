tcva_version: 0.1.0
build_commit: 0cdda2ded31b
source_commit: 0cdda2ded31b
config_file: configs/ablations/toy_swap_paper_trajectory.yaml
config_digest: c7822fef7462eee2
