tcva_version: 0.1.0
build_commit: e00f94f9ecbf
source_commit: e00f94f9ecbf
config_file: configs/ablations/lock_deficit_dev_free.yaml
config_digest: 652ee1608b7cd771
