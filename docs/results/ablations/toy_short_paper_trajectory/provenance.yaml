tcva_version: 0.1.0
build_commit: 8f8c0c734a61
source_commit: 8f8c0c734a61
config_file: configs/ablations/toy_short_paper_trajectory.yaml
config_digest: 15f1d74609161819
