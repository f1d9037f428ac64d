tcva_version: 0.1.0
build_commit: c598c85679d2
source_commit: c598c85679d2
config_file: configs/ablations/toy_swap_self_attention_ground.yaml
config_digest: efc610ea3ded67ae
