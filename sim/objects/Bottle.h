#pragma once
/// A bottle whose cap turns an unknown way: a revolute cap on a prismatic lift that stays
/// locked until the cap has turned at least 85% of its thread range. Range (50-100% of the
/// limit) and direction are drawn from the seed.
#include "objects/ArticulatedObject.h"

#include <cstdint>
#include <memory>

namespace adarpg::sim {

struct BottleParams {
  double x = 0.5, y = 0.0, yaw = 0.0;     ///< pose on the table
  double bodyRadius = 0.035, bodyHeight = 0.16, neckHeight = 0.012;
  double capRadius = 0.022, capHeight = 0.026;
  int direction = +1;        ///< +1: opens counter-clockwise seen from above (about +z)
  double range = 2.0;        ///< radians of thread before the cap stops
  Eigen::Vector3f bodyRgb{0.2f, 0.5f, 0.8f}, capRgb{0.9f, 0.3f, 0.2f};

  static constexpr double kLimit = 2.5;        ///< the largest thread range, radians
  static constexpr double kUnlockFraction = 0.85;
  static constexpr double kSuccessLift = 0.025; ///< metres
  /// Draws every parameter from `seed`.
  static BottleParams fromSeed(std::uint64_t seed);
};

class Bottle : public ArticulatedObject {
public:
  Bottle(World& world, const BottleParams& params);
  ~Bottle() override;

  std::string task() const override { return "bottle"; }
  std::string instruction() const override { return "open the bottle"; }
  std::vector<FunctionalPart> parts() const override;
  Eigen::Vector3d lookAt() const override;
  Verdict judge() const override;
  std::string mechanismSummary() const override;

  double capAngle() const;  ///< radians, signed about the bottle's +z
  double lift() const;      ///< metres
  bool unlocked() const;
  const BottleParams& params() const;

private:
  struct Impl;
  std::unique_ptr<Impl> d;
};

/// URDF text of the bottle (body, lift carrier, cap) for the given parameters.
std::string bottleUrdf(const BottleParams& p);

} // namespace adarpg::sim
