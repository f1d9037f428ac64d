tcva_version: 0.1.0
build_commit: 8d0d14b0cf4f
source_commit: fb4dc7a427f2
config_file: configs/ablations/lock_cost_low.yaml
config_digest: 5434faccfaf1e9d9
