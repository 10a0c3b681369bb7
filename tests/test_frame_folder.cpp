// Captured frames on disk (docs/frames.md): a simulator render written as a frame folder reads
// back as the same frame; TUM and Open3D pair layouts read; broken folders are named clearly.
#include "sim/SimScene.h"
#include "core/common/Error.h"
#include "core/geometry/FrameFolder.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>
#include <opencv2/imgcodecs.hpp>

#include <cmath>

using namespace adarpg;

namespace {

void writeText(const QString& path, const QByteArray& text) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write(text);
}

QString failure(const std::string& dir) {
  try {
    readFrameFolder(dir);
  } catch (const Error& e) {
    return QString::fromStdString(e.stage() + ": " + e.what());
  }
  return {};
}

} // namespace

class TestFrameFolder : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void simulatorRenderReadsBack() {
    sim::SimScene scene("bottle", 0);
    const Frame f = scene.camera().capture();
    QTemporaryDir tmp;
    const std::string dir = tmp.filePath("frame").toStdString();
    writeFrameFolder(f, dir);
    const Frame g = readFrameFolder(dir);
    QCOMPARE(g.width, f.width);
    QCOMPARE(g.height, f.height);
    QCOMPARE(g.K.fx, f.K.fx);
    QCOMPARE(g.rgb, f.rgb);
    QVERIFY(g.T_world_cam.isApprox(f.T_world_cam));
    int compared = 0;
    for (std::size_t i = 0; i < f.depth.size(); ++i) {
      if (!std::isfinite(f.depth[i])) {
        QVERIFY(std::isnan(g.depth[i]));
        continue;
      }
      QVERIFY(std::abs(g.depth[i] - f.depth[i]) <= 0.0006f); // millimetres on disk
      ++compared;
    }
    QVERIFY(compared > 1000);
  }

  void tumAndOpen3dLayoutsRead() {
    QTemporaryDir tmp;
    cv::Mat rgb(4, 6, CV_8UC3, cv::Scalar(10, 20, 30)), depth(4, 6, CV_16UC1, cv::Scalar(5000));
    QDir(tmp.path()).mkpath("rgb");
    QDir(tmp.path()).mkpath("depth");
    QVERIFY(cv::imwrite(tmp.filePath("rgb/0001.png").toStdString(), rgb));
    QVERIFY(cv::imwrite(tmp.filePath("depth/0001.png").toStdString(), depth));
    writeText(tmp.filePath("camera.json"), R"({"fx": 5, "fy": 5, "cx": 3, "cy": 2, "depth_unit": "mm"})");
    Frame f = readFrameFolder(tmp.path().toStdString()); // Open3D: matching names
    QCOMPARE(f.width, 6);
    QCOMPARE(f.depth[0], 5.0f);
    QCOMPARE(int(f.rgb[0]), 30); // stored BGR, read as RGB
    writeText(tmp.filePath("rgb.txt"), "# timestamp filename\n1.0 rgb/0001.png\n");
    writeText(tmp.filePath("depth.txt"), "1.0 depth/0001.png\n");
    writeText(tmp.filePath("camera.json"), R"({"fx": 5, "fy": 5, "cx": 3, "cy": 2})");
    f = readFrameFolder(tmp.path().toStdString()); // TUM: 5000 counts a metre
    QCOMPARE(f.depth[0], 1.0f);
  }

  void brokenFoldersAreNamed() {
    QTemporaryDir tmp;
    const std::string dir = tmp.path().toStdString();
    QVERIFY(failure(dir).contains("rgb.png") && failure(dir).contains("missing"));
    cv::Mat rgb(4, 6, CV_8UC3, cv::Scalar(0)), depth(4, 6, CV_16UC1, cv::Scalar(700)), small(2, 3, CV_16UC1);
    QVERIFY(cv::imwrite(tmp.filePath("rgb.png").toStdString(), rgb));
    QVERIFY(failure(dir).contains("depth.png"));
    QVERIFY(cv::imwrite(tmp.filePath("depth.png").toStdString(), depth));
    QVERIFY(failure(dir).contains("camera.json"));
    writeText(tmp.filePath("camera.json"), R"({"fx": -5, "fy": 5, "cx": 3, "cy": 2})");
    QVERIFY2(failure(dir).contains("fx must be a positive number"), qPrintable(failure(dir)));
    writeText(tmp.filePath("camera.json"), R"({"fx": "NaN", "fy": 5, "cx": 3, "cy": 2})");
    QVERIFY(failure(dir).contains("fx"));
    writeText(tmp.filePath("camera.json"), R"({"fx": 5, "fy": 5, "cx": 3, "cy": 2, "depth_unit": "furlong"})");
    QVERIFY2(failure(dir).contains("unknown depth_unit 'furlong'"), qPrintable(failure(dir)));
    writeText(tmp.filePath("camera.json"), R"({"fx": 5, "fy": 5, "cx": 3, "cy": 2})");
    QVERIFY(failure(dir).isEmpty());
    QVERIFY(cv::imwrite(tmp.filePath("depth.png").toStdString(), small));
    QVERIFY2(failure(dir).contains("depth is 3x2, the colour image 6x4"), qPrintable(failure(dir)));
  }
};

QTEST_GUILESS_MAIN(TestFrameFolder)
#include "test_frame_folder.moc"
