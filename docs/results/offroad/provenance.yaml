tcva_version: 0.1.0
build_commit: fdfcafc99882
source_commit: fdfcafc99882
config_file: configs/offroad.yaml
config_digest: 54e43a5733cf03bd
