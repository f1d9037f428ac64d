tcva_version: 0.1.0
build_commit: 0cdda2ded31b
source_commit: 0cdda2ded31b
config_file: configs/ablations/toy_swap_self_attention_ground.yaml
config_digest: bbd04783a645fd97
