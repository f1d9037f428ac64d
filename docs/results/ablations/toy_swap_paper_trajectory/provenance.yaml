tcva_version: 0.1.0
build_commit: c598c85679d2
source_commit: c598c85679d2
config_file: configs/ablations/toy_swap_paper_trajectory.yaml
config_digest: 01df22a74768a3b3
