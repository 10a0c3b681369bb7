#include "core/affordance/PointNetAffordance.h"
#include "core/affordance/PointNet2.h"
#include "core/affordance/PointOps.h"
#include "core/common/Error.h"
#include "core/geometry/CloudNormals.h"

#include <QFileInfo>

namespace adarpg {

const char* const kPartWeightsResource = ":/weights/part_affordance.pt";
const char* const kWholeObjectWeightsResource = ":/weights/whole_object_affordance.pt";

PointNetAffordance::PointNetAffordance(const std::string& weights, int points)
    : net_(std::make_unique<PointNet2>(PointNet2::load(weights))), weights_(weights), points_(points) {
  if (points_ < net_->config().centres[0])
    throw Error("affordance",
                "the model needs at least " + std::to_string(net_->config().centres[0]) + " points per cloud");
}

PointNetAffordance::~PointNetAffordance() = default;

std::string PointNetAffordance::name() const {
  return "pointnet2:" + QFileInfo(QString::fromStdString(weights_)).fileName().toStdString();
}

std::string PointNetAffordance::note() const { return net_->note(); }

std::vector<float> PointNetAffordance::score(const PartCloud& cloud) {
  const std::size_t n = cloud.size();
  if (n == 0) throw Error("affordance", "the part cloud is empty");
  for (const auto& p : cloud.points)
    if (!p.allFinite()) throw Error("affordance", "the part cloud has a point with a NaN or infinite coordinate");
  // A cloud that came without normals (a bare PLY) gets them as backProject() gives them.
  PartCloud oriented;
  const bool hasNormals = cloud.normals.size() == n;
  if (!hasNormals) {
    oriented.points = cloud.points;
    oriented.viewpoint = cloud.viewpoint;
    estimateNormals(oriented);
  }
  const PartCloud& in = hasNormals ? cloud : oriented;
  // A fixed seed: the same cloud always gets the same scores.
  const auto idx = resampleIndices(n, std::size_t(points_), 0x5eed);
  const PartCloud sample = pickPoints(in, idx);
  const std::vector<float> s = net_->predict({sample}).front();
  if (n < 3) return std::vector<float>(n, s.front());
  // Copies of one point score alike (same position, same features), so the nearest scored
  // point is the point itself whenever it was sampled.
  std::vector<float> known(3 * sample.size()), queries(3 * n);
  for (std::size_t i = 0; i < sample.size(); ++i)
    for (int k = 0; k < 3; ++k) known[3 * i + k] = sample.points[i][k];
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) queries[3 * i + k] = in.points[i][k];
  const auto nn = pointops::threeNearest(queries.data(), std::int64_t(n), known.data(), std::int64_t(sample.size()));
  std::vector<float> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = s[std::size_t(nn.index[3 * i])];
  return out;
}

} // namespace adarpg
