#include "core/affordance/AffordanceTraining.h"
#include "core/common/Error.h"

#include <QSaveFile>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>
#include <sstream>

namespace adarpg {

void F1Counts::add(const std::vector<float>& scores, const std::vector<std::uint8_t>& labels, float threshold,
                   const std::vector<std::uint8_t>* mask) {
  if (scores.size() != labels.size() || (mask && mask->size() != labels.size()))
    throw Error("eval", "scores, labels and mask differ in number");
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (mask && !(*mask)[i]) continue;
    const bool pred = scores[i] >= threshold, truth = labels[i] != 0;
    tp += pred && truth;
    fp += pred && !truth;
    fn += !pred && truth;
  }
}

double F1Counts::f1() const {
  const double den = 2.0 * double(tp) + double(fp) + double(fn);
  return den == 0 ? 1.0 : 2.0 * double(tp) / den;
}

float balancedPositiveWeight(const std::vector<LabelledPart>& parts) {
  std::size_t pos = 0, all = 0;
  for (const auto& p : parts) {
    pos += std::size_t(std::count(p.labels.begin(), p.labels.end(), std::uint8_t(1)));
    all += p.labels.size();
  }
  if (pos == 0 || pos == all) return 1.0f;
  return float(std::sqrt(double(all - pos) / double(pos)));
}

float scheduledLearningRate(float base, int step, int total) {
  constexpr float kFloor = 0.05f;
  const double t = total > 1 ? std::clamp(double(step) / double(total - 1), 0.0, 1.0) : 0.0;
  return base * float(kFloor + (1 - kFloor) * 0.5 * (1 + std::cos(M_PI * t)));
}

TrainingResult trainAffordance(PointNet2& net, const std::vector<LabelledPart>& parts, const TrainingOptions& o) {
  if (parts.empty()) throw Error("train", "the training set is empty");
  if (o.epochs < 1 || o.batch < 1 || o.points < net.config().centres[0])
    throw Error("train", "epochs and batch must be positive and points at least the first level's " +
                             std::to_string(net.config().centres[0]) + " centres");
  if (o.checkpoint.empty()) throw Error("train", "no checkpoint file given");
  for (const auto& p : parts)
    if (p.labels.size() != p.cloud.size() || p.cloud.size() == 0 || p.cloud.normals.size() != p.cloud.size())
      throw Error("train", "part '" + p.source + "' has no labels, no points or no normals");

  std::ostringstream csv;
  csv << "epoch,step,loss\n";
  auto writeCsv = [&] {
    if (o.lossCsv.empty()) return;
    QSaveFile f(QString::fromStdString(o.lossCsv));
    const std::string s = csv.str();
    if (!f.open(QIODevice::WriteOnly) || f.write(s.data(), qint64(s.size())) != qint64(s.size()) || !f.commit())
      throw Error("train", "cannot write the loss curve '" + o.lossCsv + "'");
  };

  // A diverged step leaves NaN weights: stop before they reach the checkpoint, which keeps the
  // last finite epoch (or, in the first, whatever file was there).
  const auto diverged = [&](int e, int s, float lr, const std::string& what) {
    writeCsv();
    std::ostringstream why;
    why << what << " at epoch " << e + 1 << " step " << s + 1 << " (learning rate " << lr << "): training stopped; '"
        << o.checkpoint << "' was " << (e == 0 ? "not written" : "last written after epoch " + std::to_string(e))
        << ". Lower --lr, or look for huge coordinates in the training set";
    throw Error("train", why.str());
  };
  if (o.positiveWeight < 0 || !std::isfinite(o.positiveWeight))
    throw Error("train", "the positive weight must not be negative");
  TrainingResult r;
  r.positiveWeight = o.positiveWeight > 0 ? o.positiveWeight : balancedPositiveWeight(parts);
  if (o.progress) o.progress("positive weight " + std::to_string(r.positiveWeight));
  const auto t0 = std::chrono::steady_clock::now();
  std::mt19937_64 g(o.seed * 2654435761ull + 11);
  std::vector<std::size_t> order(parts.size());
  std::iota(order.begin(), order.end(), 0);
  const int stepsPerEpoch = int((parts.size() + o.batch - 1) / o.batch);
  int step = 0;
  for (int e = 0; e < o.epochs; ++e) {
    std::shuffle(order.begin(), order.end(), g);
    double sum = 0;
    for (int s = 0; s < stepsPerEpoch; ++s) {
      std::vector<PartCloud> clouds;
      std::vector<std::vector<std::uint8_t>> labels;
      for (std::size_t k = std::size_t(s) * o.batch; k < std::min(parts.size(), std::size_t(s + 1) * o.batch); ++k) {
        const LabelledPart& p = parts[order[k]];
        const auto idx = resampleIndices(p.cloud.size(), std::size_t(o.points), g());
        std::vector<std::uint8_t> l(idx.size());
        for (std::size_t i = 0; i < idx.size(); ++i) l[i] = p.labels[std::size_t(idx[i])];
        clouds.push_back(pickPoints(p.cloud, idx));
        labels.push_back(std::move(l));
      }
      const float lr = scheduledLearningRate(o.learningRate, step, stepsPerEpoch * o.epochs);
      const float loss = net.trainStep(clouds, labels, lr, r.positiveWeight);
      if (!std::isfinite(loss)) diverged(e, s, lr, "the loss became " + std::to_string(loss));
      r.stepLoss.push_back(loss);
      sum += loss;
      csv << e + 1 << ',' << ++step << ',' << loss << '\n';
      if (o.progress && (s % 10 == 9 || s + 1 == stepsPerEpoch)) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::ostringstream line;
        line << "epoch " << e + 1 << "/" << o.epochs << " step " << s + 1 << "/" << stepsPerEpoch << " loss " << loss
             << " lr " << lr << " (" << int(el) << " s, " << el / step << " s/step)";
        o.progress(line.str());
      }
    }
    r.epochLoss.push_back(float(sum / stepsPerEpoch));
    csv << e + 1 << ",mean," << r.epochLoss.back() << '\n';
    // The loss is taken before each step's update: the epoch's last update may be the one
    // that diverged.
    if (const std::string layer = net.firstNonFiniteLayer(); !layer.empty())
      diverged(e, stepsPerEpoch - 1, scheduledLearningRate(o.learningRate, step - 1, stepsPerEpoch * o.epochs),
               "layer '" + layer + "' became NaN or infinite");
    net.save(o.checkpoint, o.note + " epochs=" + std::to_string(e + 1) + "/" + std::to_string(o.epochs));
    writeCsv();
    if (o.progress) {
      std::ostringstream line;
      line << "epoch " << e + 1 << " mean loss " << r.epochLoss.back() << ", checkpoint " << o.checkpoint;
      o.progress(line.str());
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

} // namespace adarpg
