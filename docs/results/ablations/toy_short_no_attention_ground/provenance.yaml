tcva_version: 0.1.0
build_commit: 0cdda2ded31b
source_commit: 0cdda2ded31b
config_file: configs/ablations/toy_short_no_attention_ground.yaml
config_digest: d900101220978d4a
