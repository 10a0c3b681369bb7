#include "sim/arm/KinematicChain.h"
#include "core/common/Error.h"
#include "sim/physics/UrdfPose.h"

#include <urdf_model/model.h>

#include <algorithm>

namespace adarpg::sim {
KinematicChain::KinematicChain(const urdf::ModelInterface& model, const std::string& tipLink,
                               const Eigen::Isometry3d& tool) {
  auto link = model.getLink(tipLink);
  if (!link) throw Error("sim", "arm model has no link '" + tipLink + "'");
  std::vector<urdf::JointConstSharedPtr> path;
  for (auto l = link; l->parent_joint; l = l->getParent()) path.push_back(l->parent_joint);
  std::reverse(path.begin(), path.end());

  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();
  std::vector<double> lo, up, ef;
  for (const auto& j : path) {
    pending = pending * toEigen(j->parent_to_joint_origin_transform);
    if (j->type == urdf::Joint::FIXED) continue;
    if (j->type != urdf::Joint::REVOLUTE && j->type != urdf::Joint::CONTINUOUS)
      throw Error("sim", "arm joint '" + j->name + "' must be revolute");
    joints_.push_back({pending, Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z).normalized()});
    names_.push_back(j->name);
    lo.push_back(j->limits ? j->limits->lower : -M_PI);
    up.push_back(j->limits ? j->limits->upper : M_PI);
    ef.push_back(j->limits ? j->limits->effort : 10.0);
    pending = Eigen::Isometry3d::Identity();
  }
  tipFromLast_ = pending * tool;
  lower_ = Eigen::Map<Eigen::VectorXd>(lo.data(), Eigen::Index(lo.size()));
  upper_ = Eigen::Map<Eigen::VectorXd>(up.data(), Eigen::Index(up.size()));
  effort_ = Eigen::Map<Eigen::VectorXd>(ef.data(), Eigen::Index(ef.size()));
}

Eigen::Isometry3d KinematicChain::forward(const Eigen::VectorXd& q) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < dof(); ++i)
    t = t * joints_[std::size_t(i)].origin * Eigen::AngleAxisd(q[i], joints_[std::size_t(i)].axis);
  return t * tipFromLast_;
}

Eigen::MatrixXd KinematicChain::jacobian(const Eigen::VectorXd& q) const {
  Eigen::MatrixXd J(6, dof());
  const auto n = static_cast<std::size_t>(dof());
  std::vector<Eigen::Vector3d> axes(n), points(n);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < dof(); ++i) {
    t = t * joints_[std::size_t(i)].origin;
    axes[std::size_t(i)] = t.linear() * joints_[std::size_t(i)].axis;
    points[std::size_t(i)] = t.translation();
    t = t * Eigen::AngleAxisd(q[i], joints_[std::size_t(i)].axis);
  }
  const Eigen::Vector3d tip = (t * tipFromLast_).translation();
  for (int i = 0; i < dof(); ++i) {
    J.block<3, 1>(0, i) = axes[std::size_t(i)].cross(tip - points[std::size_t(i)]);
    J.block<3, 1>(3, i) = axes[std::size_t(i)];
  }
  return J;
}

KinematicChain::IkResult KinematicChain::inverse(const Eigen::Isometry3d& target, const Eigen::VectorXd& seed,
                                                 const Eigen::VectorXd& posture, int iterations, bool reach) const {
  IkResult r;
  r.q = seed.cwiseMax(lower_).cwiseMin(upper_);
  const Eigen::VectorXd margin = Eigen::VectorXd::Constant(dof(), 0.02);
  const Eigen::VectorXd lo = lower_ + margin, hi = upper_ - margin;
  for (int it = 0; it < iterations; ++it) {
    const Eigen::Isometry3d cur = forward(r.q);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = target.translation() - cur.translation();
    const Eigen::AngleAxisd aa(target.linear() * cur.linear().transpose());
    e.tail<3>() = aa.axis() * aa.angle();
    r.positionError = e.head<3>().norm();
    r.angleError = std::abs(aa.angle());
    if (r.positionError < 2e-4 && r.angleError < 2e-3) {
      r.converged = true;
      break;
    }
    // Limit the task-space step so the linearisation stays valid.
    const double scale = std::min(1.0, 0.1 / std::max(1e-9, e.head<3>().norm() + 0.1 * e.tail<3>().norm()));
    // Two phases: first a strongly damped solve pulled toward the posture (steps stay small
    // and smooth from waypoint to waypoint, so the elbow never swings in the null space),
    // then, without the pull, a lightly damped refinement onto the target.
    // Tracking stays in the first phase throughout: its leak toward the posture is the
    // smoothness a path of small steps wants, and waypoints land within a millimetre.
    const bool refine = reach && it >= 2 * iterations / 3;
    const double pull = refine ? 0.0 : 0.1;
    Eigen::MatrixXd J = jacobian(r.q);
    Eigen::VectorXd dq;
    // A joint on its limit that the step would push further is taken out of the solve, so
    // the others make up for it instead of the step being clipped away (clamping loop).
    std::vector<bool> frozen(std::size_t(dof()), false);
    for (int pass = 0; pass < dof(); ++pass) {
      // In refinement, damping grows only near a singularity (smallest singular value below
      // 0.05); the decomposition is made only there.
      double lambda = 0.05;
      if (refine) {
        const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
        const double smin = svd.singularValues()(svd.singularValues().size() - 1);
        lambda = smin < 0.05 ? 0.05 * std::sqrt(1 - (smin / 0.05) * (smin / 0.05)) + 0.005 : 0.005;
      }
      const Eigen::MatrixXd JJt = J * J.transpose() + lambda * lambda * Eigen::MatrixXd::Identity(6, 6);
      const Eigen::MatrixXd Jpinv = J.transpose() * JJt.ldlt().solve(Eigen::MatrixXd::Identity(6, 6));
      Eigen::MatrixXd N = Eigen::MatrixXd::Identity(dof(), dof()) - Jpinv * J;
      for (int i = 0; i < dof(); ++i)
        if (frozen[std::size_t(i)]) N.row(i).setZero();
      dq = Jpinv * (scale * e) + N * (pull * (posture - r.q));
      bool changed = false;
      for (int i = 0; i < dof(); ++i)
        if (!frozen[std::size_t(i)] &&
            ((r.q[i] + dq[i] > hi[i] && dq[i] > 0) || (r.q[i] + dq[i] < lo[i] && dq[i] < 0)) &&
            (r.q[i] >= hi[i] - 1e-6 || r.q[i] <= lo[i] + 1e-6)) {
          frozen[std::size_t(i)] = true;
          J.col(i).setZero();
          changed = true;
        }
      if (!changed) break;
    }
    r.q = (r.q + dq).cwiseMax(lo).cwiseMin(hi);
  }
  return r;
}

} // namespace adarpg::sim
