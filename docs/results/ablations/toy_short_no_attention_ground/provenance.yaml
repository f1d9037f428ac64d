tcva_version: 0.1.0
build_commit: c50d35f36639
source_commit: c50d35f36639
config_file: configs/ablations/toy_short_no_attention_ground.yaml
config_digest: ce37b1c4b9acbc4b
