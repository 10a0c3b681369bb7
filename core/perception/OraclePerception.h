#pragma once
/// Oracle grounding and segmentation from the simulator's per-pixel link ids.
/// Not a perception model: it reads ground truth, and says so in its name.
#include "core/perception/Grounding.h"

namespace adarpg {

/// Maps the words of a part description to a declared part and returns its link's box.
/// With the scene's declared parts it grounds only those, by their name, aliases, kind or
/// link name found in the text as whole words (never a fixture such as the table); a scene
/// that declares none is grounded by the text's words against every link name.
class OracleGrounder : public Grounder {
public:
  std::string name() const override { return "oracle"; }
  std::vector<Box> ground(const Frame& frame, const std::string& text) override;
  void setDeclaredParts(const std::vector<DeclaredPart>& parts) override { parts_ = parts; }

  /// The declared part `text` names: the earliest-mentioned (of names at the same place the
  /// longest, then the earliest declared); -1 when it names none.
  static int namedPart(const std::string& text, const std::vector<DeclaredPart>& parts);

private:
  std::vector<DeclaredPart> parts_;
};

/// Returns the pixels inside the box that belong to the link filling most of it.
class OracleSegmenter : public Segmenter {
public:
  std::string name() const override { return "oracle"; }
  Mask segment(const Frame& frame, const Box& box) override;
};

} // namespace adarpg
