tcva_version: 0.1.0
build_commit: 8d0d14b0cf4f
source_commit: fb4dc7a427f2
config_file: configs/icy_hill.yaml
config_digest: 65adf02dc9040664
