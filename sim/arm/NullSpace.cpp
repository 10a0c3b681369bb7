#include "sim/arm/NullSpace.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>

namespace adarpg::sim {

Eigen::MatrixXd inverseMassMatrix(const btMultiBody& mb, const std::vector<int>& jointLinks) {
  const int n = 6 + mb.getNumDofs(); // the base's six rows come first, zero for a fixed base
  const int k = int(jointLinks.size());
  std::vector<btScalar> force(std::size_t(n), btScalar(0)), accel(std::size_t(n), btScalar(0));
  btAlignedObjectArray<btScalar> scratchR;
  btAlignedObjectArray<btVector3> scratchV;
  const auto dof = [&](int i) { return std::size_t(6 + mb.getLink(jointLinks[std::size_t(i)]).m_dofOffset); };
  Eigen::MatrixXd Minv(k, k);
  for (int j = 0; j < k; ++j) {
    std::fill(force.begin(), force.end(), btScalar(0));
    force[dof(j)] = 1;
    mb.calcAccelerationDeltasMultiDof(force.data(), accel.data(), scratchR, scratchV);
    for (int i = 0; i < k; ++i) Minv(i, j) = double(accel[dof(i)]);
  }
  if (!Minv.allFinite()) return {};
  return 0.5 * (Minv + Minv.transpose()); // symmetric up to rounding
}

Eigen::MatrixXd dynamicallyConsistentNullSpace(const Eigen::MatrixXd& J, const Eigen::MatrixXd& Minv, double damping) {
  const Eigen::Index m = J.rows(), n = J.cols();
  const Eigen::MatrixXd lambdaInv = J * Minv * J.transpose() + damping * Eigen::MatrixXd::Identity(m, m);
  const Eigen::MatrixXd Jbar = Minv * J.transpose() * lambdaInv.ldlt().solve(Eigen::MatrixXd::Identity(m, m));
  return Eigen::MatrixXd::Identity(n, n) - J.transpose() * Jbar.transpose();
}

} // namespace adarpg::sim
