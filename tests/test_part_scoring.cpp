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

/// A region of `pixels` between world heights z0 and z1 (its 1st and 95th percentiles there too),
/// `extent` long and `elongation` times as long as wide, standing `standoff` out of region `host`.
PartRegion region(int id, std::size_t pixels, float z0, float z1, float extent, float elongation, float verticality,
                  float standoff, int host) {
  PartRegion r;
  r.id = id;
  r.pixels = pixels;
  r.x0 = 10 * id, r.x1 = r.x0 + 10, r.y0 = 100, r.y1 = 110;
  r.meanRgb = {0.5f, 0.45f, 0.4f};
  r.centroid = {0.7f, 0, 0.5f * (z0 + z1)};
  r.zMin = r.zLow = z0, r.zMax = r.zTop = z1, r.zMedian = 0.5f * (z0 + z1);
  r.extent = extent, r.elongation = elongation, r.verticality = verticality;
  r.radial = 0.1f, r.standoff = standoff, r.host = host;
  r.assembly = {id};
  return r;
}

/// The region the query scores best.
int bestOf(const PartQuery& q, const PartRegionMap& map) {
  const std::vector<double> s = scorePartRegions(q, map);
  return int(std::max_element(s.begin(), s.end()) - s.begin());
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
  // A table's drawer knob, named by its sidecar as "drawer handle" with the aliases "drawer knob"
  // and "drawer": the description says handle, knob and handle again. A far leg seen below the
  // apron measures 7 cm out of the apron's curved lower edge and is long and thin, a handle's
  // shape. Said three times, standing out outweighed the leg's resting on the floor; each cue
  // counts once, and the knob 1.5 cm out of the drawer's front is the part.
  void aPartCalledByOtherNamesIsNoMoreMountedForIt() {
    PartRegionMap map;
    map.width = 640, map.height = 480;
    map.regions = {region(0, 79793, 0.735f, 0.753f, 0.574f, 1.12f, 0.01f, 0, -1),     // table top
                   region(1, 40753, 0.647f, 0.719f, 0.383f, 4.95f, 0.0f, 0.0204f, 0), // apron, drawer front
                   region(2, 837, 0.671f, 0.695f, 0.024f, 1.08f, 0.64f, 0.0149f, 1),  // knob
                   region(3, 1483, 0.009f, 0.306f, 0.308f, 10.13f, 1.0f, 0.0704f, 1), // far leg
                   region(4, 9059, 0.445f, 0.704f, 0.259f, 4.8f, 1.0f, -0.038f, 0)};  // near leg
    map.bodyRegion = 0;
    map.objectZMax = 0.753f, map.objectRadius = 0.55f;
    const PartQuery q = parsePartQuery("The functional part is the drawer handle, also called the drawer knob or the "
                                       "drawer, a handle, of the object in front of the robot arm, not the object's "
                                       "body or the table.");
    QCOMPARE(std::count(q.positive.begin(), q.positive.end(), PartCue::Mounted), 1);
    QCOMPARE(bestOf(q, map), 2);
  }

  // A safe's lever below its dial: "below" ranks every region by height, and a dark strip of the
  // body seen under the door, 7 cm behind the door's plane, is lower than the lever and as long
  // and thin. A handle stands in front of its surface; what lies behind it counts against.
  void whatLiesBehindItsSurfaceIsNoHandle() {
    PartRegionMap map;
    map.width = 640, map.height = 480;
    map.regions = {region(0, 89387, 0.459f, 0.755f, 0.348f, 1.23f, 0.01f, 0, -1),     // door
                   region(1, 2795, 0.592f, 0.616f, 0.096f, 3.62f, 0.03f, 0.0589f, 0), // lever
                   region(2, 3957, 0.579f, 0.631f, 0.057f, 1.0f, 0.29f, 0.028f, 0),   // dial
                   region(3, 328, 0.597f, 0.608f, 0.031f, 2.03f, 0.15f, 0.0144f, 0),  // the lever's post
                   region(4, 4332, 0.146f, 0.374f, 0.239f, 5.32f, 1.0f, -0.0721f, 0), // the body below
                   region(5, 150, 0.419f, 0.517f, 0.103f, 33.f, 1.0f, -0.0393f, 0)};  // the door's edge
    map.bodyRegion = 0;
    map.objectZMax = 0.787f, map.objectRadius = 0.3f;
    const PartQuery q = parsePartQuery(
        "The functional part is the handle on the safe's door, the lever below the round "
        "dial knob, not the knob itself.");
    QCOMPARE(bestOf(q, map), 1);
  }
  // A range's oven door, its handle 1 cm out of the door's front, seen from above the cooktop: a
  // burner's grate at the cooktop's front edge, seen edge on, measures 2.7 cm out of a dark
  // piece of the grate beside it, no longer than itself, and is as elongated as a handle. A door's
  // handle stands out of the door's front, a panel longer than itself: the handle is the part.
  void aDoorsHandleStandsOutOfTheDoor() {
    PartRegionMap map;
    map.width = 640, map.height = 480;
    map.regions = {region(0, 42144, 0.101f, 0.502f, 0.423f, 1.71f, 0.98f, 0, -1),       // left door and body
                   region(1, 26946, 0.021f, 0.335f, 0.412f, 1.5f, 0.58f, 0.0004f, 0),   // right door
                   region(2, 1154, 0.216f, 0.225f, 0.198f, 13.4f, 0.01f, 0.0095f, 1),   // its handle
                   region(3, 185, 0.645f, 0.654f, 0.076f, 1.65f, 0.04f, 0, -1),         // grate, dark piece
                   region(4, 79, 0.640f, 0.654f, 0.073f, 3.87f, 0.07f, 0.0273f, 3),     // grate, edge on
                   region(5, 33036, 0.531f, 0.649f, 0.333f, 1.5f, 0.26f, -0.0042f, 0)}; // cooktop front
    map.regions[0].normal = map.regions[1].normal = {-1, 0, 0};                         // the fronts stand upright
    map.bodyRegion = 0;
    map.objectZMax = 0.69f, map.objectRadius = 0.4f;
    const PartQuery q = parsePartQuery("The functional part is the right oven door, also called the right door, a "
                                       "handle, of the object in front of the robot arm, not the object's body or "
                                       "the table.");
    QCOMPARE(bestOf(q, map), 2);
    // Seen whole, the grate is longer than its bar, but it lies level: no door's front.
    map.regions[3].extent = 0.25f;
    QCOMPARE(bestOf(q, map), 2);
  }
  // A fridge's upper door: its handle, a bar 38 cm long and 4 cm across (its posts included),
  // standing 5 cm out of the door, and the lower door's, 21 cm long, seen below it. A hand closes
  // round a bar across its width, so a handle asked for may run a tall door's length: the upper
  // door's handle is the upper one. The table's apron of the test above, 38 cm long but 8 cm
  // across, stays no handle.
  void aTallDoorsLongHandleIsAHandle() {
    PartRegionMap map;
    map.width = 640, map.height = 480;
    map.regions = {region(0, 75474, 0.577f, 0.950f, 0.415f, 1.14f, 0.0f, 0, -1),        // upper door
                   region(1, 23241, 0.100f, 0.509f, 0.477f, 1.88f, 0.74f, 0, -1),       // lower door
                   region(2, 4097, 0.658f, 0.691f, 0.382f, 9.57f, 0.0f, 0.0476f, 0),    // upper handle
                   region(3, 1419, 0.443f, 0.471f, 0.214f, 9.81f, 0.04f, 0.0469f, 1),   // lower handle
                   region(4, 18653, 0.067f, 0.935f, 0.834f, 2.36f, 1.0f, -0.0077f, 0)}; // the body's side
    for (auto& r : map.regions) r.normal = {-1, 0, 0};
    map.bodyRegion = 0;
    map.objectZMax = 0.97f, map.objectRadius = 0.3f;
    const PartQuery q = parsePartQuery("The functional part is the fridge door handle, also called the upper door "
                                       "handle or the upper fridge door or the top door, a handle, of the object in "
                                       "front of the robot arm, not the object's body or the table.");
    QCOMPARE(bestOf(q, map), 2);
  }
  // A microwave's door with no handle on it, named by its sidecar as a handle: nothing in view
  // stands out far enough for fingers to reach behind it (a speck at the door's corner measures
  // 5.5 mm out of the door's dark border), so the part is the door itself, a flat upright
  // panel: its glass or its frame, not the body's red shell seen over its top and side corner,
  // as large and of the door frame's colour. Where a piece does stand out, it is the handle.
  void aDoorWithNoHandleIsTheDoor() {
    PartRegionMap map;
    map.width = 640, map.height = 480;
    map.regions = {region(0, 23349, 0.024f, 0.259f, 0.546f, 1.8f, 0.24f, 0, -1),       // shell: top and side
                   region(1, 6144, 0.004f, 0.256f, 0.509f, 2.65f, 0.29f, 0.0041f, 0),  // door's dark border
                   region(2, 46, 0.239f, 0.258f, 0.026f, 3.64f, 0.82f, 0.0055f, 1),    // speck at its corner
                   region(3, 10278, 0.015f, 0.242f, 0.449f, 1.46f, 0.01f, 0.0011f, 4), // door frame
                   region(4, 25458, 0.037f, 0.215f, 0.318f, 1.69f, 0.0f, 0, -1)};      // glass
    map.regions[0].flatness = 0.62f, map.regions[0].normal = {0.03f, 0.24f, 0.97f};
    for (int flat : {1, 2, 3, 4})
      map.regions[std::size_t(flat)].flatness = 0.01f, map.regions[std::size_t(flat)].normal = {1, 0, 0};
    map.bodyRegion = 4;
    map.objectZMax = 0.259f, map.objectRadius = 0.3f;
    const PartQuery q = parsePartQuery("The functional part is the microwave door, also called the door or the oven "
                                       "door, a handle, of the object in front of the robot arm, not the object's "
                                       "body or the table.");
    const int door = bestOf(q, map);
    QVERIFY2(door == 3 || door == 4, qPrintable(QString::number(door)));
    map.regions[2].standoff = 0.02f;
    QCOMPARE(bestOf(q, map), 2);
  }
  // A cap closes a bottle's top end. A round label low on the bottle is as compact as the cap on
  // top; and where the cap is of the bottle's grey and no seam splits it off, the bottle, whose
  // top the cap is, beats a sliver of its foot on the table, though the text rules the body out.
  void aCapIsOnTop() {
    const char* text = "The functional part is the cap, also called the bottle cap or the lid, of the object in front "
                       "of the robot arm, not the object's body or the table.";
    PartRegionMap map;
    map.width = 640, map.height = 480;
    map.regions = {region(0, 6000, 0.0f, 0.16f, 0.16f, 2.5f, 1.0f, 0, -1),       // bottle
                   region(1, 500, 0.05f, 0.08f, 0.03f, 1.1f, 0.5f, 0.001f, 0),   // round label
                   region(2, 480, 0.165f, 0.19f, 0.03f, 1.1f, 0.5f, 0.004f, 0)}; // cap
    map.bodyRegion = 0;
    map.objectZMax = 0.19f, map.objectRadius = 0.04f;
    QCOMPARE(bestOf(parsePartQuery(text), map), 2);
    PartRegionMap unsplit;
    unsplit.width = 640, unsplit.height = 480;
    unsplit.regions = {region(0, 5676, 0.008f, 0.097f, 0.093f, 1.84f, 0.92f, 0, -1),    // bottle and cap
                       region(1, 63, 0.006f, 0.06f, 0.055f, 5.18f, 1.0f, -0.0003f, 0)}; // sliver at its foot
    unsplit.bodyRegion = 0;
    unsplit.objectZMax = 0.098f, unsplit.objectRadius = 0.03f;
    QCOMPARE(bestOf(parsePartQuery(text), unsplit), 0);
  }
};

QTEST_GUILESS_MAIN(TestPartScoring)
#include "test_part_scoring.moc"
