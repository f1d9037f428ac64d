# steering data collected without the expert lock (issue 12, §3): the lock
# switches at random during collection, so the steering network rarely sees
# the lock engaged where it is needed. Retrains (new data).
include: ../icy_hill.yaml
name: ablation_no_expert_lock
collect:
  exploration:
    lock: {mode: random, switch_prob: 0.1, random_share: 0}
experiment:
  paper: ""
  fractions: []
  drive_fractions: []
