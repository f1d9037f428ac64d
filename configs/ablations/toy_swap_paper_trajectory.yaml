# matched ablation (issue 23, §5): the paper-faithful trajectory attention on
# configs/toy_swap.yaml's worlds and data: the lower LSTM starts from the image
# embedding (the paper's fig. 2), sigma is predicted (capped at model.sigma_max),
# no compact-support cutoff and no ground-cell rule. 3 seeds.
#   build/tcva run configs/ablations/toy_swap_paper_trajectory.yaml
include: ../toy_swap.yaml
name: ablation_toy_swap_paper_trajectory
model:
  trajectory: {image_init: lower, sigma: predicted, mask_cutoff: 0, max_sky_fraction: 1}
experiment:
  models: [trajectory_attention]
  seeds: [1, 2, 3]
  compare_with: toy_swap  # the report pairs these seeds with toy_swap's
  paper: ""
  about: >-
    Matched ablation: trajectory attention as the paper describes it (the lower LSTM from the image embedding, a
    predicted sigma, no ground-cell rule), on the worlds and data of toy_swap, 3 seeds; compare with toy_swap's trajectory
    attention row.
