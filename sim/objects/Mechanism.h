#pragma once
/// The hidden mechanism of a declared object at run time: joint limits held as constraints,
/// Coulomb friction as bounded motors, springs as joint torques, and the lock and set rules
/// evaluated after every physics step. Internal to sim/objects.
#include "sim/objects/ObjectDescription.h"

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

class btMultiBodyJointLimitConstraint;
class btMultiBodyJointMotor;

namespace adarpg::sim {

class World;
struct Body;

class Mechanism {
public:
  /// Installs the limits of the movable joints of `links`, the friction of `rules` and the
  /// step hooks on `body` in `world`; the rules' conditions are evaluated in `ctx`, whose
  /// joint variables are kept at the joint positions. The mechanism must outlive the world's
  /// steps: the hooks refer to it.
  Mechanism(World& world, Body& body, const std::vector<LinkSpec>& links, std::vector<Rule> rules,
            ExpressionContext& ctx);
  ~Mechanism();
  Mechanism(const Mechanism&) = delete;
  Mechanism& operator=(const Mechanism&) = delete;

  /// Sets the context's joint variables to the joints' current positions.
  void updateJointVariables();
  /// Movable joint -> multibody link, in name order.
  const std::map<std::string, int>& joints() const { return jointLink_; }
  bool movable(const std::string& joint) const { return jointLink_.count(joint) > 0; }
  double position(const std::string& joint) const;
  /// True while the lock rule on `joint` holds it closed.
  bool locked(const std::string& joint) const;
  /// The first rule that failed to evaluate; empty while none has.
  const std::string& ruleError() const { return ruleError_; }

private:
  void applyRules();
  void applySprings(); ///< and the joints' own damping
  void projectOntoLimits();

  struct RuleState {
    Rule rule;
    bool released = false; ///< a latched lock once let go
  };

  World& world_;
  Body& body_;
  ExpressionContext& ctx_;
  std::vector<RuleState> rules_;
  std::map<std::string, int> jointLink_;
  std::map<std::string, std::unique_ptr<btMultiBodyJointLimitConstraint>> limits_;
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> frictions_;
  std::map<std::string, std::pair<double, double>> range_; ///< joint -> declared limits
  std::map<std::string, double> start_;                    ///< joint -> start position, where a lock holds it
  std::vector<std::pair<int, double>> damping_;            ///< link -> viscous damping of its joint
  std::map<std::string, bool> isLocked_;
  std::string ruleError_;
};

} // namespace adarpg::sim
