#include "core/affordance/PointNet2.h"
#include "core/common/FileRead.h"
#include "core/affordance/PointOps.h"
#include "core/affordance/ViewFrame.h"
#include "core/affordance/SetAbstraction.h"
#include "core/common/Error.h"
#include <Eigen/Geometry>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <torch/torch.h>
#include <ATen/Parallel.h>

#include <dlfcn.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <random>
#include <sstream>

namespace adarpg {
namespace {

// 2: the narrow widths of NetImpl; 3: inputs in the view frame (ViewFrame.h) with normals
// and view directions as features, which earlier weights never saw; 4: the part's size as
// one more feature.
constexpr std::int64_t kFormatVersion = 4;
/// Input features per point besides xyz: normal (3), direction toward the camera (3), size (1).
constexpr int kFeatures = 7;
/// The size feature is ln(radius / kSizeScale): 0 for a part whose bounding sphere (about
/// its bounding-box centre) has a 5 cm radius.
constexpr float kSizeScale = 0.05f;
/// Smallest piece of a ball query (centres) split over threads; three-nearest-neighbour
/// pieces are four times larger (each query costs less).
constexpr std::int64_t kGeometryGrain = 128;

/// y = x W^T + b over the last dimension, its products done by Eigen. Debian's libtorch
/// sends matrix products to the reference (netlib) BLAS, about ten times slower than
/// Eigen's blocked kernels on these shapes (a 32768 x 32 by 32 x 64 product: 111 ms against
/// 12 ms on one core), and training time is almost all such products.
struct EigenLinearFn : torch::autograd::Function<EigenLinearFn> {
  using RowMat = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  using Map = Eigen::Map<RowMat>;
  using CMap = Eigen::Map<const RowMat>;
  static torch::Tensor forward(torch::autograd::AutogradContext* ctx, torch::Tensor x, torch::Tensor w,
                               torch::Tensor b) {
    const std::int64_t in = w.size(1), out = w.size(0);
    auto x2 = x.reshape({-1, in}).contiguous();
    auto wc = w.contiguous();
    const std::int64_t rows = x2.size(0);
    auto y = torch::empty({rows, out});
    auto bc = b.contiguous();
    const float *xp = x2.data_ptr<float>(), *wp = wc.data_ptr<float>(), *bp = bc.data_ptr<float>();
    float* yp = y.data_ptr<float>();
    // Blocks of rows on the intra-op threads, each product single-threaded (Eigen's own
    // threads stay at 1, see setComputeThreads): a row's result does not depend on the split.
    at::parallel_for(0, rows, 256, [&](std::int64_t r0, std::int64_t r1) {
      Map Y(yp + r0 * out, r1 - r0, out);
      Y.noalias() = CMap(xp + r0 * in, r1 - r0, in) * CMap(wp, out, in).transpose();
      Y.rowwise() += Eigen::Map<const Eigen::RowVectorXf>(bp, out);
    });
    ctx->save_for_backward({x2, wc});
    auto shape = x.sizes().vec();
    shape.back() = out;
    return y.view(shape);
  }
  static torch::autograd::tensor_list backward(torch::autograd::AutogradContext* ctx,
                                               torch::autograd::tensor_list grads) {
    const auto saved = ctx->get_saved_variables();
    const torch::Tensor& x2 = saved[0];
    const torch::Tensor& w = saved[1];
    const std::int64_t in = w.size(1), out = w.size(0), rows = x2.size(0);
    auto g = grads[0].reshape({rows, out}).contiguous();
    const CMap G(g.data_ptr<float>(), rows, out), X(x2.data_ptr<float>(), rows, in), W(w.data_ptr<float>(), out, in);
    auto gx = torch::empty({rows, in}), gw = torch::empty({out, in}), gb = torch::empty({out});
    Map(gx.data_ptr<float>(), rows, in).noalias() = G * W;
    Map(gw.data_ptr<float>(), out, in).noalias() = G.transpose() * X;
    Eigen::Map<Eigen::RowVectorXf>(gb.data_ptr<float>(), out) = G.colwise().sum();
    auto shape = grads[0].sizes().vec();
    shape.back() = in;
    return {gx.view(shape), gw, gb};
  }
};

/// A linear layer whose products go through EigenLinearFn (initialised as torch's Linear).
struct LinearImpl : torch::nn::Module {
  LinearImpl(int in, int out) {
    const double bound = 1.0 / std::sqrt(double(in));
    weight = register_parameter("weight", torch::empty({out, in}).uniform_(-bound, bound));
    bias = register_parameter("bias", torch::empty({out}).uniform_(-bound, bound));
  }
  torch::Tensor forward(const torch::Tensor& x) { return EigenLinearFn::apply(x, weight, bias); }
  torch::Tensor weight, bias;
};
TORCH_MODULE(Linear);

/// A shared MLP over the last dimension: Linear + ReLU per layer.
struct MlpImpl : torch::nn::Module {
  explicit MlpImpl(std::vector<int> widths) {
    for (std::size_t i = 0; i + 1 < widths.size(); ++i)
      layers.push_back(register_module("fc" + std::to_string(i), Linear(widths[i], widths[i + 1])));
  }
  torch::Tensor forward(torch::Tensor x) {
    for (auto& l : layers) x = torch::relu(l->forward(x));
    return x;
  }
  std::vector<Linear> layers;
};
TORCH_MODULE(Mlp);

/// Layer widths: where2act's SSG layout with every width halved or quartered (w = 1) so that
/// training fits a CPU budget, or those widths times w (see PointNet2.h).
struct NetImpl : torch::nn::Module {
  explicit NetImpl(int w = 1) {
    const int sa[4][4] = {{3 + 3 + kFeatures, 16 * w, 16 * w, 32 * w},
                          {3 + 32 * w, 32 * w, 32 * w, 64 * w},
                          {3 + 64 * w, 64 * w, 64 * w, 128 * w},
                          {3 + 128 * w, 128 * w, 128 * w, 128 * w}};
    for (int l = 0; l < 4; ++l)
      saMlp.push_back(register_module("sa" + std::to_string(l + 1), Mlp(std::vector<int>(sa[l], sa[l] + 4))));
    const int fp[4][3] = {{64 * w + 3 + kFeatures, 64 * w, 64 * w},
                          {160 * w, 128 * w, 64 * w},
                          {192 * w, 128 * w, 128 * w},
                          {256 * w, 128 * w, 128 * w}};
    for (int l = 0; l < 4; ++l)
      fpMlp.push_back(register_module("fp" + std::to_string(l + 1), Mlp(std::vector<int>(fp[l], fp[l] + 3))));
    head1 = register_module("head1", Linear(64 * w, 32 * w));
    head2 = register_module("head2", Linear(32 * w, 1));
  }
  std::vector<Mlp> saMlp, fpMlp; // fpMlp[l] brings features back to level l
  Linear head1{nullptr}, head2{nullptr};
};
TORCH_MODULE(Net);

/// The index work of one forward pass (no gradients flow through it): per level the centres
/// and their neighbour groups, and per propagation step the three nearest coarser points.
struct Geometry {
  std::vector<torch::Tensor> xyz;      ///< level l points [B, N_l, 3]
  std::vector<torch::Tensor> groups;   ///< SA l: global row indices into level l [B*S*K]
  std::vector<torch::Tensor> nnIndex;  ///< FP l: global rows into level l+1 [B*N_l*3]
  std::vector<torch::Tensor> nnWeight; ///< FP l: weights [B, N_l, 3]
};

/// The network's input: per cloud its points in the view frame, centred on their
/// bounding-box centre and scaled into the unit sphere [B, N, 3], and per point its unit
/// normal and the unit direction toward the camera, both in that frame, and the cloud's
/// size [B, N, kFeatures] (the direction is 0 for a cloud without a viewpoint). Scaling into
/// the unit sphere makes a pen cap and a bar handle the same cylinder; the size (the radius
/// of that sphere in metres, on a log scale) tells them apart again.
struct Input {
  torch::Tensor xyz, features;
};

Input normalisedBatch(const std::vector<PartCloud>& clouds, int minPoints) {
  if (clouds.empty()) throw Error("affordance", "no cloud to score");
  const std::size_t n = clouds.front().size();
  if (n == 0) throw Error("affordance", "the part cloud is empty");
  if (int(n) < minPoints)
    throw Error("affordance", "the part cloud has " + std::to_string(n) + " points, fewer than the " +
                                  std::to_string(minPoints) + " centres of the network's first sampling level");
  Input in{torch::empty({std::int64_t(clouds.size()), std::int64_t(n), 3}),
           torch::zeros({std::int64_t(clouds.size()), std::int64_t(n), kFeatures})};
  auto a = in.xyz.accessor<float, 3>();
  auto fa = in.features.accessor<float, 3>();
  for (std::size_t b = 0; b < clouds.size(); ++b) {
    const PartCloud& cloud = clouds[b];
    if (cloud.size() != n) throw Error("affordance", "clouds of one batch must have the same number of points");
    if (cloud.normals.size() != n)
      throw Error("affordance", "the part cloud has " + std::to_string(n) + " points but " +
                                    std::to_string(cloud.normals.size()) + " normals");
    for (std::size_t i = 0; i < n; ++i)
      if (!cloud.points[i].allFinite() || !cloud.normals[i].allFinite())
        throw Error("affordance", "the part cloud has a point with a NaN or infinite coordinate or normal");
    const Eigen::Matrix3f R = viewRotation(cloud);
    std::vector<Eigen::Vector3f> turned(n);
    Eigen::AlignedBox3f box;
    for (std::size_t i = 0; i < n; ++i) box.extend(turned[i] = R * cloud.points[i]);
    const Eigen::Vector3f c = box.center();
    float r = 0;
    for (const auto& p : turned) r = std::max(r, (p - c).norm());
    const float size = r > 0 ? std::log(r / kSizeScale) : 0.0f;
    if (r <= 0) r = 1; // every point in one place: nothing to scale
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3f q = (turned[i] - c) / r, m = R * cloud.normals[i];
      Eigen::Vector3f ray = Eigen::Vector3f::Zero();
      if (cloud.viewpoint && (*cloud.viewpoint - cloud.points[i]).norm() > 1e-6f)
        ray = R * (*cloud.viewpoint - cloud.points[i]).normalized();
      for (int k = 0; k < 3; ++k) {
        a[b][i][k] = q[k];
        fa[b][i][k] = m[k];
        fa[b][i][3 + k] = ray[k];
      }
      fa[b][i][6] = size;
    }
  }
  return in;
}

Geometry buildGeometry(const torch::Tensor& xyz0, const PointNet2Config& cfg) {
  Geometry g;
  g.xyz.push_back(xyz0);
  const std::int64_t B = xyz0.size(0);
  for (std::size_t l = 0; l < cfg.centres.size(); ++l) {
    const torch::Tensor& prev = g.xyz.back();
    const std::int64_t N = prev.size(1), S = cfg.centres[l], K = cfg.neighbours;
    auto next = torch::empty({B, S, 3});
    auto groups = torch::empty({B * S * K}, torch::kLong);
    // Clouds of a batch are independent: one per intra-op thread.
    at::parallel_for(0, B, 1, [&](std::int64_t b0, std::int64_t b1) {
      for (std::int64_t b = b0; b < b1; ++b) {
        const float* p = prev[b].data_ptr<float>();
        const auto centres = pointops::furthestPointSample(p, N, S);
        float* c = next[b].data_ptr<float>();
        for (std::int64_t s = 0; s < S; ++s)
          for (int k = 0; k < 3; ++k) c[3 * s + k] = p[3 * centres[s] + k];
        std::int64_t* gi = groups.data_ptr<std::int64_t>() + b * S * K;
        // Each centre's group is independent of the others: with fewer clouds than
        // threads (one cloud at inference) the centres are split over the threads; inside
        // the per-cloud split above this runs inline as one piece.
        at::parallel_for(0, S, kGeometryGrain, [&](std::int64_t s0, std::int64_t s1) {
          const auto grp = pointops::ballQuery(p, N, c + 3 * s0, s1 - s0, cfg.radii[l], int(K));
          for (std::int64_t j = 0; j < (s1 - s0) * K; ++j) gi[s0 * K + j] = grp[std::size_t(j)] + b * N;
        });
      }
    });
    g.xyz.push_back(next);
    g.groups.push_back(groups);
  }
  for (std::size_t l = 0; l < cfg.centres.size(); ++l) {
    const torch::Tensor& fine = g.xyz[l];
    const torch::Tensor& coarse = g.xyz[l + 1];
    const std::int64_t N = fine.size(1), S = coarse.size(1);
    auto idx = torch::empty({B * N * 3}, torch::kLong);
    auto w = torch::empty({B, N, 3});
    at::parallel_for(0, B, 1, [&](std::int64_t b0, std::int64_t b1) {
      for (std::int64_t b = b0; b < b1; ++b) {
        const float* fp = fine[b].data_ptr<float>();
        const float* cp = coarse[b].data_ptr<float>();
        std::int64_t* ip = idx.data_ptr<std::int64_t>() + b * N * 3;
        float* wp = w[b].data_ptr<float>();
        at::parallel_for(0, N, 4 * kGeometryGrain, [&](std::int64_t i0, std::int64_t i1) {
          const auto nn = pointops::threeNearest(fp + 3 * i0, i1 - i0, cp, S);
          for (std::int64_t i = i0; i < i1; ++i) {
            const std::size_t r = std::size_t(i - i0);
            float sum = 0;
            for (int k = 0; k < 3; ++k) {
              ip[3 * i + k] = nn.index[3 * r + std::size_t(k)] + b * S;
              wp[3 * i + k] = 1.0f / (std::sqrt(nn.dist2[3 * r + std::size_t(k)]) + 1e-8f);
              sum += wp[3 * i + k];
            }
            for (int k = 0; k < 3; ++k) wp[3 * i + k] /= sum;
          }
        });
      }
    });
    g.nnIndex.push_back(idx);
    g.nnWeight.push_back(w);
  }
  return g;
}

torch::Tensor rows(const torch::Tensor& t, const torch::Tensor& idx) {
  return t.reshape({-1, t.size(-1)}).index_select(0, idx);
}

/// Logits [B, N].
torch::Tensor forward(Net& net, const Geometry& g, const torch::Tensor& features, const PointNet2Config& cfg) {
  const std::int64_t B = g.xyz[0].size(0), K = cfg.neighbours;
  std::vector<torch::Tensor> feats{torch::cat({g.xyz[0], features}, -1)};
  for (std::size_t l = 0; l < cfg.centres.size(); ++l) {
    const std::int64_t S = cfg.centres[l];
    const auto& fc = net->saMlp[l]->layers;
    auto pooled = detail::setAbstraction(g.xyz[l].reshape({-1, 3}), feats[l].reshape({-1, feats[l].size(-1)}),
                                         g.xyz[l + 1].reshape({-1, 3}), g.groups[l], K, cfg.radii[l], fc[0]->weight,
                                         fc[0]->bias, fc[1]->weight, fc[1]->bias, fc[2]->weight, fc[2]->bias);
    feats.push_back(pooled.view({B, S, pooled.size(-1)}));
  }
  torch::Tensor up = feats.back();
  for (int l = int(cfg.centres.size()) - 1; l >= 0; --l) {
    const std::int64_t N = g.xyz[l].size(1);
    auto nb = rows(up, g.nnIndex[l]).view({B, N, 3, up.size(-1)});
    auto interp = (nb * g.nnWeight[l].unsqueeze(-1)).sum(2);
    up = net->fpMlp[l]->forward(torch::cat({interp, feats[l]}, -1));
  }
  return net->head2->forward(torch::relu(net->head1->forward(up))).squeeze(-1);
}

torch::Tensor labelTensor(const std::vector<std::vector<std::uint8_t>>& labels, std::int64_t n) {
  auto t = torch::empty({std::int64_t(labels.size()), n});
  auto a = t.accessor<float, 2>();
  for (std::size_t b = 0; b < labels.size(); ++b) {
    if (std::int64_t(labels[b].size()) != n) throw Error("affordance", "labels and points differ in number");
    for (std::int64_t i = 0; i < n; ++i) a[b][i] = labels[b][i] ? 1.f : 0.f;
  }
  return t;
}

} // namespace

struct PointNet2::Impl {
  PointNet2Config cfg;
  Net net;
  std::unique_ptr<torch::optim::Adam> opt;
  std::string note;
  PredictTimings lastPredict;
};

std::string setComputeThreads(int threads) {
  threads = std::max(1, threads);
  at::set_num_threads(threads);
  // One forward pass has no independent operators to overlap: an inter-op pool would only
  // add threads competing with the intra-op ones. It can be set once, before first use.
  static const bool interopSet = [] {
    try {
      at::set_num_interop_threads(1);
      return true;
    } catch (const c10::Error&) {
      return false;
    }
  }();
  // The work is split on the intra-op threads (at::parallel_for over centres or rows) and
  // every product runs single-threaded inside: Eigen's own OpenMP threads on top of those
  // would oversubscribe the cores (two threads ran slower than one) and make sums depend
  // on the thread count.
  Eigen::setNbThreads(1);
  // Read by libgomp when it loads (`adarpg` sets PASSIVE when neither is set, app/OpenMpWaitPolicy.cpp).
  const char* policy = std::getenv("OMP_WAIT_POLICY");
  const char* spin = std::getenv("GOMP_SPINCOUNT");
  const std::string waitPolicy = policy ? std::string(policy)
                                 : spin ? "GOMP_SPINCOUNT=" + std::string(spin)
                                        : std::string("default (spinning)");
  std::string blas = "OpenBLAS not loaded";
  using SetFn = void (*)(int);
  if (auto* f = reinterpret_cast<SetFn>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) {
    f(threads);
    blas = "OpenBLAS threads " + std::to_string(threads);
  }
  return "torch intra-op threads " + std::to_string(at::get_num_threads()) + ", inter-op threads " +
         (interopSet ? std::to_string(at::get_num_interop_threads()) : std::string("already started")) +
         ", Eigen threads per product " + std::to_string(Eigen::nbThreads()) + ", " + blas + ", OpenMP wait policy " +
         waitPolicy;
}

std::vector<std::int64_t> resampleIndices(std::size_t n, std::size_t target, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::vector<std::int64_t> idx(n);
  std::iota(idx.begin(), idx.end(), 0);
  std::shuffle(idx.begin(), idx.end(), g);
  if (n >= target) {
    idx.resize(target);
  } else if (n > 0) {
    std::uniform_int_distribution<std::size_t> pick(0, n - 1);
    while (idx.size() < target) idx.push_back(std::int64_t(pick(g)));
    std::shuffle(idx.begin(), idx.end(), g);
  }
  return idx;
}

PartCloud pickPoints(const PartCloud& cloud, const std::vector<std::int64_t>& indices) {
  PartCloud out;
  out.viewpoint = cloud.viewpoint;
  const bool normals = cloud.normals.size() == cloud.points.size();
  out.points.reserve(indices.size());
  if (normals) out.normals.reserve(indices.size());
  for (const auto i : indices) {
    out.points.push_back(cloud.points[std::size_t(i)]);
    if (normals) out.normals.push_back(cloud.normals[std::size_t(i)]);
  }
  return out;
}

PointNet2::PointNet2(const PointNet2Config& config, std::uint64_t initSeed) : d(std::make_unique<Impl>()) {
  if (config.centres.size() != 4 || config.radii.size() != 4)
    throw Error("affordance", "PointNet++ here has four set-abstraction levels");
  if (config.width < 1 || config.width > PointNet2Config::kMaxWidth)
    throw Error("affordance", "the layer width multiplier must be 1 to " + std::to_string(PointNet2Config::kMaxWidth));
  torch::manual_seed(initSeed);
  d->cfg = config;
  d->net = Net(config.width);
}
PointNet2::~PointNet2() = default;
PointNet2::PointNet2(PointNet2&&) noexcept = default;
PointNet2& PointNet2::operator=(PointNet2&&) noexcept = default;

const PointNet2Config& PointNet2::config() const { return d->cfg; }
PointNet2::PredictTimings PointNet2::lastPredictTimings() const { return d->lastPredict; }
const std::string& PointNet2::note() const { return d->note; }

std::int64_t PointNet2::parameterCount() const {
  std::int64_t n = 0;
  for (const auto& p : d->net->parameters()) n += p.numel();
  return n;
}

std::string PointNet2::firstNonFiniteLayer() const {
  for (const auto& group : {d->net->named_parameters(), d->net->named_buffers()})
    for (const auto& p : group)
      if (p.value().is_floating_point() && !torch::isfinite(p.value()).all().item<bool>()) return p.key();
  return {};
}

std::vector<std::vector<float>> PointNet2::predict(const std::vector<PartCloud>& clouds) {
  torch::NoGradGuard ng;
  d->net->eval();
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const Input in = normalisedBatch(clouds, d->cfg.centres[0]);
  const Geometry g = buildGeometry(in.xyz, d->cfg);
  const auto t1 = clock::now();
  const auto prob = torch::sigmoid(forward(d->net, g, in.features, d->cfg)).contiguous();
  const auto t2 = clock::now();
  d->lastPredict.geometryMs = std::chrono::duration<double, std::milli>(t1 - t0).count();
  d->lastPredict.networkMs = std::chrono::duration<double, std::milli>(t2 - t1).count();
  std::vector<std::vector<float>> out(clouds.size());
  for (std::size_t b = 0; b < clouds.size(); ++b) {
    const float* p = prob[std::int64_t(b)].data_ptr<float>();
    out[b].assign(p, p + prob.size(1));
  }
  return out;
}

float PointNet2::trainStep(const std::vector<PartCloud>& clouds, const std::vector<std::vector<std::uint8_t>>& labels,
                           float learningRate, float positiveWeight) {
  if (!(positiveWeight > 0) || !std::isfinite(positiveWeight))
    throw Error("affordance", "the positive weight must be a positive number");
  d->net->train();
  if (!d->opt)
    d->opt = std::make_unique<torch::optim::Adam>(d->net->parameters(), torch::optim::AdamOptions(learningRate));
  for (auto& group : d->opt->param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(learningRate);
  const Input in = normalisedBatch(clouds, d->cfg.centres[0]);
  const auto y = labelTensor(labels, in.xyz.size(1));
  d->opt->zero_grad();
  const c10::optional<torch::Tensor> pw = positiveWeight == 1.0f
                                              ? c10::optional<torch::Tensor>()
                                              : c10::optional<torch::Tensor>(torch::full({1}, positiveWeight));
  auto loss = torch::binary_cross_entropy_with_logits(
      forward(d->net, buildGeometry(in.xyz, d->cfg), in.features, d->cfg), y, {}, pw);
  loss.backward();
  d->opt->step();
  return loss.item<float>();
}

float PointNet2::evalLoss(const std::vector<PartCloud>& clouds, const std::vector<std::vector<std::uint8_t>>& labels) {
  torch::NoGradGuard ng;
  d->net->eval();
  const Input in = normalisedBatch(clouds, d->cfg.centres[0]);
  const auto y = labelTensor(labels, in.xyz.size(1));
  return torch::binary_cross_entropy_with_logits(forward(d->net, buildGeometry(in.xyz, d->cfg), in.features, d->cfg), y)
      .item<float>();
}

void PointNet2::save(const std::string& path, const std::string& note) const {
  torch::serialize::OutputArchive ar;
  d->net->save(ar);
  std::vector<float> cfg;
  for (int c : d->cfg.centres) cfg.push_back(float(c));
  for (float r : d->cfg.radii) cfg.push_back(r);
  cfg.push_back(float(d->cfg.neighbours));
  ar.write("adarpg_format", torch::tensor({kFormatVersion}));
  ar.write("adarpg_config", torch::tensor(cfg));
  ar.write("adarpg_width", torch::tensor({std::int64_t(d->cfg.width)}));
  ar.write("adarpg_note", c10::IValue(note.empty() ? d->note : note));
  const QString target = QString::fromStdString(path);
  const QFileInfo fi(target);
  if (!fi.absoluteDir().exists() && !QDir().mkpath(fi.absolutePath()))
    throw Error("affordance", "cannot create the folder of '" + path + "'");
  const QString tmp = target + ".part";
  try {
    ar.save_to(tmp.toStdString());
  } catch (const c10::Error& e) {
    QFile::remove(tmp);
    throw Error("affordance", "cannot write weights '" + path + "': " + e.what_without_backtrace());
  }
  // rename() over an existing file is atomic on POSIX; QFile::rename refuses to overwrite.
  if (std::rename(tmp.toLocal8Bit().constData(), target.toLocal8Bit().constData()) != 0) {
    QFile::remove(tmp);
    throw Error("affordance", "cannot move the weights into place at '" + path + "'");
  }
}

PointNet2 PointNet2::load(const std::string& path) {
  if (!pathExists(path))
    throw Error("affordance", "weights file '" + path + "' does not exist (train one with 'adarpg affordance train')");
  return loadBytes(readRegularFile(path, kMaxWeightsFileBytes, "a weights file", "affordance"), path);
}

PointNet2 PointNet2::loadBytes(const std::string& bytes, const std::string& path) {
  torch::serialize::InputArchive ar;
  try {
    std::istringstream in(bytes);
    ar.load_from(in);
  } catch (const c10::Error& e) {
    throw Error("affordance",
                "weights file '" + path + "' is not a readable weights archive: " + e.what_without_backtrace());
  }
  torch::Tensor version, cfgT;
  if (!ar.try_read("adarpg_format", version) || version.numel() != 1 || version.item<std::int64_t>() != kFormatVersion)
    throw Error("affordance", "weights file '" + path + "' is not of this network's format (version " +
                                  std::to_string(kFormatVersion) + ")");
  if (!ar.try_read("adarpg_config", cfgT) || cfgT.numel() != 9 || cfgT.scalar_type() != torch::kFloat32)
    throw Error("affordance", "weights file '" + path + "' has no network configuration (9 float32 numbers)");
  PointNet2Config cfg;
  const float* c = cfgT.data_ptr<float>();
  for (int i = 0; i < 4; ++i) {
    cfg.centres[i] = int(c[i]);
    cfg.radii[i] = c[4 + i];
  }
  cfg.neighbours = int(c[8]);
  // Files written before the width was stored have the narrow widths.
  torch::Tensor widthT;
  if (ar.try_read("adarpg_width", widthT)) {
    if (widthT.numel() != 1 || widthT.item<std::int64_t>() < 1 ||
        widthT.item<std::int64_t>() > PointNet2Config::kMaxWidth)
      throw Error("affordance", "weights file '" + path + "' has an invalid layer width multiplier");
    cfg.width = int(widthT.item<std::int64_t>());
  }
  PointNet2 net(cfg);
  // Module::load replaces tensors without comparing shapes: check them, so that weights of
  // other layer widths fail here, naming the file, rather than inside a forward pass.
  std::vector<std::pair<std::string, std::vector<std::int64_t>>> shapes;
  for (const auto& p : net.d->net->named_parameters()) shapes.push_back({p.key(), p.value().sizes().vec()});
  try {
    net.d->net->load(ar);
  } catch (const c10::Error& e) {
    throw Error("affordance", "weights file '" + path + "' does not fit this network: " + e.what_without_backtrace());
  }
  std::size_t k = 0;
  for (const auto& p : net.d->net->named_parameters()) {
    if (k >= shapes.size() || p.value().sizes().vec() != shapes[k].second)
      throw Error("affordance",
                  "weights file '" + path + "' does not fit this network: layer '" + p.key() + "' has another shape");
    ++k;
  }
  // Weights written by a training that diverged (or damaged into NaN) would score every point
  // NaN, F1 0 without a word: refuse them, naming the layer.
  if (const std::string layer = net.firstNonFiniteLayer(); !layer.empty())
    throw Error("affordance", "weights file '" + path + "' has NaN or infinite values in layer '" + layer +
                                  "' (a training that diverged?)");
  c10::IValue note;
  if (ar.try_read("adarpg_note", note) && note.isString()) net.d->note = note.toStringRef();
  return net;
}

} // namespace adarpg
