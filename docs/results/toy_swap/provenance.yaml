tcva_version: 0.1.0
build_commit: 068023cb5f34
source_commit: 068023cb5f34
config_file: configs/toy_swap.yaml
config_digest: be946331832cf934
