// The embedded grounder on objects of the kinds real models bring (a cabinet with drawers side by
// side, a panel with a raised button beside a printed icon, a slider in its slot, a lid with a
// knob), built by the test from primitive shapes and drawn by the simulator's camera; the truth
// is the camera's link ids, which the grounder never reads.
#include "sim/SimScene.h"
#include "tests/MaskFixtures.h"
#include "core/perception/EmbeddedPerception.h"

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>

using namespace adarpg;
using namespace adarpg::test;

namespace {

double meanColumn(const Mask& m) {
  double sum = 0, n = 0;
  for (std::size_t i = 0; i < m.data.size(); ++i)
    if (m.data[i]) sum += double(i % std::size_t(m.width)), ++n;
  return n ? sum / n : -1;
}

Mask find(const Frame& f, const std::string& text) {
  auto cache = std::make_shared<PartRegionCache>();
  EmbeddedGrounder grounder(cache);
  EmbeddedSegmenter segmenter(cache);
  const auto boxes = grounder.ground(f, text);
  if (boxes.empty()) return Mask{f.width, f.height, std::vector<std::uint8_t>(std::size_t(f.width) * f.height, 0)};
  return segmenter.segment(f, boxes.front());
}

/// A declarative object: its links' JSON, one part, one prismatic joint judged.
std::string objectFile(const QTemporaryDir& dir, const std::string& name, const std::string& lookAt,
                       const std::string& links, const std::string& part, const std::string& joint,
                       const std::string& camera = "") {
  const std::string path = dir.filePath(QString::fromStdString(name + ".json")).toStdString();
  std::ofstream(path) << R"({"task": ")" << name << R"(", "instruction": "open it", "pose": {"xyz": [0.6, 0, 0]},
  "look_at": )" << lookAt
                      << (camera.empty() ? "" : R"(, "camera": )" + camera) << R"(, "links": )" << links
                      << R"(, "parts": [)" << part << R"(],
  "success": {"when": ")"
                      << joint << R"( > 0.05", "value": ")" << joint
                      << R"(", "threshold": 0.05, "quantity": "travel"}})";
  return path;
}

Frame capture(const std::string& file) {
  sim::SceneOptions options;
  options.objectFile = file;
  sim::SimScene scene("", 0, options);
  return scene.camera().capture();
}

/// The IoU of the grounder's mask for `text` with `link`'s pixels in the frame of `file`; -1
/// when `link` shows no more than `minPixels` pixels.
double describedIou(const std::string& file, const std::string& link, std::size_t minPixels, const std::string& text) {
  const Frame f = capture(file);
  const Mask truth = linkMask(f, link);
  if (truth.count() <= minPixels) return -1;
  return iou(find(f, text), truth);
}

/// A wooden cabinet facing the camera (+x): two drawers side by side at the top, each with a
/// short grey bar handle standing 2.5 cm out of its front, and a door below with an upright one.
std::string cabinet(const QTemporaryDir& dir) {
  auto drawer = [](const std::string& name, double y) {
    const std::string ys = std::to_string(y);
    return R"({"name": ")" + name + R"(", "mass": 1, "joint": {"name": ")" + name +
           R"(_slide", "type": "prismatic", "parent": "body", "axis": [1, 0, 0], "lower": 0, "upper": 0.3},
      "shapes": [{"box": [0.02, 0.27, 0.12], "xyz": [0.16, )" +
           ys + R"(, 0.42], "rgb": [0.55, 0.33, 0.18]},
                 {"box": [0.025, 0.08, 0.012], "xyz": [0.1825, )" +
           ys + R"(, 0.44], "rgb": [0.72, 0.72, 0.72]}]})";
  };
  const std::string links = R"([{"name": "body", "mass": 10, "shapes": [{"box": [0.3, 0.6, 0.5], "xyz": [0, 0, 0.25],
      "rgb": [0.5, 0.3, 0.16]}]}, )" +
                            drawer("drawer_a", 0.145) + ", " + drawer("drawer_b", -0.145) + R"(,
    {"name": "door", "mass": 1, "joint": {"name": "hinge", "type": "revolute", "parent": "body", "xyz": [0.16, 0.28, 0],
      "axis": [0, 0, 1], "lower": 0, "upper": 1.5},
      "shapes": [{"box": [0.02, 0.56, 0.3], "xyz": [0, -0.28, 0.18], "rgb": [0.55, 0.33, 0.18]},
                 {"box": [0.025, 0.012, 0.08], "xyz": [0.0225, -0.5, 0.25], "rgb": [0.72, 0.72, 0.72]}]}])";
  return objectFile(dir, "test_cabinet", "[0.1, 0, 0.3]", links, R"({"link": "drawer_a", "kind": "handle"})",
                    "drawer_a_slide");
}

/// A wooden cabinet facing the camera (+x) with two doors side by side, each with an upright grey
/// bar handle 1.5 cm out of it at its inner edge (links handle_a, handle_b), and above them a
/// fixed drawer front, 42 cm wide and 3 cm out of the cabinet, over door_a's half and beyond:
/// elongated, standing out of a surface and further to door_a's side than its handle.
std::string twoDoorCabinet(const QTemporaryDir& dir) {
  auto door = [](const std::string& name, double side) {
    const std::string s = side > 0 ? "" : "-";
    return R"({"name": ")" + name + R"(", "mass": 1, "joint": {"name": ")" + name +
           R"(_hinge", "type": "revolute", "parent": "body", "xyz": [0.155, )" + s +
           R"(0.3, 0], "axis": [0, 0, 1], "lower": 0, "upper": 1.5},
      "shapes": [{"box": [0.01, 0.29, 0.28], "xyz": [0, )" +
           (side > 0 ? "-" : "") + R"(0.145, 0.2], "rgb": [0.55, 0.33, 0.18]}]},
     {"name": "handle_)" +
           name.substr(name.size() - 1) + R"(", "mass": 0.1, "joint": {"name": ")" + name +
           R"(_handle", "type": "fixed", "parent": ")" + name + R"("},
      "shapes": [{"box": [0.015, 0.012, 0.1], "xyz": [0.0125, )" +
           (side > 0 ? "-" : "") + R"(0.27, 0.2], "rgb": [0.72, 0.72, 0.72]}]})";
  };
  const std::string links = R"([{"name": "body", "mass": 10, "shapes": [
      {"box": [0.3, 0.6, 0.5], "xyz": [0, 0, 0.25], "rgb": [0.5, 0.3, 0.16]},
      {"box": [0.03, 0.42, 0.1], "xyz": [0.165, 0.06, 0.42], "rgb": [0.62, 0.3, 0.2]}]}, )" +
                            door("door_a", 1) + ", " + door("door_b", -1) + "]";
  return objectFile(dir, "test_two_doors", "[0.1, 0, 0.25]", links, R"({"link": "door_a", "kind": "handle"})",
                    "door_a_hinge", "[0.8, 0.15, 0.45]");
}

/// A drawer front (wood) with a grey bar handle 2.5 cm out of it on two posts of a darker,
/// warmer grey (link "posts"): the shade a handle's posts have where they meet the wood.
std::string drawerWithPosts(const QTemporaryDir& dir) {
  const std::string links = R"([{"name": "body", "mass": 10, "shapes": [{"box": [0.3, 0.4, 0.3], "xyz": [0, 0, 0.15],
      "rgb": [0.55, 0.33, 0.18]}]},
    {"name": "bar", "mass": 0.1, "joint": {"name": "slide", "type": "prismatic", "parent": "body", "axis": [1, 0, 0],
      "lower": 0, "upper": 0.3},
      "shapes": [{"box": [0.012, 0.12, 0.012], "xyz": [0.169, 0, 0.22], "rgb": [0.7, 0.64, 0.6]}]},
    {"name": "posts", "mass": 0.1, "joint": {"name": "posts_fixed", "type": "fixed", "parent": "bar"},
      "shapes": [{"box": [0.02, 0.016, 0.016], "xyz": [0.16, 0.052, 0.22], "rgb": [0.3, 0.25, 0.21]},
                 {"box": [0.02, 0.016, 0.016], "xyz": [0.16, -0.052, 0.22], "rgb": [0.3, 0.25, 0.21]}]}])";
  return objectFile(dir, "test_posts", "[0.1, 0, 0.2]", links, R"({"link": "bar", "kind": "handle"})", "slide");
}

} // namespace

class TestEmbeddedParts : public QObject {
  Q_OBJECT
private Q_SLOTS:
  // A drawer's handle covers a few hundred of the cabinet's pixels, far under 0.5% of them, yet
  // it stands out of the front: a part, not a sliver along a seam. The text names a drawer, so
  // of the three handles it is one running across a drawer front, not the door's upright one;
  // "left" and "right" (as the camera sees them) tell the two drawers apart.
  void drawerHandlesByTheirPlace() {
    QTemporaryDir dir;
    const Frame f = capture(cabinet(dir));
    const Mask a = linkMask(f, "drawer_a"), b = linkMask(f, "drawer_b"), door = linkMask(f, "door");
    QVERIFY(a.count() > 0 && b.count() > 0 && door.count() > 0);
    const bool aIsRight = meanColumn(a) > meanColumn(b);
    const std::string tail = ", a handle, of the object in front of the robot arm, not the object's body or the table.";
    for (const bool right : {true, false}) {
      const std::string text = std::string("The functional part is the drawer, also called the top ") +
                               (right ? "right" : "left") + " drawer" + tail;
      const Mask m = find(f, text);
      const Mask& want = right == aIsRight ? a : b;
      QVERIFY2(m.count() > 20, text.c_str());
      QVERIFY2(inside(m, want) > 0.9, text.c_str());
      // The handle, not the drawer front around it.
      QVERIFY2(double(m.count()) < 0.4 * double(want.count()), text.c_str());
    }
    // Without a place word, still a drawer's handle, never the door's.
    const Mask any = find(f, "The functional part is the drawer" + tail);
    QVERIFY(inside(any, a) + inside(any, b) > 0.9);
    QVERIFY(inside(any, door) < 0.1);
  }

  // A button raised 1.5 mm out of a panel of about its colour is a part of its own (a step too
  // low for a depth jump, between parallel faces), not a shade of the panel; a red icon printed
  // flat on the panel beside it is none, though it has the shape and size of one.
  void raisedButtonNotThePrintBesideIt() {
    QTemporaryDir dir;
    const std::string links =
        R"([{"name": "body", "mass": 1, "shapes": [{"box": [0.1, 0.2, 0.05], "xyz": [0, 0, 0.025],
              "rgb": [0.74, 0.75, 0.78]},
             {"box": [0.02, 0.02, 0.0002], "xyz": [0, 0.04, 0.0501], "rgb": [0.7, 0.15, 0.15]}]},
            {"name": "button", "mass": 0.01, "joint": {"name": "press", "type": "prismatic", "parent": "body",
              "xyz": [0, -0.04, 0.05], "axis": [0, 0, 1], "lower": 0, "upper": 0.002},
             "shapes": [{"box": [0.02, 0.02, 0.0015], "xyz": [0, 0, 0.00075], "rgb": [0.6, 0.61, 0.64]}]}])";
    const double score = describedIou(
        objectFile(dir, "test_panel", "[0, 0, 0.05]", links, R"({"link": "button", "kind": "button"})", "press"),
        "button", 50,
        "The functional part is the button of the object in front of the robot arm, not the object's body.");
    QVERIFY2(score > 0.6, std::to_string(score).c_str()); // -1: the button is not in view
  }

  // A slider standing in the slot it runs in is a part of its own, not a piece of the slot's
  // dark floor beside it: the two are greys of about one size, but meet along one short edge,
  // where a piece moulded on a part (a knob's face ringed by its side) meets it all round.
  void sliderApartFromItsSlot() {
    QTemporaryDir dir;
    const std::string rim = R"("rgb": [0.74, 0.75, 0.76]})";
    const std::string
        links = R"([{"name": "body", "mass": 1, "shapes": [{"box": [0.1, 0.2, 0.04], "xyz": [0, 0, 0.02], )" + rim +
                R"(, {"box": [0.035, 0.2, 0.01], "xyz": [-0.0325, 0, 0.045], )" + rim +
                R"(, {"box": [0.035, 0.2, 0.01], "xyz": [0.0325, 0, 0.045], )" + rim +
                R"(, {"box": [0.03, 0.07, 0.01], "xyz": [0, -0.065, 0.045], )" + rim +
                R"(, {"box": [0.03, 0.07, 0.01], "xyz": [0, 0.065, 0.045], )" + rim +
                R"(, {"box": [0.03, 0.06, 0.002], "xyz": [0, 0, 0.041], "rgb": [0.08, 0.08, 0.08]}]},
            {"name": "slider", "mass": 0.01, "joint": {"name": "slide", "type": "prismatic", "parent": "body",
              "xyz": [0, -0.012, 0.05], "axis": [0, 1, 0], "lower": 0, "upper": 0.02},
             "shapes": [{"box": [0.028, 0.035, 0.016], "xyz": [0, 0, 0], "rgb": [0.3, 0.3, 0.3]}]}])";
    const double score = describedIou(
        objectFile(dir, "test_slider", "[0, 0, 0.05]", links, R"({"link": "slider", "kind": "switch"})", "slide"),
        "slider", 50,
        "The functional part is the switch slider of the object in front of the robot arm, not the "
        "object's body.");
    QVERIFY2(score > 0.85, std::to_string(score).c_str()); // -1: the slider is not in view
  }

  // A lid is the large part on top, and what is mounted on it (a knob of another colour) is in
  // its mask: the knob is no higher part than the lid it stands on.
  void lidWithItsKnob() {
    QTemporaryDir dir;
    const std::string links =
        R"([{"name": "body", "mass": 1, "shapes": [{"cylinder": {"radius": 0.08, "length": 0.15},
              "xyz": [0, 0, 0.075], "rgb": [0.6, 0.6, 0.62]}]},
            {"name": "lid", "mass": 0.1, "joint": {"name": "lift", "type": "prismatic", "parent": "body",
              "xyz": [0, 0, 0.15], "axis": [0, 0, 1], "lower": 0, "upper": 0.1},
             "shapes": [{"cylinder": {"radius": 0.078, "length": 0.008}, "xyz": [0, 0, 0.004], "rgb": [0.3, 0.45, 0.7]},
                        {"cylinder": {"radius": 0.025, "length": 0.02}, "xyz": [0, 0, 0.018],
                         "rgb": [0.15, 0.15, 0.15]}]}])";
    const double score = describedIou(
        objectFile(dir, "test_pot", "[0, 0, 0.12]", links, R"({"link": "lid", "kind": "lid"})", "lift"), "lid", 500,
        "The functional part is the lid of the object in front of the robot arm, not the object's body.");
    QVERIFY2(score > 0.93, std::to_string(score).c_str()); // -1: the lid is not in view
  }
  // "The left door, a handle": a door grasped by a handle is that hand-sized handle, not a
  // 42 cm drawer front that also runs across the cabinet and stands out of it (and lies further
  // to one side than that side's handle); left and right then pick the door's handle.
  void doorSaidToBeAHandleIsItsHandle() {
    QTemporaryDir dir;
    const Frame f = capture(twoDoorCabinet(dir));
    const Mask a = linkMask(f, "handle_a"), b = linkMask(f, "handle_b");
    QVERIFY(a.count() > 20 && b.count() > 20);
    const bool aIsRight = meanColumn(a) > meanColumn(b);
    for (const bool right : {true, false}) {
      const std::string text = std::string("The functional part is the ") + (right ? "right" : "left") +
                               " door, a handle, of the object in front of the robot arm, not the object's body or "
                               "the table.";
      const Mask m = find(f, text);
      const Mask& want = right == aIsRight ? a : b;
      QVERIFY2(iou(m, want) > 0.6, (text + " IoU " + std::to_string(iou(m, want))).c_str());
    }
  }

  // A handle's posts in the handle's shade (darker, warmer than its bar, nearer its hue than the
  // wood's) are pieces of the handle: the mask holds them with the bar.
  void handleWithItsShadedPosts() {
    QTemporaryDir dir;
    const Frame f = capture(drawerWithPosts(dir));
    const Mask bar = linkMask(f, "bar"), posts = linkMask(f, "posts");
    QVERIFY(bar.count() > 50 && posts.count() > 20);
    const Mask m = find(f, "The functional part is the handle of the object in front of the robot arm, not the "
                           "object's body or the table.");
    QVERIFY2(inside(bar, m) > 0.8, std::to_string(inside(bar, m)).c_str());
    QVERIFY2(inside(posts, m) > 0.5, std::to_string(inside(posts, m)).c_str());
  }
};

QTEST_GUILESS_MAIN(TestEmbeddedParts)
#include "test_embedded_parts.moc"
