tcva_version: 0.1.0
build_commit: cd5d6ff63e34
source_commit: cd5d6ff63e34
config_file: configs/toy_short.yaml
config_digest: 819d8b37d1d66450
