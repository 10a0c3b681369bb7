#pragma once
/// A scene the episode acts in: a camera, an arm, and (in simulation) a judge of success.
#include "core/geometry/Camera.h"
#include "core/robot/Arm.h"
#include "core/robot/SceneSnapshot.h"
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace adarpg {

class RgbdCamera {
public:
  virtual ~RgbdCamera() = default;
  virtual std::string name() const = 0;
  virtual Frame capture() = 0;
};

/// The simulator's success check; its verdict is the only source of "success".
struct Verdict {
  bool success = false;
  double progress = 0;   ///< the task's measured quantity (e.g. lift in metres)
  double threshold = 0;  ///< value the quantity must exceed
  std::string quantity;  ///< e.g. "cap lift (m)"
  std::string mechanism; ///< the hidden mechanism and its final state (diagnostics only)
};

/// A functional part the scene declares (ground truth of the simulator, or a real cell's
/// annotation): what a person may call it, for grounding an instruction to a link.
struct DeclaredPart {
  std::string link;                 ///< link name in the object's model, e.g. "link_2"
  std::string kind;                 ///< handle, knob, cap, lid, button, switch
  std::string name;                 ///< e.g. "power button"; the kind when the file gives none
  std::vector<std::string> aliases; ///< other words a person would use, e.g. {"start button"}
  /// When not empty: only this region of the link is the part (a drawer's handle); the camera
  /// labels it "<object>/<link>:<region>".
  std::string region;
};

/// The camera's label of a part within its object ("<object>/" precedes it): the link, or
/// "<link>:<region>" for a region of it.
inline std::string partLabel(const std::string& link, const std::string& region) {
  return region.empty() ? link : link + ":" + region;
}

class Environment {
public:
  virtual ~Environment() = default;
  virtual std::string task() const = 0;
  /// Instruction given to the reasoner, e.g. "open the bottle".
  virtual std::string instruction() const = 0;
  virtual RgbdCamera& camera() = 0;
  virtual Arm& arm() = 0;
  virtual Verdict judge() = 0;
  /// The scene's shapes and poses now, for live viewers; empty where the scene cannot say
  /// (a real robot). Called on the thread that steps the scene.
  virtual SceneSnapshot sceneSnapshot() { return {}; }
  /// Adds a function called on the stepping thread after every physics step, so that a viewer
  /// can sample sceneSnapshot() while a skill runs. Scenes without steps never call it.
  virtual void addStepObserver(std::function<void()> observer) { (void)observer; }
  /// Every limit hit, refusal and stop the robot reported so far, each with its reason, for the
  /// episode record. Empty for a scene that enforces no limits of its own (the simulator).
  virtual std::vector<std::string> safetyEvents() const { return {}; }
  /// The functional parts the scene's object declares; empty where nothing is declared.
  virtual std::vector<DeclaredPart> declaredParts() const { return {}; }
};

} // namespace adarpg
