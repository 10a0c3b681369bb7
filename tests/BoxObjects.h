#pragma once
// Objects the tests build from boxes (URDF, box meshes, sidecar): a fixed body and a part on a
// joint, with a handle bar fixed to the part where one is given, and the general policy's
// episode on them with the oracle grounder.
#include "tests/OracleEpisode.h"
#include "tests/UrdfFixtures.h"

#include <QTemporaryDir>

#include <array>
#include <string>

namespace adarpg::test {

/// A fixed body and a part on a prismatic joint (z up, metres): box sizes, where each box's
/// centre lies (the part's in its own frame, which sits at `pivot` on the body), the joint's
/// axis and travel, and what the sidecar says. A revolute part turns about `axis` through
/// `pivot`, from `start` within [lower, travel].
/// A handle bar (box size `handle`, centred at `handleAt` in the part's frame) is fixed to the
/// part where its size is given, and is then the part the sidecar names.
struct SmallPart {
  std::array<double, 3> body, part;
  std::string bodyAt, partAt, axis;
  double travel = 0;
  std::string instruction, kind, surface;
  double threshold = 0;
  std::string type = "prismatic", pivot = "0 0 0";
  double lower = 0, start = 0;
  std::array<double, 3> handle{0, 0, 0};
  std::string handleAt = "0 0 0";
};

inline std::string boxLink(const std::string& name, const std::string& mesh, const std::string& xyz) {
  const std::string geometry = "<origin xyz=\"" + xyz + "\"/><geometry><mesh filename=\"" + mesh + "\"/></geometry>";
  return " <link name=\"" + name + "\">\n  <visual>" + geometry + "</visual>\n  <collision>" + geometry +
         "</collision>\n </link>\n";
}

/// The general policy's episode on the object, with the oracle grounder (a stand-in for the
/// real grounder: the part's mask from the simulator's labels) and uniform scores.
inline EpisodeRecord runSmallPart(const SmallPart& o) {
  QTemporaryDir tmp;
  const QDir dir(tmp.path());
  write(dir.filePath("body.obj"), boxObj(o.body[0], o.body[1], o.body[2]));
  write(dir.filePath("part.obj"), boxObj(o.part[0], o.part[1], o.part[2]));
  const bool handle = o.handle[0] > 0;
  std::string handleLink;
  if (handle) {
    write(dir.filePath("handle.obj"), boxObj(o.handle[0], o.handle[1], o.handle[2]));
    handleLink = boxLink("link_2", "handle.obj", o.handleAt) +
                 " <joint name=\"handle\" type=\"fixed\"><parent link=\"link_1\"/><child link=\"link_2\"/></joint>\n";
  }
  write(dir.filePath("mobility.urdf"),
        "<?xml version=\"1.0\"?>\n<robot name=\"small_part\">\n <link name=\"base\"/>\n" +
            boxLink("link_0", "body.obj", o.bodyAt) + boxLink("link_1", "part.obj", o.partAt) + handleLink +
            " <joint name=\"fixed\" type=\"fixed\"><parent link=\"base\"/><child link=\"link_0\"/></joint>\n"
            " <joint name=\"joint_0\" type=\"" +
            o.type + "\"><origin xyz=\"" + o.pivot + "\"/><axis xyz=\"" + o.axis +
            "\"/><parent link=\"link_0\"/><child link=\"link_1\"/><limit lower=\"" + std::to_string(o.lower) +
            "\" upper=\"" + std::to_string(o.travel) + "\"/></joint>\n</robot>\n");
  const std::string threshold = std::to_string(o.threshold);
  write(dir.filePath("adarpg.json"), R"J({"task": "small_part", "instruction": ")J" + o.instruction +
                                         R"J(", "urdf": "mobility.urdf", "pose": {"xyz": [0.6, 0, 0]},
  "start": {"joint_0": )J" + std::to_string(o.start) +
                                         R"J(},
  "parts": [{"link": ")J" + std::string(handle ? "link_2" : "link_1") +
                                         R"J(", "kind": ")J" + o.kind + R"J(", "surface": ")J" + o.surface + R"J("}],
  "success": {"when": "joint_0 > )J" + threshold +
                                         R"J(", "value": "joint_0", "threshold": )J" + threshold +
                                         R"J(, "quantity": "travel (m)"}})J");
  return testing::runNoAffordance("small_part", 0, dir.filePath("adarpg.json").toStdString(), std::nullopt);
}

inline QString calls(const EpisodeRecord& r) {
  QString out = QString::fromStdString(r.error);
  for (const auto& e : r.skillEvents)
    out += QString("\n  %1: %2 (%3)")
               .arg(QString::fromStdString(e.call.name), e.result ? "ok" : "failed", QString::fromStdString(e.note));
  return out;
}

} // namespace adarpg::test
