tcva_version: 0.1.0
build_commit: 0cdda2ded31b
source_commit: 0cdda2ded31b
config_file: configs/toy_short.yaml
config_digest: abd7f071799e108b
