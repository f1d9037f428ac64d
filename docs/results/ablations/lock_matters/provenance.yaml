tcva_version: 0.1.0
build_commit: 8d0d14b0cf4f
source_commit: 35ccf167fbfe
config_file: configs/ablations/lock_matters.yaml
config_digest: 39ab51bcedecea5f
