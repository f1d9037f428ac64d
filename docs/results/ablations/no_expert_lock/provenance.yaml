tcva_version: 0.1.0
build_commit: 0d7b50c296f7
source_commit: 228b057ef1ab
config_file: configs/ablations/no_expert_lock.yaml
config_digest: c6b368f7beab946d
