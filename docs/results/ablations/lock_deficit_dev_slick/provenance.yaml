tcva_version: 0.1.0
build_commit: e00f94f9ecbf
source_commit: e0e03d526c47
config_file: configs/ablations/lock_deficit_dev_slick.yaml
config_digest: f91f6e2767cc8988
