#include "tcva/worldgen/noise.h"

#include <cmath>

#include "tcva/base/rng.h"

namespace tcva::worldgen {

namespace {
double lattice(std::uint64_t seed, std::int64_t ix, std::int64_t iy) {
  std::uint64_t h = mix64(seed ^ mix64(static_cast<std::uint64_t>(ix) * 0x8cb92ba72f3d8dd7ULL +
                                       static_cast<std::uint64_t>(iy)));
  return static_cast<double>(h >> 11) * 0x1.0p-52 - 1.0;
}
double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }
}  // namespace

double value_noise(std::uint64_t seed, double x, double y) {
  double fx = std::floor(x), fy = std::floor(y);
  auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy);
  double tx = fade(x - fx), ty = fade(y - fy);
  double a = lattice(seed, ix, iy), b = lattice(seed, ix + 1, iy);
  double c = lattice(seed, ix, iy + 1), d = lattice(seed, ix + 1, iy + 1);
  double ab = a + (b - a) * tx, cd = c + (d - c) * tx;
  return ab + (cd - ab) * ty;
}

double fbm(std::uint64_t seed, double x, double y, int octaves, double gain) {
  double sum = 0, amp = 1, norm = 0, f = 1;
  for (int o = 0; o < octaves; ++o) {
    sum += amp * value_noise(derive_seed(seed, static_cast<std::uint64_t>(o)), x * f, y * f);
    norm += amp;
    amp *= gain;
    f *= 2.0;
  }
  return norm > 0 ? sum / norm : 0.0;
}

}  // namespace tcva::worldgen
