// The fused set-abstraction level against the same level composed of plain torch ops
// (gather, offset / radius, Linear + ReLU three times, max over each group): outputs and
// the gradients of the features and of every weight must agree.
#include "core/affordance/PointNet2.h"
#include "core/affordance/SetAbstraction.h"

#include <QtTest>

namespace {

struct Case {
  torch::Tensor xyz, feats, centres, groups;
  std::vector<torch::Tensor> wb;
  std::int64_t k = 8;
  double radius = 0.3;
};

Case makeCase(std::int64_t rows, std::int64_t c, std::int64_t s, std::uint64_t seed) {
  torch::manual_seed(seed);
  Case t;
  t.xyz = torch::rand({rows, 3}) * 2 - 1;
  t.feats = torch::randn({rows, c}).requires_grad_(true);
  t.groups = torch::randint(0, rows, {s * t.k}, torch::kLong);
  t.centres = t.xyz.index_select(0, t.groups.view({s, t.k}).select(1, 0)).clone();
  const int widths[4] = {int(3 + c), 16, 12, 20};
  for (int l = 0; l < 3; ++l) {
    t.wb.push_back((torch::randn({widths[l + 1], widths[l]}) * 0.4).requires_grad_(true));
    t.wb.push_back((torch::randn({widths[l + 1]}) * 0.1).requires_grad_(true));
  }
  return t;
}

torch::Tensor composed(const Case& t) {
  const std::int64_t s = t.centres.size(0);
  auto gx = (t.xyz.index_select(0, t.groups).view({s, t.k, 3}) - t.centres.unsqueeze(1)) / t.radius;
  auto gf = t.feats.index_select(0, t.groups).view({s, t.k, t.feats.size(1)});
  auto h = torch::cat({gx, gf}, -1);
  for (int l = 0; l < 3; ++l) h = torch::relu(torch::nn::functional::linear(h, t.wb[2 * l], t.wb[2 * l + 1]));
  return std::get<0>(h.max(1));
}

torch::Tensor fused(const Case& t) {
  return adarpg::detail::setAbstraction(t.xyz, t.feats, t.centres, t.groups, t.k, t.radius, t.wb[0], t.wb[1], t.wb[2],
                                        t.wb[3], t.wb[4], t.wb[5]);
}

std::vector<torch::Tensor> gradsOf(const Case& t, const torch::Tensor& out, const torch::Tensor& upstream) {
  std::vector<torch::Tensor> inputs{t.feats};
  inputs.insert(inputs.end(), t.wb.begin(), t.wb.end());
  return torch::autograd::grad({out}, inputs, {upstream});
}

} // namespace

class TestSetAbstraction : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void matchesComposedOps() {
    // More centres than one chunk holds (1024 / k = 128), so chunk edges are crossed.
    const Case t = makeCase(300, 5, 150, 3);
    const auto a = composed(t), b = fused(t);
    QCOMPARE(b.sizes().vec(), a.sizes().vec());
    QVERIFY2(torch::allclose(a, b, 1e-5, 1e-5), "forward differs");
    const auto up = torch::randn(a.sizes());
    const auto ga = gradsOf(t, a, up), gb = gradsOf(t, b, up);
    QCOMPARE(ga.size(), gb.size());
    for (std::size_t i = 0; i < ga.size(); ++i) {
      const double err = (ga[i] - gb[i]).abs().max().item<double>(), scale = ga[i].abs().max().item<double>();
      QVERIFY2(scale > 0, "a gradient is zero everywhere: the case tests nothing");
      QVERIFY2(err <= 1e-4 * std::max(1.0, scale), qPrintable(QString("gradient %1 differs by %2").arg(i).arg(err)));
    }
  }

  void sameResultForAnyThreadCount() {
    const Case t = makeCase(500, 4, 260, 5);
    // As the commands set them: intra-op threads split the work, products single-threaded.
    adarpg::setComputeThreads(1);
    const auto one = fused(t);
    const auto g1 = gradsOf(t, one, torch::ones(one.sizes()));
    adarpg::setComputeThreads(2);
    const auto two = fused(t);
    const auto g2 = gradsOf(t, two, torch::ones(two.sizes()));
    adarpg::setComputeThreads(1);
    QVERIFY(torch::equal(one, two));
    for (std::size_t i = 0; i < g1.size(); ++i) QVERIFY(torch::equal(g1[i], g2[i]));
  }

  void featuresWithoutGradient() {
    Case t = makeCase(100, 3, 40, 7);
    t.feats = t.feats.detach();
    const auto out = fused(t);
    const auto g = torch::autograd::grad({out}, {t.wb[0]}, {torch::ones(out.sizes())});
    QVERIFY(g[0].abs().sum().item<double>() > 0);
  }
};

QTEST_GUILESS_MAIN(TestSetAbstraction)
#include "test_set_abstraction.moc"
