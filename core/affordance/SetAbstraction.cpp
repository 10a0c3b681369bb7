#include "core/affordance/SetAbstraction.h"

#include <Eigen/Core>
#include <ATen/Parallel.h>

#include <algorithm>

namespace adarpg::detail {
namespace {

using RowMat = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using CMap = Eigen::Map<const RowMat>;
using CRow = Eigen::Map<const Eigen::RowVectorXf>;

/// Centres per chunk: about a thousand grouped rows, which keeps a chunk's activations
/// (at most 1,024 x 131 floats) in the second-level cache.
std::int64_t chunkCentres(std::int64_t k) { return std::max<std::int64_t>(1, 1024 / std::max<std::int64_t>(1, k)); }

/// The inputs one chunk needs, as raw pointers into contiguous float/int64 tensors.
struct Level {
  const float* xyz;
  const float* feats;
  const float* centres;
  const std::int64_t* groups;
  std::int64_t c, k, s; // feature channels, neighbours, centres in all
  float invRadius;
  const float *w[3], *b[3];
  std::int64_t in[3], out[3];
};

/// Rows [s0*k, s1*k) of the MLP input: offset / radius, then the neighbour's features.
void gather(const Level& L, std::int64_t s0, std::int64_t s1, RowMat& x) {
  x.resize((s1 - s0) * L.k, 3 + L.c);
  for (std::int64_t s = s0; s < s1; ++s) {
    const float* ctr = L.centres + 3 * s;
    for (std::int64_t j = 0; j < L.k; ++j) {
      const std::int64_t g = L.groups[s * L.k + j];
      float* row = x.data() + ((s - s0) * L.k + j) * (3 + L.c);
      for (int a = 0; a < 3; ++a) row[a] = (L.xyz[3 * g + a] - ctr[a]) * L.invRadius;
      std::copy(L.feats + g * L.c, L.feats + (g + 1) * L.c, row + 3);
    }
  }
}

/// h = relu(x W^T + b) for layer `l`.
void layer(const Level& L, int l, const RowMat& x, RowMat& h) {
  h.resize(x.rows(), L.out[l]);
  h.noalias() = x * CMap(L.w[l], L.out[l], L.in[l]).transpose();
  h.rowwise() += CRow(L.b[l], L.out[l]);
  h = h.cwiseMax(0.0f);
}

struct Activations {
  RowMat x, h1, h2, h3;
};

void runChunk(const Level& L, std::int64_t s0, std::int64_t s1, Activations& a) {
  gather(L, s0, s1, a.x);
  layer(L, 0, a.x, a.h1);
  layer(L, 1, a.h1, a.h2);
  layer(L, 2, a.h2, a.h3);
}

Level levelOf(const torch::Tensor& xyz, const torch::Tensor& feats, const torch::Tensor& centres,
              const torch::Tensor& groups, std::int64_t k, double radius, const std::vector<torch::Tensor>& wb) {
  Level L;
  L.xyz = xyz.data_ptr<float>();
  L.feats = feats.data_ptr<float>();
  L.centres = centres.data_ptr<float>();
  L.groups = groups.data_ptr<std::int64_t>();
  L.c = feats.size(1);
  L.k = k;
  L.s = centres.size(0);
  L.invRadius = float(1.0 / radius);
  for (int l = 0; l < 3; ++l) {
    L.w[l] = wb[2 * l].data_ptr<float>();
    L.b[l] = wb[2 * l + 1].data_ptr<float>();
    L.out[l] = wb[2 * l].size(0);
    L.in[l] = wb[2 * l].size(1);
  }
  TORCH_CHECK(L.in[0] == 3 + L.c, "set abstraction: the first layer takes ", L.in[0], " inputs, the rows have ",
              3 + L.c);
  return L;
}

struct SetAbstractionFn : torch::autograd::Function<SetAbstractionFn> {
  static torch::Tensor forward(torch::autograd::AutogradContext* ctx, torch::Tensor xyz, torch::Tensor feats,
                               torch::Tensor centres, torch::Tensor groups, torch::Tensor w1, torch::Tensor b1,
                               torch::Tensor w2, torch::Tensor b2, torch::Tensor w3, torch::Tensor b3, std::int64_t k,
                               double radius) {
    std::vector<torch::Tensor> wb{w1.contiguous(), b1.contiguous(), w2.contiguous(),
                                  b2.contiguous(), w3.contiguous(), b3.contiguous()};
    xyz = xyz.contiguous();
    feats = feats.contiguous();
    centres = centres.contiguous();
    groups = groups.contiguous();
    const Level L = levelOf(xyz, feats, centres, groups, k, radius, wb);
    const std::int64_t c3 = L.out[2];
    auto out = torch::empty({L.s, c3});
    auto arg = torch::empty({L.s, c3}, torch::kInt);
    float* o = out.data_ptr<float>();
    std::int32_t* am = arg.data_ptr<std::int32_t>();
    const std::int64_t per = chunkCentres(k), chunks = (L.s + per - 1) / per;
    at::parallel_for(0, chunks, 1, [&](std::int64_t c0, std::int64_t c1) {
      Activations a;
      for (std::int64_t ch = c0; ch < c1; ++ch) {
        const std::int64_t s0 = ch * per, s1 = std::min(L.s, s0 + per);
        runChunk(L, s0, s1, a);
        for (std::int64_t s = s0; s < s1; ++s) {
          float* os = o + s * c3;
          std::int32_t* as = am + s * c3;
          const float* first = a.h3.data() + (s - s0) * k * c3;
          std::copy(first, first + c3, os);
          std::fill(as, as + c3, 0);
          for (std::int64_t j = 1; j < k; ++j) {
            const float* r = first + j * c3;
            for (std::int64_t q = 0; q < c3; ++q)
              if (r[q] > os[q]) {
                os[q] = r[q];
                as[q] = std::int32_t(j);
              }
          }
        }
      }
    });
    ctx->save_for_backward({xyz, feats, centres, groups, wb[0], wb[1], wb[2], wb[3], wb[4], wb[5], arg});
    ctx->saved_data["k"] = k;
    ctx->saved_data["radius"] = radius;
    return out;
  }

  static torch::autograd::tensor_list backward(torch::autograd::AutogradContext* ctx,
                                               torch::autograd::tensor_list grads) {
    const auto v = ctx->get_saved_variables();
    const std::int64_t k = ctx->saved_data["k"].toInt();
    const double radius = ctx->saved_data["radius"].toDouble();
    const std::vector<torch::Tensor> wb(v.begin() + 4, v.begin() + 10);
    const Level L = levelOf(v[0], v[1], v[2], v[3], k, radius, wb);
    const torch::Tensor& arg = v[10];
    const auto gOut = grads[0].contiguous();
    const bool wantFeats = ctx->needs_input_grad(1);
    const std::int64_t c3 = L.out[2];

    RowMat gw[3], gb[3];
    for (int l = 0; l < 3; ++l) {
      gw[l] = RowMat::Zero(L.out[l], L.in[l]);
      gb[l] = RowMat::Zero(1, L.out[l]);
    }
    torch::Tensor gFeats = wantFeats ? torch::zeros_like(v[1]) : torch::Tensor();
    const float* go = gOut.data_ptr<float>();
    const std::int32_t* am = arg.data_ptr<std::int32_t>();
    const std::int64_t per = chunkCentres(k);
    Activations a;
    RowMat g3, g2, g1, gx;
    // Chunks in order and products on this thread: the sums are the same for any thread count.
    for (std::int64_t s0 = 0; s0 < L.s; s0 += per) {
      const std::int64_t s1 = std::min(L.s, s0 + per);
      runChunk(L, s0, s1, a);
      g3 = RowMat::Zero(a.h3.rows(), c3);
      for (std::int64_t s = s0; s < s1; ++s)
        for (std::int64_t q = 0; q < c3; ++q) {
          const std::int64_t r = (s - s0) * k + am[s * c3 + q];
          if (a.h3(r, q) > 0) g3(r, q) += go[s * c3 + q];
        }
      gw[2].noalias() += g3.transpose() * a.h2;
      gb[2] += g3.colwise().sum();
      g2.noalias() = g3 * CMap(L.w[2], L.out[2], L.in[2]);
      g2 = g2.cwiseProduct((a.h2.array() > 0).cast<float>().matrix());
      gw[1].noalias() += g2.transpose() * a.h1;
      gb[1] += g2.colwise().sum();
      g1.noalias() = g2 * CMap(L.w[1], L.out[1], L.in[1]);
      g1 = g1.cwiseProduct((a.h1.array() > 0).cast<float>().matrix());
      gw[0].noalias() += g1.transpose() * a.x;
      gb[0] += g1.colwise().sum();
      if (wantFeats) {
        gx.noalias() = g1 * CMap(L.w[0], L.out[0], L.in[0]);
        float* gf = gFeats.data_ptr<float>();
        for (std::int64_t s = s0; s < s1; ++s)
          for (std::int64_t j = 0; j < k; ++j) {
            const std::int64_t g = L.groups[s * k + j];
            const float* row = gx.data() + ((s - s0) * k + j) * (3 + L.c) + 3;
            float* dst = gf + g * L.c;
            for (std::int64_t q = 0; q < L.c; ++q) dst[q] += row[q];
          }
      }
    }
    auto toTensor = [](const RowMat& m, bool vector) {
      auto t = torch::empty(vector ? std::vector<std::int64_t>{m.cols()}
                                   : std::vector<std::int64_t>{m.rows(), m.cols()});
      std::copy(m.data(), m.data() + m.size(), t.data_ptr<float>());
      return t;
    };
    return {torch::Tensor(),        gFeats,
            torch::Tensor(),        torch::Tensor(),
            toTensor(gw[0], false), toTensor(gb[0], true),
            toTensor(gw[1], false), toTensor(gb[1], true),
            toTensor(gw[2], false), toTensor(gb[2], true),
            torch::Tensor(),        torch::Tensor()};
  }
};

} // namespace

torch::Tensor setAbstraction(const torch::Tensor& xyz, const torch::Tensor& feats, const torch::Tensor& centres,
                             const torch::Tensor& groups, std::int64_t k, double radius, const torch::Tensor& w1,
                             const torch::Tensor& b1, const torch::Tensor& w2, const torch::Tensor& b2,
                             const torch::Tensor& w3, const torch::Tensor& b3) {
  TORCH_CHECK(xyz.dim() == 2 && xyz.size(1) == 3 && feats.dim() == 2 && feats.size(0) == xyz.size(0),
              "set abstraction: xyz must be [rows, 3] and feats [rows, C]");
  TORCH_CHECK(centres.dim() == 2 && groups.numel() == centres.size(0) * k, "set abstraction: k indices per centre");
  return SetAbstractionFn::apply(xyz, feats, centres, groups, w1, b1, w2, b2, w3, b3, k, radius);
}

} // namespace adarpg::detail
