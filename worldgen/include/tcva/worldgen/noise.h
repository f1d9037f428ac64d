#pragma once
// seeded 2-D value noise and its fractal sum; pure functions of (seed, x, y)
#include <cstdint>

namespace tcva::worldgen {

// lattice value noise in [-1, 1], smooth (quintic interpolation), period-free
double value_noise(std::uint64_t seed, double x, double y);

// fractal Brownian motion: octaves of value_noise at doubling frequency and
// halving amplitude (gain); output roughly in [-1, 1]
double fbm(std::uint64_t seed, double x, double y, int octaves, double gain = 0.5);

}  // namespace tcva::worldgen
