tcva_version: 0.1.0
build_commit: 29a8922e4f67
source_commit: 29a8922e4f67
config_file: configs/ablations/toy_short_self_attention_ground.yaml
config_digest: 81e485386b2af67d
