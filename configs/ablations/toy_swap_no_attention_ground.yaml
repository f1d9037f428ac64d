# matched ablation (issue 23, §5): no-attention with the help trajectory
# attention gets, on configs/toy_swap.yaml's worlds and data: no upper LSTM start
# from the image embedding, and the global pooling over the feature cells whose
# receptive field lies wholly below the horizon only. 3 seeds.
#   build/tcva run configs/ablations/toy_swap_no_attention_ground.yaml
include: ../toy_swap.yaml
name: ablation_toy_swap_no_attention_ground
model: {upper_init_from_image: false, max_sky_fraction: 0}
experiment:
  models: [no_attention]
  seeds: [1, 2, 3]
  compare_with: toy_swap  # the report pairs these seeds with toy_swap's
  paper: ""
  about: >-
    Matched ablation: no-attention given trajectory attention's help (no upper LSTM start from the image embedding,
    its mean over the ground-only cells only), on the worlds and data of toy_swap, 3 seeds.
