tcva_version: 0.1.0
build_commit: 8d0d14b0cf4f
source_commit: 9f2a35c3104b
config_file: configs/ablations/lock_cost_high.yaml
config_digest: 7bcf68b9e353a02f
