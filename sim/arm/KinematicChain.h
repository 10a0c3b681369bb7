#pragma once
/// Forward kinematics, the geometric Jacobian and damped-least-squares inverse kinematics of
/// a serial chain read from a URDF model (base link to a tip link plus a tool offset).
#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace urdf {
class ModelInterface;
}

namespace adarpg::sim {

class KinematicChain {
public:
  /// Chain of the movable joints from the model's root to `tipLink`; `tool` is the tool
  /// frame in the tip link's frame. Throws adarpg::Error when `tipLink` is missing.
  KinematicChain(const urdf::ModelInterface& model, const std::string& tipLink, const Eigen::Isometry3d& tool);

  int dof() const { return static_cast<int>(joints_.size()); }
  const std::vector<std::string>& jointNames() const { return names_; }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }
  const Eigen::VectorXd& effort() const { return effort_; }

  /// Tool pose in the base frame.
  Eigen::Isometry3d forward(const Eigen::VectorXd& q) const;
  /// 6 x dof geometric Jacobian (linear rows first) of the tool point, base frame.
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) const;

  struct IkResult {
    Eigen::VectorXd q;
    double positionError = 0; ///< metres
    double angleError = 0;    ///< radians
    bool converged = false;
  };
  /// Solves for `target` from `seed`, pulled toward `posture` in the null space and kept
  /// inside the joint limits. Tracking (small steps along a path) keeps the pull and strong
  /// damping throughout; `reach` (a far target) ends with a light, unpulled refinement that
  /// lands on the target exactly.
  IkResult inverse(const Eigen::Isometry3d& target, const Eigen::VectorXd& seed, const Eigen::VectorXd& posture,
                   int iterations = 200, bool reach = false) const;

private:
  struct Joint {
    Eigen::Isometry3d origin; ///< fixed transform from the previous movable joint's frame
    Eigen::Vector3d axis;
  };
  std::vector<Joint> joints_;
  Eigen::Isometry3d tipFromLast_; ///< last movable joint frame -> tool
  std::vector<std::string> names_;
  Eigen::VectorXd lower_, upper_, effort_;
};

} // namespace adarpg::sim
