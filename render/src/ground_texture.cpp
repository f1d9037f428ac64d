#include "ground_texture.h"

#include <algorithm>
#include <cmath>

namespace tcva::render {

namespace {

std::uint32_t hash(std::uint32_t x, std::uint32_t y, std::uint32_t seed) {
  std::uint32_t h = x * 0x8da6b343u ^ y * 0xd8163841u ^ seed * 0xcb1ab31fu;
  h ^= h >> 15;
  h *= 0x2c1b3c6du;
  h ^= h >> 12;
  h *= 0x297a2d39u;
  h ^= h >> 15;
  return h;
}

int wrap(int v, int period) { return ((v % period) + period) % period; }

// value in [0, 1) of lattice point (i, j), periodic with px along i and py along j
double lattice(int i, int j, int px, int py, std::uint32_t seed) {
  return hash(static_cast<std::uint32_t>(wrap(i, px)), static_cast<std::uint32_t>(wrap(j, py)), seed) / 4294967296.0;
}
double lattice(int i, int j, int period, std::uint32_t seed) { return lattice(i, j, period, period, seed); }

// periodic value noise in [-1, 1]
double vnoise(double x, double y, int px, int py, std::uint32_t seed) {
  double fx = std::floor(x), fy = std::floor(y);
  int i = static_cast<int>(fx), j = static_cast<int>(fy);
  double tx = x - fx, ty = y - fy;
  tx = tx * tx * (3 - 2 * tx);
  ty = ty * ty * (3 - 2 * ty);
  double a = lattice(i, j, px, py, seed), b = lattice(i + 1, j, px, py, seed);
  double c = lattice(i, j + 1, px, py, seed), d = lattice(i + 1, j + 1, px, py, seed);
  double ab = a + (b - a) * tx, cd = c + (d - c) * tx;
  return (ab + (cd - ab) * ty) * 2 - 1;
}
double vnoise(double x, double y, int period, std::uint32_t seed) { return vnoise(x, y, period, period, seed); }

// x, y in feature units over one tile of kFeaturesPerTile features
double pattern_at(worldgen::Pattern kind, double x, double y, std::uint32_t seed) {
  const int P = kFeaturesPerTile;
  if (kind == worldgen::Pattern::noise) {
    // soft mottling over several scales
    double m = 0, a = 0.6;
    for (int o = 0; o < 4; ++o) {
      int scale = 1 << o;
      m += a * vnoise(x * scale, y * scale, P * scale, seed + o);
      a *= 0.55;
    }
    return m;
  }
  if (kind == worldgen::Pattern::speckle) {
    // sparse bright and dark grains over faint mottling
    double r = lattice(static_cast<int>(std::floor(x * 2)), static_cast<int>(std::floor(y * 2)), P * 2, seed);
    double grain = r > 0.8 ? 1.0 : (r < 0.2 ? -1.0 : 0.0);
    return 0.8 * grain + 0.3 * vnoise(x * 0.5, y * 0.5, P / 2, seed + 9);
  }
  if (kind == worldgen::Pattern::stripes) {
    // long streaks along x, like polished ice
    return 0.8 * vnoise(x * 0.25, y * 2, P / 4, P * 2, seed) + 0.3 * vnoise(x * 2, y * 2, P * 2, seed + 5);
  }
  // cobble: stones with dark joints (periodic Worley cells, one point per cell)
  int ci = static_cast<int>(std::floor(x)), cj = static_cast<int>(std::floor(y));
  double d1 = 9, d2 = 9, id = 0;
  for (int dj = -1; dj <= 1; ++dj)
    for (int di = -1; di <= 1; ++di) {
      int i = ci + di, j = cj + dj;
      double px = i + lattice(i, j, P, seed), py = j + lattice(i, j, P, seed + 91);
      double d = std::hypot(px - x, py - y);
      if (d < d1) {
        d2 = d1;
        d1 = d;
        id = lattice(i, j, P, seed + 7);
      } else if (d < d2) {
        d2 = d;
      }
    }
  double t = std::clamp((d2 - d1) / 0.18, 0.0, 1.0);
  double joint = t * t * (3 - 2 * t);
  return (joint - 0.75) * 1.6 + (id - 0.5) * 0.8;
}

}  // namespace

std::vector<std::uint8_t> bake_pattern(worldgen::Pattern pattern, std::uint32_t seed) {
  const int N = kTextureSize;
  std::vector<double> m(static_cast<std::size_t>(N) * N);
  double mean = 0;
  for (int v = 0; v < N; ++v)
    for (int u = 0; u < N; ++u) {
      double x = (u + 0.5) * kFeaturesPerTile / N, y = (v + 0.5) * kFeaturesPerTile / N;
      m[static_cast<std::size_t>(v) * N + u] = pattern_at(pattern, x, y, seed);
      mean += m[static_cast<std::size_t>(v) * N + u];
    }
  mean /= m.size();
  // zero mean, so every class keeps its mean colour at a distance
  std::vector<std::uint8_t> out(m.size());
  for (std::size_t k = 0; k < m.size(); ++k)
    out[k] = static_cast<std::uint8_t>(std::lround(std::clamp((m[k] - mean) * 0.5 + 0.5, 0.0, 1.0) * 255));
  return out;
}

}  // namespace tcva::render
