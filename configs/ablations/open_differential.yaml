# open differentials only (issue 12, §3): the lock action removed from
# collection, training and planning, so the steering network learns the hill
# as an open buggy meets it. Retrains (new data, new networks): the main
# run's steering network was trained with the lock as an input.
include: ../icy_hill.yaml
name: ablation_open_differential
collect:
  exploration:
    lock: {mode: off, random_share: 0}
plan:
  lock: off
experiment:
  paper: ""
  fractions: []
  drive_fractions: []
