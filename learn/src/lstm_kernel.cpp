#include "tcva/learn/lstm_kernel.h"

#include <oneapi/dnnl/dnnl.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace tcva::learn::kernel {

namespace {

// rows per block: a [128, 4h] gate block stays in L2 up to h = 256
constexpr std::int64_t kBlock = 128;

void check(dnnl_status_t s, const char* what) {
  if (s != dnnl_success) throw std::runtime_error(std::string("oneDNN ") + what + " failed with status " + std::to_string(static_cast<int>(s)));
}

// exp(x) for |x| <= 80 as 2^n e^f: n = round(x log2 e), f = x - n ln 2 in two
// parts (Cody and Waite: ln 2's high part has few bits, so n times it is exact),
// e^f on |f| <= 0.347 by its degree-6 Taylor polynomial, 2^n through the
// exponent bits; relative error 2.5e-7 over [-80, 80] (checked in float32).
// Inlined, it vectorises with the cell's loop, where libmvec's expf was a call
// per 16 lanes (perf: a tenth of a plan)
inline float exp_bounded(float x) {
  const float n = std::nearbyint(x * 1.44269504f);
  float f = x - n * 0.693145751953125f;
  f = f - n * 1.428606765330187e-6f;
  float p = 1.0f / 720;
  p = p * f + 1.0f / 120;
  p = p * f + 1.0f / 24;
  p = p * f + 1.0f / 6;
  p = p * f + 0.5f;
  p = p * f + 1.0f;
  p = p * f + 1.0f;
  const std::int32_t bits = (static_cast<std::int32_t>(n) + 127) << 23;
  float scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return p * scale;
}

// exp(-x) must stay finite: exp(90) overflows, and the vectorised
// 1 / (1 + inf) came out NaN under -ffast-math (measured); sigmoid(-80) is 2e-35
inline float sigmoid(float x) { return 1.0f / (1.0f + exp_bounded(-std::clamp(x, -80.0f, 80.0f))); }
// tanh through the same exp: libmvec's AVX2 tanhf cost 3.6x its expf here (perf, 9.6 % of a plan);
// the cancellation near 0 costs an absolute 1e-7
inline float fast_tanh(float x) { return 2.0f * sigmoid(2.0f * x) - 1.0f; }

// c' = s(f) c + s(i) tanh(g); h' = s(o) tanh(c'), for one block of rows
void cell(const float* __restrict gates, float* __restrict c, float* __restrict h_out, std::int64_t rows, std::int64_t h, std::int64_t ld_h) {
  for (std::int64_t r = 0; r < rows; ++r) {
    const float* g = gates + r * 4 * h;
    float* cr = c + r * h;
    float* hr = h_out + r * ld_h;
#pragma omp simd
    for (std::int64_t j = 0; j < h; ++j) {
      const float c_next = sigmoid(g[h + j]) * cr[j] + sigmoid(g[j]) * fast_tanh(g[2 * h + j]);
      cr[j] = c_next;
      hr[j] = sigmoid(g[3 * h + j]) * fast_tanh(c_next);
    }
  }
}

// heads with at most this many outputs are dot products, wider ones an sgemm
constexpr std::int64_t kDotHeads = 16;

// out[r, j] = w_j . h_r + b_j for a block of rows; w [outputs, h + 1] holds each output's weights, then its bias
void heads_by_dot(const float* __restrict w, const float* __restrict hs, std::int64_t ld_h, std::int64_t rows, std::int64_t h,
                  std::int64_t outputs, float* __restrict out) {
  for (std::int64_t r = 0; r < rows; ++r) {
    const float* hr = hs + r * ld_h;
    for (std::int64_t j = 0; j < outputs; ++j) {
      const float* wj = w + j * (h + 1);
      float sum = 0;
#pragma omp simd reduction(+ : sum)
      for (std::int64_t i = 0; i < h; ++i) sum += wj[i] * hr[i];
      out[r * outputs + j] = sum + wj[h];
    }
  }
}

// a thread's buffers for pool_row: the normal CDF at every cell edge, and each column's share
struct PoolScratch {
  explicit PoolScratch(const TrajectoryPool& p)
      : col_edge(static_cast<std::size_t>(p.grid_w + 1)), row_edge(static_cast<std::size_t>(p.grid_h + 1)),
        col(static_cast<std::size_t>(p.grid_w)) {}
  std::vector<float> col_edge, row_edge, col;
};

// row r's normal CDF at every cell edge, erf((edge - centre) / (sigma sqrt 2)), into s
void pool_edges(const TrajectoryPool& p, std::int64_t r, PoolScratch& s) {
  const float u = p.grid[2 * r], v = p.grid[2 * r + 1];
  const float inv = std::exp(-0.5f * p.log_sigma2[r]) * static_cast<float>(M_SQRT1_2);  // 1 / (sigma sqrt 2)
  float* __restrict col_edge = s.col_edge.data();
  float* __restrict row_edge = s.row_edge.data();
  // int counters: AVX2 has no vector int64 -> float conversion, and without one erf stayed scalar (measured)
  const int edges_w = static_cast<int>(p.grid_w) + 1, edges_h = static_cast<int>(p.grid_h) + 1;
#pragma omp simd
  for (int k = 0; k < edges_w; ++k) col_edge[k] = std::erf((static_cast<float>(k) - 0.5f - u) * inv);
#pragma omp simd
  for (int k = 0; k < edges_h; ++k) row_edge[k] = std::erf((static_cast<float>(k) - 0.5f - v) * inv);
  for (std::int64_t j = 0; j < p.grid_w; ++j) s.col[j] = 0.5f * (col_edge[j + 1] - col_edge[j]);
}

// row r's features: its image's, or the one image's
const float* row_features(const TrajectoryPool& p, std::int64_t r) {
  return p.rows_per_image > 0 ? p.features + (r / p.rows_per_image) * p.grid_h * p.grid_w * p.channels : p.features;
}

// visits row r's cells that carry mask weight (above the cutoff and
// attendable), as cell(i, j, weight, row factor); s must hold the row's edges (pool_edges)
template <class Cell>
void for_each_weighted_cell(const TrajectoryPool& p, const PoolScratch& s, const Cell& cell) {
  for (std::int64_t i = 0; i < p.grid_h; ++i) {
    // both factors are at most 1: a row below the cutoff has no cell above it
    const float ri = 0.5f * (s.row_edge[i + 1] - s.row_edge[i]);
    if (ri <= 0 || ri < p.cutoff) continue;
    for (std::int64_t j = 0; j < p.grid_w; ++j) {
      float w = ri * s.col[j];
      if (w <= 0 || w < p.cutoff) continue;
      w *= p.attendable[i * p.grid_w + j];
      if (w == 0) continue;
      cell(i, j, w, ri);
    }
  }
}

// adds row r's pooled feature into o[0, channels): each cell's share is (erf(hi) - erf(lo)) / 2 per axis;
// with a mask row m [grid_h * grid_w] (zeroed by the caller), writes each cell's share there in the same walk
void pool_row(const TrajectoryPool& p, std::int64_t r, float* __restrict o, PoolScratch& s, float* m = nullptr) {
  pool_edges(p, r, s);
  const std::int64_t C = p.channels;
  const float* features = row_features(p, r);
  for_each_weighted_cell(p, s, [&](std::int64_t i, std::int64_t j, float w, float) {
    const float* __restrict f = features + (i * p.grid_w + j) * C;
#pragma omp simd
    for (std::int64_t c = 0; c < C; ++c) o[c] += w * f[c];
    if (m) m[i * p.grid_w + j] = w;
  });
}

}  // namespace

void run_lstm(const LstmPass& p) {
  const std::int64_t h = p.hidden, k = p.inputs + p.hidden, blocks = (p.rows + kBlock - 1) / kBlock;
  const std::int64_t step_stride = p.rows * k;
  // first error of any thread, rethrown after the parallel region
  dnnl_status_t status = dnnl_success;
  if (p.pooled_gates && (p.pooled_gates->channels != 4 * h || p.pooled_gates->rows != p.steps * p.rows))
    throw std::logic_error("run_lstm: the pooled gates must have 4 hidden channels and steps x rows rows");
  if (p.head_weights && (p.head_outputs <= 0 || !p.head_out))
    throw std::logic_error("run_lstm: heads need their outputs and an output buffer");
#pragma omp parallel
  {
    std::vector<float> gates(static_cast<std::size_t>(kBlock * 4 * h));
    std::optional<PoolScratch> scratch;
    if (p.pooled_gates) scratch.emplace(*p.pooled_gates);
#pragma omp for schedule(static)
    for (std::int64_t b = 0; b < blocks; ++b) {
      const std::int64_t r0 = b * kBlock, rows = std::min(kBlock, p.rows - r0);
      for (std::int64_t t = 0; t < p.steps; ++t) {
        float* x = p.x + t * step_stride + r0 * k;
        // inside a parallel region oneDNN runs the product on this thread alone
        const dnnl_status_t s = dnnl_sgemm('N', 'N', rows, 4 * h, k, 1.0f, x, k, p.weights, 4 * h, 0.0f, gates.data(), 4 * h);
        if (s != dnnl_success) {
#pragma omp critical
          status = s;
          break;
        }
        if (p.pooled_gates)
          for (std::int64_t r = 0; r < rows; ++r) pool_row(*p.pooled_gates, t * p.rows + r0 + r, gates.data() + r * 4 * h, *scratch);
        float* h_next = x + step_stride + p.inputs;
        cell(gates.data(), p.c + r0 * h, h_next, rows, h, k);
        if (p.head_weights) {
          // a few heads (trajectory attention's 3 outputs, the events') as dot products:
          // a product that narrow costs more through sgemm's calls
          const std::int64_t n = p.head_outputs, ld_w = h + 1;
          float* out = p.head_out + (t * p.rows + r0) * n;
          if (n <= kDotHeads) {
            heads_by_dot(p.head_weights, h_next, k, rows, h, n, out);
          } else {
            const dnnl_status_t s2 = dnnl_sgemm('N', 'T', rows, n, h, 1.0f, h_next, k, p.head_weights, ld_w, 0.0f, out, n);
            if (s2 != dnnl_success) {
#pragma omp critical
              status = s2;
              break;
            }
            for (std::int64_t r = 0; r < rows; ++r)
              for (std::int64_t j = 0; j < n; ++j) out[r * n + j] += p.head_weights[j * ld_w + h];
          }
        }
      }
    }
  }
  check(status, "sgemm in the LSTM pass");
}

namespace {

// training's rows per block: a fixed count, so that a row's products never depend on the thread count
constexpr std::int64_t kSequenceBlock = 16;

// the blocks of a sequence, one per iteration of an OpenMP loop; body(r0, rows) returns oneDNN's status
template <class Body>
void for_each_block(std::int64_t batch, const Body& body) {
  const std::int64_t blocks = (batch + kSequenceBlock - 1) / kSequenceBlock;
  dnnl_status_t status = dnnl_success;
#pragma omp parallel for schedule(static)
  for (std::int64_t b = 0; b < blocks; ++b) {
    const std::int64_t r0 = b * kSequenceBlock;
    const dnnl_status_t s = body(r0, std::min(kSequenceBlock, batch - r0));
    if (s != dnnl_success) {
#pragma omp critical
      status = s;
    }
  }
  check(status, "sgemm in the LSTM sequence");
}

}  // namespace

void lstm_sequence_forward(const LstmSequence& s) {
  const std::int64_t h = s.hidden, T = s.steps, g4 = 4 * h;
  for_each_block(s.batch, [&](std::int64_t r0, std::int64_t rows) {
    for (std::int64_t t = 0; t < T; ++t) {
      // the block's gates at step t: the input's part, plus h_{t-1} W_hh^T
      float* gates = s.gates + (r0 * T + t) * g4;
      for (std::int64_t r = 0; r < rows; ++r)
        std::memcpy(gates + r * T * g4, s.input_gates + ((r0 + r) * T + t) * g4, sizeof(float) * g4);
      const float* h_prev = t == 0 ? s.h0 + r0 * h : s.h + (r0 * T + t - 1) * h;
      const std::int64_t ld_prev = t == 0 ? h : T * h;
      const dnnl_status_t st = dnnl_sgemm('N', 'T', rows, g4, h, 1.0f, h_prev, ld_prev, s.w_hh, h, 1.0f, gates, T * g4);
      if (st != dnnl_success) return st;
      for (std::int64_t r = 0; r < rows; ++r) {
        float* __restrict a = gates + r * T * g4;
        const float* __restrict c_prev = t == 0 ? s.c0 + (r0 + r) * h : s.c + ((r0 + r) * T + t - 1) * h;
        float* __restrict c = s.c + ((r0 + r) * T + t) * h;
        float* __restrict h_out = s.h + ((r0 + r) * T + t) * h;
#pragma omp simd
        for (std::int64_t j = 0; j < h; ++j) {
          const float i = sigmoid(a[j]), f = sigmoid(a[h + j]), g = fast_tanh(a[2 * h + j]), o = sigmoid(a[3 * h + j]);
          a[j] = i;
          a[h + j] = f;
          a[2 * h + j] = g;
          a[3 * h + j] = o;
          c[j] = f * c_prev[j] + i * g;
          h_out[j] = o * fast_tanh(c[j]);
        }
      }
    }
    return dnnl_success;
  });
}

void lstm_sequence_backward(const LstmSequence& s, const float* dh, float* d_gates, float* dh0, float* dc0) {
  const std::int64_t h = s.hidden, T = s.steps, g4 = 4 * h;
  for_each_block(s.batch, [&](std::int64_t r0, std::int64_t rows) {
    // what step t + 1 hands back to step t through h_t and c_t
    float* dh_next = dh0 + r0 * h;
    float* dc_next = dc0 + r0 * h;
    std::fill(dh_next, dh_next + rows * h, 0.0f);
    std::fill(dc_next, dc_next + rows * h, 0.0f);
    for (std::int64_t t = T - 1; t >= 0; --t) {
      for (std::int64_t r = 0; r < rows; ++r) {
        const std::int64_t at = (r0 + r) * T + t;
        const float* __restrict a = s.gates + at * g4;
        const float* __restrict c = s.c + at * h;
        const float* __restrict c_prev = t == 0 ? s.c0 + (r0 + r) * h : c - h;
        const float* __restrict dh_t = dh + at * h;
        float* __restrict dgh = dh_next + r * h;
        float* __restrict dgc = dc_next + r * h;
        float* __restrict d = d_gates + at * g4;
#pragma omp simd
        for (std::int64_t j = 0; j < h; ++j) {
          const float i = a[j], f = a[h + j], g = a[2 * h + j], o = a[3 * h + j];
          const float tc = fast_tanh(c[j]), dht = dh_t[j] + dgh[j];
          const float dc = dgc[j] + dht * o * (1.0f - tc * tc);
          d[j] = dc * g * i * (1.0f - i);
          d[h + j] = dc * c_prev[j] * f * (1.0f - f);
          d[2 * h + j] = dc * i * (1.0f - g * g);
          d[3 * h + j] = dht * tc * o * (1.0f - o);
          dgc[j] = dc * f;
        }
      }
      // dh_{t-1} = d_gates_t W_hh
      const dnnl_status_t st =
          dnnl_sgemm('N', 'N', rows, h, g4, 1.0f, d_gates + (r0 * T + t) * g4, T * g4, s.w_hh, h, 0.0f, dh_next, h);
      if (st != dnnl_success) return st;
    }
    return dnnl_success;
  });
}

void trajectory_pool(const TrajectoryPool& p) {
  const std::int64_t G = p.grid_h * p.grid_w;
#pragma omp parallel
  {
    PoolScratch scratch(p);
#pragma omp for schedule(static)
    for (std::int64_t r = 0; r < p.rows; ++r) {
      float* o = p.out + r * p.ld_out;
      std::fill(o, o + p.channels, 0.0f);
      float* m = p.masks ? p.masks + r * G : nullptr;
      if (m) std::fill(m, m + G, 0.0f);
      pool_row(p, r, o, scratch, m);
    }
  }
}

void trajectory_pool_backward(const TrajectoryPool& p, const float* d_out, float* d_grid, float* d_log_sigma2, float* d_features) {
  const std::int64_t G = p.grid_h * p.grid_w, C = p.channels, gw = p.grid_w, gh = p.grid_h;
  const std::int64_t per = p.rows_per_image > 0 ? p.rows_per_image : p.rows, images = (p.rows + per - 1) / per;
  const float inv_sqrt_pi = 0.564189583547756f;
#pragma omp parallel
  {
    PoolScratch s(p);
    std::vector<float> d_row(static_cast<std::size_t>(gh)), d_col(static_cast<std::size_t>(gw));
#pragma omp for schedule(static)
    for (std::int64_t b = 0; b < images; ++b) {
      float* df = d_features + b * G * C;
      std::fill(df, df + G * C, 0.0f);
      for (std::int64_t r = b * per; r < std::min(p.rows, (b + 1) * per); ++r) {
        pool_edges(p, r, s);
        const float* features = row_features(p, r);
        const float* __restrict g = d_out + r * p.ld_out;
        std::fill(d_row.begin(), d_row.end(), 0.0f);
        std::fill(d_col.begin(), d_col.end(), 0.0f);
        // the features' share, and the mask's: w = row_i col_j a_ij, so dm_ij = g . f_ij a_ij
        for_each_weighted_cell(p, s, [&](std::int64_t i, std::int64_t j, float w, float row_factor) {
          const float* __restrict f = features + (i * gw + j) * C;
          float* __restrict dfc = df + (i * gw + j) * C;
          float dot = 0;
#pragma omp simd reduction(+ : dot)
          for (std::int64_t c = 0; c < C; ++c) {
            dfc[c] += w * g[c];
            dot += g[c] * f[c];
          }
          const float a = p.attendable[i * gw + j];
          d_row[i] += dot * a * s.col[j];
          d_col[j] += dot * a * row_factor;
        });
        // through each factor's edges: with z = (edge - centre) s and s = exp(-L/2) / sqrt 2,
        // d erf(z) / d centre = -2 s e^{-z^2} / sqrt(pi) and d erf(z) / dL = -z e^{-z^2} / sqrt(pi)
        const float inv = std::exp(-0.5f * p.log_sigma2[r]) * static_cast<float>(M_SQRT1_2);
        float du = 0, dv = 0, dl = 0;
        auto axis = [&](const std::vector<float>& d_factor, std::int64_t cells, float centre, float& d_centre) {
          for (std::int64_t k = 0; k < cells; ++k) {
            if (d_factor[k] == 0) continue;
            const float lo = (static_cast<float>(k) - 0.5f - centre) * inv, hi = lo + inv;
            const float e_lo = std::exp(-lo * lo), e_hi = std::exp(-hi * hi);
            // factor = (erf(hi) - erf(lo)) / 2
            d_centre += d_factor[k] * inv * inv_sqrt_pi * (e_lo - e_hi);
            dl += d_factor[k] * 0.5f * inv_sqrt_pi * (lo * e_lo - hi * e_hi);
          }
        };
        axis(d_col, gw, p.grid[2 * r], du);
        axis(d_row, gh, p.grid[2 * r + 1], dv);
        d_grid[2 * r] = du;
        d_grid[2 * r + 1] = dv;
        d_log_sigma2[r] = dl;
      }
    }
  }
}

void adam_update(const AdamUpdate& a, float* __restrict w, const float* __restrict grad, float* __restrict m, float* __restrict v,
                 std::int64_t n) {
#pragma omp simd
  for (std::int64_t i = 0; i < n; ++i) {
    const float g = grad[i] + a.weight_decay * w[i];
    m[i] = m[i] * a.beta1 + a.one_minus_beta1 * g;
    v[i] = v[i] * a.beta2 + a.one_minus_beta2 * g * g;
    w[i] += a.step_size * (m[i] / (std::sqrt(v[i]) / a.root_bias_correction2 + a.eps));
  }
}

void pixels_to_float(const std::uint8_t* __restrict nhwc, std::int64_t images, std::int64_t height, std::int64_t width, bool nchw,
                     float* __restrict out) {
  const std::int64_t plane = height * width, n = images * plane * 3;
  if (!nchw) {
#pragma omp simd
    for (std::int64_t i = 0; i < n; ++i) out[i] = static_cast<float>(nhwc[i]) / 255.0f - 0.5f;
    return;
  }
  for (std::int64_t b = 0; b < images; ++b)
    for (std::int64_t c = 0; c < 3; ++c) {
      const std::uint8_t* in = nhwc + b * plane * 3 + c;
      float* o = out + (b * 3 + c) * plane;
      for (std::int64_t p = 0; p < plane; ++p) o[p] = static_cast<float>(in[3 * p]) / 255.0f - 0.5f;
    }
}

void gemm(std::int64_t m, std::int64_t n, std::int64_t k, const float* a, std::int64_t lda, const float* b, std::int64_t ldb, float* c,
          std::int64_t ldc) {
  check(dnnl_sgemm('N', 'N', m, n, k, 1.0f, a, lda, b, ldb, 0.0f, c, ldc), "sgemm");
}

}  // namespace tcva::learn::kernel
