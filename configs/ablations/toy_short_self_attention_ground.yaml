# matched ablation (issue 23, §5): self-attention with the help trajectory
# attention gets, on configs/toy_short.yaml's worlds and data: no upper LSTM start
# from the image embedding, and its softmax restricted to the feature cells
# whose receptive field lies wholly below the horizon. 3 seeds.
#   build/tcva run configs/ablations/toy_short_self_attention_ground.yaml
include: ../toy_short.yaml
name: ablation_toy_short_self_attention_ground
model: {upper_init_from_image: false, max_sky_fraction: 0}
experiment:
  models: [self_attention]
  seeds: [1, 2, 3]
  compare_with: toy_short  # the report pairs these seeds with toy_short's
  paper: ""
  about: >-
    Matched ablation: self-attention given trajectory attention's help (no upper LSTM start from the image embedding,
    its softmax over the ground-only cells), on the worlds and data of toy_short, 3 seeds; its lower LSTM still starts
    from the image embedding, since self-attention reads its masks off the image.
