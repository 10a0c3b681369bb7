#pragma once
/// The trained part affordance model as an episode stage: PointNet++ weights (by default the
/// ones embedded in the binary, trained by `adarpg affordance train`) scoring a part cloud
/// of any size.
#include "core/affordance/AffordanceModel.h"

#include <memory>
#include <string>

namespace adarpg {

class PointNet2;

/// Embedded weights of the part model and of the whole-object baseline (Qt resources).
extern const char* const kPartWeightsResource;        ///< ":/weights/part_affordance.pt"
extern const char* const kWholeObjectWeightsResource; ///< ":/weights/whole_object_affordance.pt"

class PointNetAffordance : public AffordanceModel {
public:
  /// Loads `weights` (a file or a Qt resource path). Throws adarpg::Error("affordance", ...)
  /// naming the file when it is missing, corrupt or of another architecture.
  explicit PointNetAffordance(const std::string& weights = kPartWeightsResource, int points = 2048);
  ~PointNetAffordance() override;

  std::string name() const override;
  /// The cloud is brought to `points` points (a seeded random subset, or every point plus
  /// repeats), scored, and every original point takes the score of its nearest scored
  /// point. Throws adarpg::Error("affordance", ...) for an empty cloud or NaN coordinates.
  std::vector<float> score(const PartCloud& cloud) override;

  const std::string& weightsFile() const { return weights_; }
  /// The note stored with the weights (how they were trained).
  std::string note() const;

private:
  std::unique_ptr<PointNet2> net_;
  std::string weights_;
  int points_;
};

} // namespace adarpg
