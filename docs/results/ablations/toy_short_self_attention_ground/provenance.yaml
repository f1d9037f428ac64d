tcva_version: 0.1.0
build_commit: c50d35f36639
source_commit: 058a712a01a1
config_file: configs/ablations/toy_short_self_attention_ground.yaml
config_digest: 81e485386b2af67d
