tcva_version: 0.1.0
build_commit: 0d7b50c296f7
source_commit: c1555674f91d
config_file: configs/ablations/no_history.yaml
config_digest: 7fd247759a23313b
