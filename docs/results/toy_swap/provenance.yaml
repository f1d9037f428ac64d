tcva_version: 0.1.0
build_commit: c598c85679d2
source_commit: c598c85679d2
config_file: configs/toy_swap.yaml
config_digest: 60bb5ff7af689fa5
