#pragma once
// torch::optim::Adam's step (without amsgrad) as one loop per parameter over
// its raw buffers, where torch's is eight dispatched ops per parameter: the
// same arithmetic on the optimiser's own state (step, exp_avg, exp_avg_sq),
// so that checkpoints, their optimiser files and resumes are unchanged.
#include <torch/torch.h>

namespace tcva::learn {

void adam_step(torch::optim::Adam& opt);

}  // namespace tcva::learn
