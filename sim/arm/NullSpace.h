#pragma once
/// The joint-space inverse mass matrix of a Bullet multibody and the dynamically consistent
/// null-space projector built from it, for redundant arms under operational-space control.
/// Internal to adarpg_sim (it includes Bullet).
#include <Eigen/Dense>
#include <vector>

class btMultiBody;

namespace adarpg::sim {

/// The block of M^-1 that belongs to the joints whose child links are `jointLinks` (one DoF
/// each), every other joint of `mb` free to move: column j is the acceleration a unit torque
/// at joint j gives. Read from Bullet's articulated-body factorisation of the last step
/// (btMultiBody::calcAccelerationDeltasMultiDof), so `mb` must have been stepped once; empty
/// when it gives no finite answer.
Eigen::MatrixXd inverseMassMatrix(const btMultiBody& mb, const std::vector<int>& jointLinks);

/// N = I - J^T Jbar^T with Jbar = M^-1 J^T (J M^-1 J^T)^-1. A torque N tau accelerates the
/// point J belongs to by nothing (J M^-1 N tau = 0), so a null-space posture pull cannot push
/// on what the tool holds; `damping` regularises J M^-1 J^T near a singular posture.
Eigen::MatrixXd dynamicallyConsistentNullSpace(const Eigen::MatrixXd& J, const Eigen::MatrixXd& Minv,
                                               double damping = 1e-4);

} // namespace adarpg::sim
