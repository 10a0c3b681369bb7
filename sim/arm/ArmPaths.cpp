#include "sim/arm/ArmPaths.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace adarpg::sim {

std::vector<Eigen::VectorXd> linePath(const KinematicChain& chain, const Eigen::Isometry3d& start,
                                      const Eigen::VectorXd& from, const Eigen::VectorXd& posture,
                                      const Eigen::Isometry3d& goal, double maxJump, std::string& why) {
  const double dist = (goal.translation() - start.translation()).norm();
  const double ang = Eigen::AngleAxisd(goal.linear() * start.linear().transpose()).angle();
  const int n = std::max(1, int(std::ceil(std::max(dist / 0.005, ang / 0.05))));
  std::vector<Eigen::VectorXd> path{from};
  const Eigen::Quaterniond qa(start.linear()), qb(goal.linear());
  for (int k = 1; k <= n; ++k) {
    const double s = double(k) / n;
    Eigen::Isometry3d w = Eigen::Isometry3d::Identity();
    w.linear() = qa.slerp(s, qb).toRotationMatrix();
    w.translation() = (1 - s) * start.translation() + s * goal.translation();
    auto ik = chain.inverse(w, path.back(), posture);
    // The damped, posture-pulled solve can stall a few millimetres short where the arm is
    // poorly conditioned or a joint sits on its limit (a door swinging the hand round); the
    // solve with its exact refinement then lands on the waypoint, unless that takes a jump
    // in the joints too large for the controller: under Cartesian impedance a jump in the
    // null space only moves the elbow (the tool target is the waypoint's either way, and the
    // posture pull is compliant), under joint impedance it would swing the tool.
    if (ik.positionError > 0.003 || ik.angleError > 0.03) {
      auto exact = chain.inverse(w, path.back(), posture, 200, true);
      if (exact.positionError <= 0.003 && exact.angleError <= 0.03 &&
          (exact.q - path.back()).cwiseAbs().maxCoeff() < maxJump)
        ik = exact;
    }
    if (ik.positionError > 0.003 || ik.angleError > 0.03) {
      why = "no inverse-kinematics solution at " + std::to_string(int(100 * s)) + "% of the path";
      return {};
    }
    path.push_back(ik.q);
  }
  return path;
}

// Room to every end stop counts, which the motions after a grasp (a pull toward the base, a
// turn) need; the wrist's roll most of all. A wrist folded back near pi (joint 6) is penalised too: there the
// axes of joints 5 and 7 nearly coincide, the hand cannot turn about one direction, and a held
// door or window that turns the hand as it swings stalls the pull a few tenths of a radian in.
double postureCost(const KinematicChain& chain, const Eigen::VectorXd& now, const Eigen::VectorXd& qq) {
  const int dof = chain.dof();
  const Eigen::VectorXd room = (qq - chain.lower()).cwiseMin(chain.upper() - qq);
  double cost = 0.5 * (qq - now).norm() + 2.0 * std::max(0.0, 1.5 - room[dof - 1]);
  for (int i = 0; i < dof - 1; ++i) cost += 4.0 * std::max(0.0, 1.0 - room[i]);
  cost += 4.0 * std::max(0.0, 0.6 - std::abs(std::sin(qq[5])));
  return cost;
}

std::optional<Eigen::VectorXd> freeGoal(const KinematicChain& chain, const Eigen::Isometry3d& goal,
                                        std::vector<Eigen::VectorXd> seeds, const Eigen::VectorXd& now) {
  const int dof = chain.dof();
  std::uint32_t state = 12345; // fixed seeds: a plan depends only on the scene
  for (int s = 0; s < 24; ++s) {
    Eigen::VectorXd q0(dof);
    for (int i = 0; i < dof; ++i) {
      state = state * 1664525u + 1013904223u;
      const double u = double(state >> 8) / double(1u << 24);
      q0[i] = chain.lower()[i] + (0.15 + 0.7 * u) * (chain.upper()[i] - chain.lower()[i]);
    }
    seeds.push_back(q0);
  }
  std::optional<Eigen::VectorXd> best;
  double bestCost = 1e9;
  for (const auto& seed : seeds) {
    const auto ik = chain.inverse(goal, seed, seed, 400, true);
    if (ik.positionError > 0.002 || ik.angleError > 0.02) continue;
    const double cost = postureCost(chain, now, ik.q);
    if (cost < bestCost) {
      bestCost = cost;
      best = ik.q;
    }
  }
  return best;
}

} // namespace adarpg::sim
