# no history network (issue 12, §3): both networks without the last 3
# images, everything else as configs/icy_hill.yaml. Retrains the networks on
# the same data (the data does not depend on the model: a copy of the main
# run's data/ can be reused, but tcva run collects its own).
include: ../icy_hill.yaml
name: ablation_no_history
model: {history: 0}
lock_model: {history: 0}
experiment:
  paper: ""
  fractions: []
  drive_fractions: []
