// The surface a part stands on, seen around its mask (mountNormal), on synthetic depth images:
// a bar in front of a flat panel, the panel seen at a slant, and the cases that say nothing
// (nothing near, two faces, a part within the surface).
#include "core/geometry/MountSurface.h"

#include <QtTest>
#include <cmath>
#include <limits>

using namespace adarpg;

namespace {

/// A 160x120 camera 0.8 m above a horizontal panel (z = 0.1), looking straight down, with a
/// bar 20 x 60 pixels in the middle standing 25 mm proud of it: the mask is the bar.
struct Scene {
  Frame frame;
  Mask bar;
};

Scene barOnPanel() {
  Scene s;
  Frame& f = s.frame;
  f.width = 160;
  f.height = 120;
  f.K = {150, 150, 80, 60, 160, 120};
  f.T_world_cam.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1; // camera z = world -z
  f.T_world_cam.translation() = Eigen::Vector3d(0.3, -0.2, 0.9);
  f.rgb.assign(std::size_t(f.width) * f.height * 3, 128);
  f.depth.assign(std::size_t(f.width) * f.height, 0.8f);
  s.bar.width = f.width;
  s.bar.height = f.height;
  s.bar.data.assign(f.depth.size(), 0);
  for (int v = 30; v < 90; ++v)
    for (int u = 70; u < 90; ++u) {
      const std::size_t i = std::size_t(v) * f.width + u;
      s.bar.data[i] = 1;
      f.depth[i] = 0.775f;
    }
  return s;
}

PartCloud cloudOf(const Scene& s) { return backProject(s.frame, s.bar); }

} // namespace

class TestMountSurface : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void aBarOnAPanelGivesThePanelsNormal() {
    const Scene s = barOnPanel();
    const auto n = mountNormal(s.frame, s.bar, cloudOf(s));
    QVERIFY(n.has_value());
    QVERIFY2(n->z() > 0.99, qPrintable(QStringLiteral("%1 %2 %3").arg(n->x()).arg(n->y()).arg(n->z())));
  }

  // The panel tilted 0.2 rad about the camera's x axis: its normal, not the view axis.
  void aSlantedPanelGivesItsOwnNormal() {
    Scene s = barOnPanel();
    Frame& f = s.frame;
    for (int v = 0; v < f.height; ++v)
      for (int u = 0; u < f.width; ++u) {
        const double yn = (v + 0.5 - f.K.cy) / f.K.fy;
        const float panel = float(0.8 / (1 - 0.2 * yn));
        const std::size_t i = std::size_t(v) * f.width + u;
        f.depth[i] = s.bar.data[i] ? panel - 0.025f : panel;
      }
    const auto n = mountNormal(f, s.bar, cloudOf(s));
    QVERIFY(n.has_value());
    const Eigen::Vector3d expect = (f.T_world_cam.linear() * Eigen::Vector3d(0, 0.2, -1)).normalized();
    QVERIFY2(n->dot(expect) > 0.99, qPrintable(QString::number(n->dot(expect))));
  }

  // Nothing with depth around the part (a cap against the room behind), or a surface far
  // behind it: no mount.
  void nothingNearGivesNone() {
    Scene s = barOnPanel();
    for (std::size_t i = 0; i < s.frame.depth.size(); ++i)
      if (!s.bar.data[i]) s.frame.depth[i] = std::numeric_limits<float>::quiet_NaN();
    QVERIFY(!mountNormal(s.frame, s.bar, cloudOf(s)).has_value());
    Scene far = barOnPanel();
    for (std::size_t i = 0; i < far.frame.depth.size(); ++i)
      if (!far.bar.data[i]) far.frame.depth[i] = 1.2f;
    QVERIFY(!mountNormal(far.frame, far.bar, cloudOf(far)).has_value());
  }

  // A part within the surface around it (a lid sunk 0.5 mm in its pot's rim, a cap going on
  // from its pen's barrel) stands on nothing there; 1 mm proud (a button on its panel) and 25 mm
  // proud (barOnPanel()) it stands on it.
  void aPartWithinTheSurfaceGivesNone() {
    for (const float sunk : {0.0005f, 0.01f}) {
      Scene s = barOnPanel();
      for (std::size_t i = 0; i < s.frame.depth.size(); ++i)
        if (s.bar.data[i]) s.frame.depth[i] = 0.8f + sunk;
      QVERIFY2(!mountNormal(s.frame, s.bar, cloudOf(s)).has_value(), qPrintable(QString::number(sunk)));
    }
    Scene button = barOnPanel();
    for (std::size_t i = 0; i < button.frame.depth.size(); ++i)
      if (button.bar.data[i]) button.frame.depth[i] = 0.799f;
    QVERIFY(mountNormal(button.frame, button.bar, cloudOf(button)).has_value());
    const Scene standing = barOnPanel();
    QVERIFY(mountNormal(standing.frame, standing.bar, cloudOf(standing)).has_value());
  }

  // A ridge under the bar, its two faces 60 degrees apart, neither holding most of the ring.
  void twoFacesGiveNone() {
    Scene s = barOnPanel();
    Frame& f = s.frame;
    for (int v = 0; v < f.height; ++v)
      for (int u = 0; u < f.width; ++u) {
        const std::size_t i = std::size_t(v) * f.width + u;
        const double xn = (u + 0.5 - f.K.cx) / f.K.fx;
        if (!s.bar.data[i]) f.depth[i] = float(0.8 / (1 + std::tan(M_PI / 6) * std::abs(xn)));
      }
    QVERIFY(!mountNormal(f, s.bar, cloudOf(s)).has_value());
  }

  void aMaskOfAnotherSizeGivesNone() {
    const Scene s = barOnPanel();
    Mask small;
    small.width = 10;
    small.height = 10;
    small.data.assign(100, 1);
    QVERIFY(!mountNormal(s.frame, small, cloudOf(s)).has_value());
  }
};

QTEST_GUILESS_MAIN(TestMountSurface)
#include "test_mount_surface.moc"
