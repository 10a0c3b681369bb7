#include "core/skills/GraspGeometry.h"
#include "core/common/Error.h"

#include <limits>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

namespace adarpg {
namespace {

// A fingertip's half-width (m): the fingers close from just outside the selected region, so the
// body within this of it lies between them.
constexpr double kFingertipHalfWidth = 0.01;
// Points standing this far (m) toward the hand from the grasp point, within the fingers' reach
// (m) across the approach, at least this many, are a knob or a bar the fingers close on.
constexpr double kProudHeight = 0.01, kReach = 0.04;
constexpr std::size_t kMinProudPoints = 20, kMaxProudShare = 10; // at most a tenth of the part
// The hand's full opening (m).
constexpr double kHandOpening = 0.08;
// A part this many times as long as it is across has ends; an end face is seen when the
// part's normals lean along the long axis by this much on average.
constexpr double kEndAspect = 3, kMinEndFace = 0.05;

// A score map whose best tenth scores under this share of the threshold marks nothing on the
// part (a door with no handle on it, to a model that learnt handles): the best of its near-zero
// scores is noise.
constexpr double kAbstainShare = 0.25;

// The points the paper's rule selects: those scoring at least the threshold, or the best-scoring
// tenth when none does (a weak mark is still one: a box flap grasped afresh, its best tenth at
// 0.34 to 0.40); every point, as with uniform scores, when even that tenth scores under a quarter
// of the threshold.
std::vector<std::size_t> selectPoints(const std::vector<float>& scores, double threshold) {
  std::vector<std::size_t> sel;
  for (std::size_t i = 0; i < scores.size(); ++i)
    if (scores[i] >= threshold) sel.push_back(i);
  if (!sel.empty() || scores.empty()) return sel;
  std::vector<std::size_t> idx(scores.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::sort(idx.begin(), idx.end(), [&](auto a, auto b) { return scores[a] > scores[b]; });
  const std::size_t tenth = std::max<std::size_t>(1, idx.size() / 10);
  if (scores[idx[tenth - 1]] >= kAbstainShare * threshold) {
    idx.resize(tenth);
    return idx;
  }
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i; // every point
  return idx;
}

// Dominant normals: the normal that most of the part's points agree with (within 20 degrees),
// averaged over its supporters, then the same among the normals more than 45 degrees from
// every mode found so far (another face of the part), while a mode keeps a tenth of the
// points. A mean over all normals would tilt toward the sides.
std::vector<Eigen::Vector3d> normalModes(const PartCloud& cloud, std::size_t maxModes) {
  const std::size_t n = cloud.size(), stride = std::max<std::size_t>(1, n / 400);
  const float cosTol = float(std::cos(20.0 * M_PI / 180)), cosApart = float(std::cos(45.0 * M_PI / 180));
  std::vector<Eigen::Vector3d> modes;
  std::size_t firstSupport = 0;
  while (modes.size() < maxModes) {
    const auto free = [&](const Eigen::Vector3f& v) {
      for (const auto& m : modes)
        if (v.dot(m.cast<float>()) > cosApart) return false;
      return true;
    };
    std::size_t bestSupport = 0;
    Eigen::Vector3d bestNormal = Eigen::Vector3d::UnitZ();
    for (std::size_t a = 0; a < n; a += stride) {
      const Eigen::Vector3f& na = cloud.normals[a];
      if (!free(na)) continue;
      std::size_t support = 0;
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      for (std::size_t b = 0; b < n; b += stride) {
        const Eigen::Vector3f& nb = cloud.normals[b];
        if (free(nb) && na.dot(nb) > cosTol) {
          ++support;
          sum += nb;
        }
      }
      if (support > bestSupport) {
        bestSupport = support;
        bestNormal = sum.normalized().cast<double>();
      }
    }
    if (modes.empty())
      firstSupport = bestSupport;
    else if (bestSupport == 0 || bestSupport * 10 < (n + stride - 1) / stride)
      break;
    modes.push_back(bestNormal);
    if (firstSupport == 0) break; // no normals at all: the default approach from above
  }
  return modes;
}

// Depth along the approach: the high points lie on the affordance surface itself (a cap's
// top, a lever's front face), so their mean is the surface, and fingertips sent 5 mm past it
// pinch a rim or a fin. The depth comes instead from the part's body under the selected
// region: every point of the cloud whose footprint across the approach lies within the
// selected points' footprint (at least a finger's half-width), averaged along the approach.
// Never shallower than the selected points; with every point selected (uniform scores) it is
// their mean, as before.
Eigen::Vector3d bodyDepthPoint(const PartCloud& cloud, const std::vector<std::size_t>& sel, const Eigen::Vector3d& mean,
                               const Eigen::Vector3d& normal) {
  const Eigen::Vector3d zApproach = -normal;
  auto across = [&](const Eigen::Vector3d& d) { return (d - d.dot(zApproach) * zApproach).norm(); };
  double footprint = 0;
  double selDepth = 0;
  for (auto i : sel) {
    const Eigen::Vector3d d = cloud.points[i].cast<double>() - mean;
    footprint = std::max(footprint, across(d));
    selDepth += d.dot(zApproach);
  }
  footprint += kFingertipHalfWidth;
  selDepth /= double(sel.size()); // zero up to rounding: `mean` is their mean
  double bodyDepth = 0;
  std::size_t under = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d d = cloud.points[i].cast<double>() - mean;
    if (across(d) <= footprint) {
      bodyDepth += d.dot(zApproach);
      ++under;
    }
  }
  return under > 0 ? Eigen::Vector3d(mean + std::max(0.0, bodyDepth / double(under) - selDepth) * zApproach) : mean;
}

// The closed fingertips' pad: a touch meets the outermost of the part's points within this
// radius (m) of the grasp point across the approach.
constexpr double kPadRadius = 0.015;

// `point` moved along `normal` to the outermost of the part's points under the pad; `point`
// itself where none lies farther out.
Eigen::Vector3d outerSurface(const PartCloud& cloud, const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  double out = 0;
  for (const auto& q : cloud.points) {
    const Eigen::Vector3d d = q.cast<double>() - point;
    const double h = d.dot(normal);
    if (h > out && (d - h * normal).norm() <= kPadRadius) out = h;
  }
  return point + out * normal;
}

} // namespace

std::optional<Eigen::Vector3d> narrowSide(const Eigen::Matrix3d& spread, const Eigen::Vector3d& z,
                                          const Eigen::Vector3d& y) {
  const Eigen::Vector3d u = y, v = z.cross(y);
  Eigen::Matrix<double, 3, 2> across;
  across << u, v;
  const Eigen::Matrix2d cov = across.transpose() * spread * across; // the spread seen along the approach
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> pca(cov);
  if (!(pca.eigenvalues()(0) < 0.25 * pca.eigenvalues()(1))) return std::nullopt;
  const Eigen::Vector2d minor = pca.eigenvectors().col(0);
  Eigen::Vector3d narrow = minor.x() * u + minor.y() * v;
  if (narrow.dot(y) < 0) narrow = -narrow;
  return narrow.normalized();
}

namespace {

// The scatter of the part's points that stand proud of the grasp point toward the hand (more
// than kProudHeight) within the fingers' reach across the approach: a knob or a bar on a lid.
// Zero when too few do, or too many, or when the part is narrow enough for the hand to close
// across it (its narrow side, seen along the approach, under the hand's opening).
Eigen::Matrix3d proudSpread(const PartCloud& cloud, const Eigen::Matrix3d& whole, const Eigen::Vector3d& point,
                            const Eigen::Vector3d& normal) {
  const Eigen::Vector3d u = normal.unitOrthogonal(), v = normal.cross(u);
  Eigen::Matrix<double, 3, 2> across;
  across << u, v;
  const Eigen::Matrix2d seen = across.transpose() * whole * across / double(cloud.size());
  // A uniform spread of width w has variance w^2 / 12.
  if (std::sqrt(12 * Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(seen).eigenvalues()(0)) < kHandOpening)
    return Eigen::Matrix3d::Zero();
  std::vector<Eigen::Vector3d> proud;
  for (const auto& q : cloud.points) {
    const Eigen::Vector3d d = q.cast<double>() - point;
    if (d.dot(normal) > kProudHeight && (d - d.dot(normal) * normal).norm() < kReach) proud.push_back(d);
  }
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  // A knob or a bar is a small share of the part; a tall cap's own top and upper side are not.
  if (proud.size() < kMinProudPoints || proud.size() * kMaxProudShare > cloud.size()) return spread;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& d : proud) c += d;
  c /= double(proud.size());
  for (const auto& d : proud) spread += (d - c) * (d - c).transpose();
  return spread;
}

// Approach against the normal. A parallel gripper closes across the part's narrowest extent
// seen along the approach (a bar's width, not its length; symmetry half a turn), the whole
// part's, as its faces give the approach: a handful of selected points in a bar's middle is
// round and would leave the fingers along the bar; for a round
// part any closing direction does (symmetry 0), so the finger axis stays as close to the
// current one as it can and the wrist twists no more than it must, unless a long turn since the
// last hold asks for the wrist to be unwound (approach()).
// `spread` is the part's scatter matrix about its centroid (partSpread()), the same for every
// face tried.
GraspChoice orientGrasp(const Eigen::Matrix3d& spread, const Eigen::Matrix3d& proud, std::size_t selected,
                        const Eigen::Vector3d& point, const Eigen::Vector3d& normal, const SkillParams& params,
                        const Pose& current) {
  GraspChoice g;
  g.selected = selected;
  g.point = point;
  g.normal = normal;
  const Eigen::Vector3d z = -g.normal;
  Eigen::Vector3d y = current.axis(1) - current.axis(1).dot(z) * z;
  if (y.norm() < 1e-3) y = current.axis(0) - current.axis(0).dot(z) * z;
  y.normalize();
  // Twice as long as wide: close across it. A round part with a bar standing on it (a lid's
  // handle) is closed on across the bar.
  std::optional<Eigen::Vector3d> narrow = narrowSide(spread, z, y);
  if (!narrow && proud.trace() > 0) narrow = narrowSide(proud, z, y);
  if (narrow) {
    y = *narrow;
    g.symmetry = M_PI;
  }
  const Eigen::Vector3d x = y.cross(z);
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  g.pose.orientation = Eigen::Quaterniond(R);
  g.pose.position = g.point + params.graspDepth * z;
  return g;
}

// The outward axis of an elongated part's free end, when no face found so far lies within 45
// degrees of it: a pen's cap seen from the side shows its long side most, yet is pulled off
// along its length. The part's long axis (its spread three times as long as across, or more)
// points to the free end, where the part's own surface closes over (normals along the axis);
// at the joined end it shows no such face. nullopt for a part that is not elongated, or with
// no end face seen.
std::optional<Eigen::Vector3d> freeEnd(const PartCloud& cloud, const Eigen::Matrix3d& spread,
                                       const std::vector<Eigen::Vector3d>& faces) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca(spread);
  if (!(pca.eigenvalues()(2) > kEndAspect * kEndAspect * pca.eigenvalues()(1))) return std::nullopt;
  Eigen::Vector3d axis = pca.eigenvectors().col(2).normalized();
  // The end face's points: normals within 45 degrees of the axis (a side's normals, summed
  // along a slightly tilted axis, are no end face).
  double facing = 0;
  std::size_t endPoints = 0;
  for (const auto& n : cloud.normals) {
    const double d = n.cast<double>().dot(axis);
    if (std::abs(d) <= std::cos(M_PI / 4)) continue;
    facing += d;
    ++endPoints;
  }
  if (double(endPoints) < kMinEndFace * double(cloud.size())) return std::nullopt;
  if (facing < 0) axis = -axis;
  for (const auto& f : faces)
    if (f.dot(axis) > std::cos(M_PI / 4)) return std::nullopt;
  return axis;
}

// Sum of (p - centroid)(p - centroid)^T over the part's points.
Eigen::Matrix3d partSpread(const PartCloud& cloud) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& q : cloud.points) centroid += q.cast<double>();
  centroid /= double(cloud.size());
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  for (const auto& q : cloud.points) {
    const Eigen::Vector3d d = q.cast<double>() - centroid;
    spread += d * d.transpose();
  }
  return spread;
}

// The open fingers come down on either side of the grasp point, half the hand's opening out
// along the closing axis: on a part wider than the hand (a lid with a knob, a dome) they meet
// its surface there before the tool point reaches a depth taken from the body under the whole
// part, and the approach would stop short. The grasp then goes no deeper than the highest of
// the part's points under either open fingertip: they close from there, on what stands proud
// between them.
void stopAtFingertips(const PartCloud& cloud, GraspChoice& g, const SkillParams& params) {
  const Eigen::Vector3d y = g.pose.axis(1), n = g.normal;
  double stop = -std::numeric_limits<double>::infinity();
  for (const auto& q : cloud.points) {
    const Eigen::Vector3d d = q.cast<double>() - g.point;
    const double h = d.dot(n);
    const Eigen::Vector3d flat = d - h * n;
    for (const double side : {-1.0, 1.0})
      if ((flat - side * 0.5 * kHandOpening * y).norm() < kFingertipHalfWidth) stop = std::max(stop, h);
  }
  if (!(stop > 0)) return;
  g.point += stop * n;
  g.pose.position = g.point + params.graspDepth * g.pose.axis(2);
}

// A part stands level, or has not sunk, within this height (m).
constexpr double kRaisedHeight = 0.003;

/// What a part stands proud of itself by (m) for a grasp to go for what stands out.
constexpr double kProudGrasp = 0.01;

// The cloud's points' heights along `n`, their median and their top.
struct Heights {
  std::vector<double> along;
  double median = 0, top = 0;
  double raised() const { return median + 0.5 * (top - median); } ///< where the raised points start
};

Heights heightsAlong(const PartCloud& cloud, const Eigen::Vector3d& n) {
  Heights h;
  h.along.resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) h.along[i] = cloud.points[i].cast<double>().dot(n);
  std::vector<double> sorted = h.along;
  std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 2), sorted.end());
  h.median = sorted[sorted.size() / 2];
  h.top = *std::max_element(h.along.begin(), h.along.end());
  return h;
}

// The mean of the cloud's points whose `value` is at least `least`, and how many there are.
std::pair<Eigen::Vector3d, std::size_t> meanWhere(const PartCloud& cloud, const std::vector<double>& value,
                                                  double least) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (value[i] >= least) {
      sum += cloud.points[i].cast<double>();
      ++count;
    }
  return {count > 0 ? Eigen::Vector3d(sum / double(count)) : sum, count};
}

// `touch` moved across its approach to `target` and out to the part's surface there; nullopt
// where `target` lies under the fingertip pad's middle already.
std::optional<GraspChoice> touchMovedTo(const PartCloud& cloud, const GraspChoice& touch,
                                        const Eigen::Vector3d& target) {
  const Eigen::Vector3d n = touch.normal;
  const Eigen::Vector3d across = (target - touch.point) - (target - touch.point).dot(n) * n;
  if (across.norm() <= 0.5 * kPadRadius) return std::nullopt;
  GraspChoice g = touch;
  g.point = touch.point + across;
  g.surface = outerSurface(cloud, g.point, n);
  g.pose.position += across;
  return g;
}

} // namespace

std::vector<GraspChoice> graspCandidates(const PartCloud& cloud, const std::vector<float>& scores,
                                         const SkillParams& params, const Pose& current, std::size_t maxCount,
                                         const std::optional<Eigen::Vector3d>& mount) {
  if (cloud.size() == 0) throw Error("afford", "the part cloud is empty: no grasp can be chosen");
  if (scores.size() != cloud.size())
    throw Error("afford", "affordance gave " + std::to_string(scores.size()) + " scores for " +
                              std::to_string(cloud.size()) + " points");
  const std::vector<std::size_t> sel = selectPoints(scores, params.scoreThreshold);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (auto i : sel) mean += cloud.points[i].cast<double>();
  mean /= double(sel.size());
  // The approach is against the faces of the whole part, most supported first: the selected
  // points say where on the part the hand goes, not which way it comes. A part model's high
  // scores spill over edges (a knob's rim, a handle's upper side, a lever's end), and their own
  // normals, or those of the points around them, then tilt the approach 25-35 degrees off the
  // face the hand meets, which stops the fingers short of it. With every point selected
  // (uniform scores) this is the same rule.
  const Eigen::Matrix3d spread = partSpread(cloud);
  std::vector<Eigen::Vector3d> faces = normalModes(cloud, std::max<std::size_t>(1, maxCount));
  // A rounded part (a bar handle, a knob's rim) shows the camera the side that faces it, and its
  // first face leans that way (32 degrees on a cabinet handle seen from beside the arm); the
  // surface it stands on does not.
  // Its own face stays next, where the arm cannot come at the part along the mount's normal.
  const auto nearMount = [&](const Eigen::Vector3d& f) { return f.dot(*mount) > std::cos(M_PI / 4); };
  const bool onMount = mount && nearMount(faces.front());
  if (onMount) faces.insert(faces.begin(), mount->normalized());
  // A part seen side-on (a small handle near a door's far edge shows the camera its side) may
  // show no face along the mount's normal; coming at it against the mount is still a way in,
  // tried after the faces it shows.
  if (mount && std::none_of(faces.begin(), faces.end(), nearMount)) faces.push_back(mount->normalized());
  std::vector<GraspChoice> out;
  if (const auto end = freeEnd(cloud, spread, faces)) faces.push_back(*end);
  for (const auto& n : faces) {
    const Eigen::Vector3d point = bodyDepthPoint(cloud, sel, mean, n);
    out.push_back(orientGrasp(spread, proudSpread(cloud, spread, point, n), sel.size(), point, n, params, current));
    stopAtFingertips(cloud, out.back(), params);
    out.back().surface = outerSurface(cloud, out.back().point, n);
  }
  out.front().onMount = onMount;
  return out;
}

GraspChoice chooseGrasp(const PartCloud& cloud, const std::vector<float>& scores, const SkillParams& params,
                        const Pose& current) {
  return graspCandidates(cloud, scores, params, current, 1).front();
}

GraspChoice tiltedAlongBar(const GraspChoice& grasp, double angle, const SkillParams& params) {
  GraspChoice g = grasp;
  g.pose.orientation = grasp.pose.orientation * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY());
  g.pose.position = g.point + params.graspDepth * g.pose.axis(2);
  return g;
}

std::optional<GraspChoice> raisedEnd(const PartCloud& cloud, const GraspChoice& touch) {
  if (cloud.size() == 0) return std::nullopt;
  const Heights h = heightsAlong(cloud, touch.normal);
  if (h.top - h.median < kRaisedHeight) return std::nullopt;
  return touchMovedTo(cloud, touch, meanWhere(cloud, h.along, h.raised()).first);
}

std::optional<std::vector<float>> proudPoints(const PartCloud& cloud, const Eigen::Vector3d& normal) {
  if (cloud.size() == 0) return std::nullopt;
  const Heights h = heightsAlong(cloud, normal);
  if (h.top - h.median < kProudGrasp) return std::nullopt;
  std::vector<float> scores(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) scores[i] = h.along[i] >= h.raised() ? 1.0f : 0.0f;
  return scores;
}

std::optional<GraspChoice> sunkenEnd(const PartCloud& before, const PartCloud& after, const GraspChoice& touch) {
  if (before.size() == 0 || after.size() == 0) return std::nullopt;
  const Eigen::Vector3d n = touch.normal;
  // Each point of a face toward the hand seen now against the point of such a face seen before
  // nearest to it across the approach, where one lies within kSameSpot: a side face, seen from
  // another place, would stand for a sinking top.
  constexpr double kSameSpot = 0.003, kFacing = 0.8;
  const auto facing = [&](const PartCloud& c, std::size_t i) {
    return c.normals.size() != c.points.size() || double(c.normals[i].cast<double>().dot(n)) > kFacing;
  };
  std::vector<double> sank(after.size(), 0.0);
  double most = 0;
  for (std::size_t i = 0; i < after.size(); ++i) {
    if (!facing(after, i)) continue;
    const Eigen::Vector3d q = after.points[i].cast<double>();
    double best = kSameSpot * kSameSpot;
    for (std::size_t j = 0; j < before.size(); ++j) {
      if (!facing(before, j)) continue;
      const Eigen::Vector3d d = q - before.points[j].cast<double>();
      const double h = d.dot(n), across = (d - h * n).squaredNorm();
      if (across < best) {
        best = across;
        sank[i] = -h;
      }
    }
    most = std::max(most, sank[i]);
  }
  if (most < kRaisedHeight) return std::nullopt;
  const auto [middle, count] = meanWhere(after, sank, 0.5 * most);
  if (count * 20 < after.size()) return std::nullopt; // a few stray points are no end of the part
  return touchMovedTo(after, touch, middle);
}

double widthBetweenFingers(const PartCloud& cloud, const GraspChoice& grasp, double radius) {
  const Eigen::Vector3d y = grasp.pose.axis(1), z = grasp.pose.axis(2);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& q : cloud.points) {
    const Eigen::Vector3d d = q.cast<double>() - grasp.point;
    if ((d - d.dot(z) * z).norm() > radius) continue;
    lo = std::min(lo, d.dot(y));
    hi = std::max(hi, d.dot(y));
  }
  return hi >= lo ? hi - lo : 0.0;
}

Pose backedOff(const Pose& pose, double distance) {
  Pose q = pose;
  q.position -= distance * pose.axis(2);
  return q;
}

} // namespace adarpg
