tcva_version: 0.1.0
build_commit: c598c85679d2
source_commit: c598c85679d2
config_file: configs/ablations/toy_swap_no_attention_ground.yaml
config_digest: 76b810acbae5d68c
