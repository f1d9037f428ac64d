tcva_version: 0.1.0
build_commit: 8d0d14b0cf4f
source_commit: 0d7b50c296f7
config_file: configs/ablations/open_differential.yaml
config_digest: 94452f86f329d3f0
