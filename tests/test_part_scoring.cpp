// The lexicon's scores on part regions set out by the test (no camera): where a place word
// ranks regions against each other.
#include "core/perception/PartLexicon.h"

#include <QtTest>

#include <algorithm>

using namespace adarpg;

namespace {

/// An upright grey handle region 1.5 cm out of the body's front, its world middle at
/// (0.77, y, z), drawn in the image's columns [x0, x0 + 6).
PartRegion handle(int id, float y, float z, int x0) {
  PartRegion r;
  r.id = id;
  r.pixels = 150;
  r.x0 = x0, r.x1 = x0 + 6, r.y0 = int(400 - 400 * z), r.y1 = r.y0 + 25;
  r.meanRgb = {0.7f, 0.7f, 0.7f};
  r.centroid = {0.77f, y, z};
  r.zMin = r.zLow = z - 0.05f, r.zMax = r.zTop = z + 0.05f, r.zMedian = z;
  r.extent = 0.1f, r.elongation = 8, r.verticality = 1;
  r.radial = 0.05f, r.standoff = 0.015f, r.host = 0;
  r.assembly = {id};
  return r;
}

} // namespace

class TestPartScoring : public QObject {
  Q_OBJECT
private Q_SLOTS:
  // "The upper right door": a cupboard of four doors, two over two, with an upright handle at
  // each door's inner edge, seen from above and to one side (the doors' fronts and the body reach
  // higher than every handle). The lower right handle, nearer the camera, is drawn 5 pixels
  // further right than the upper right one, above it in the world; sideways they stand level.
  // Right is measured along the image's rows in the world, so the two right handles tie on it
  // and the upper one is the upper right door's.
  void upperRightIsTheUpperOfTheRightHandles() {
    PartRegionMap map;
    map.width = 640, map.height = 480;
    map.cameraRight = {0, 1, 0};
    PartRegion body;
    body.id = 0;
    body.pixels = 60000;
    body.x0 = 100, body.x1 = 400, body.y0 = 100, body.y1 = 420;
    body.meanRgb = {0.55f, 0.33f, 0.18f};
    body.centroid = {0.75f, 0, 0.3f};
    body.zMin = body.zLow = 0, body.zMax = body.zTop = 0.6f, body.zMedian = 0.3f;
    body.extent = 0.6f, body.elongation = 1.1f, body.verticality = 1;
    body.assembly = {0};
    map.regions = {body, handle(1, 0.03f, 0.45f, 260), handle(2, 0.03f, 0.15f, 265), handle(3, -0.03f, 0.45f, 230),
                   handle(4, -0.03f, 0.15f, 232)};
    // The upper doors' fronts, which reach higher than their handles.
    for (const float y : {0.15f, -0.15f}) {
      PartRegion door = body;
      door.id = int(map.regions.size());
      door.pixels = 9000;
      door.centroid = {0.76f, y, 0.45f};
      door.zMin = door.zLow = 0.31f, door.zMax = door.zTop = 0.59f, door.zMedian = 0.45f;
      door.extent = 0.3f, door.host = 0, door.assembly = {door.id};
      map.regions.push_back(door);
    }
    map.bodyRegion = 0;
    map.objectZMax = 0.6f, map.objectRadius = 0.35f;
    const PartQuery q = parsePartQuery("The functional part is the door handle, also called the upper right door, a "
                                       "handle, of the object in front of the robot arm, not the object's body or "
                                       "the table.");
    const std::vector<double> s = scorePartRegions(q, map);
    const auto best = std::max_element(s.begin(), s.end()) - s.begin();
    QVERIFY2(best == 1,
             qPrintable(QString("region %1 (scores %2 %3 %4 %5)").arg(best).arg(s[1]).arg(s[2]).arg(s[3]).arg(s[4])));
    // Told "right" alone, both right handles come before both left ones.
    const std::vector<double> r = scorePartRegions(
        parsePartQuery("The functional part is the right door handle of the object in front of the robot arm."), map);
    QVERIFY(std::min(r[1], r[2]) > std::max(r[3], r[4]));
  }
};

QTEST_GUILESS_MAIN(TestPartScoring)
#include "test_part_scoring.moc"
