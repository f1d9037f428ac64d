tcva_version: 0.1.0
build_commit: 0cdda2ded31b
source_commit: 0cdda2ded31b
config_file: configs/ablations/toy_short_paper_trajectory.yaml
config_digest: 7056d4821679806a
