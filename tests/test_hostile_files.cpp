// Files and replies that could crash the host: special files (FIFOs, devices, folders),
// oversized and truncated files, JSON nested far too deep, mesh headers that lie about their
// size, paths that leave an object's folder, and HTTP replies of the same kinds. Every case
// must end in an error naming the file (and field), quickly, never in a signal or a hang.
#include "tests/LoopbackLlmServer.h"

#include "core/affordance/PartDataset.h"
#include "core/affordance/PointNet2.h"
#include "core/common/Error.h"
#include "core/common/FileRead.h"
#include "core/common/JsonRead.h"
#include "core/episode/EpisodeFolder.h"
#include "core/geometry/FramePng.h"
#include "core/perception/HttpPerception.h"
#include "sim/physics/MeshFile.h"
#include "core/reasoning/LlmError.h"
#include "core/reasoning/OpenAiClient.h"

#include <QBuffer>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <cstring>
#include <functional>
#include <sys/stat.h>
#include <sys/types.h>

using namespace adarpg;
using adarpg::test::LoopbackLlmServer;
using adarpg::test::ScriptedReply;

namespace {

void write(const QString& path, const QByteArray& bytes) {
  QDir().mkpath(QFileInfo(path).absolutePath());
  QFile::remove(path); // a FIFO or link left by an earlier case is replaced, not written through
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  f.write(bytes);
}

void fifo(const QString& path) {
  QFile::remove(path);
  QVERIFY(::mkfifo(QFile::encodeName(path).constData(), 0600) == 0);
}

void linkToZero(const QString& path) {
  QFile::remove(path);
  QVERIFY(QFile::link("/dev/zero", path));
}

QString errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return QString::fromUtf8(e.what());
  }
  return {};
}

QByteArray deepJson(int depth) { return QByteArray(depth, '[') + QByteArray(depth, ']'); }

struct Run {
  int status = -1; ///< -1: killed by a signal or hung
  QByteArray err;
  qint64 ms = 0;
};

Run runAdarpg(const QStringList& args) {
  QProcess p;
  QElapsedTimer t;
  t.start();
  p.start(qEnvironmentVariable("ADARPG_BIN"), args);
  Run r;
  // A guard against a hang, not a speed test: the check of an object whose part the arm does
  // not reach tries 34 moves of it (15 s on an idle 2-core machine).
  if (!p.waitForFinished(120000)) {
    p.kill();
    p.waitForFinished();
    return r;
  }
  r.ms = t.elapsed();
  r.status = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  r.err = p.readAllStandardError();
  return r;
}

/// The standard CRC-32 of PNG chunks.
quint32 crc32(const QByteArray& data) {
  quint32 c = 0xffffffffu;
  for (char ch : data) {
    c ^= quint8(ch);
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return ~c;
}

/// A real 4x4 PNG whose header then claims `w` x `h` (a decompression bomb's header).
QByteArray pngClaiming(quint32 w, quint32 h) {
  QImage img(4, 4, QImage::Format_Grayscale8);
  img.fill(0);
  QByteArray png;
  QBuffer b(&png);
  b.open(QIODevice::WriteOnly);
  img.save(&b, "PNG");
  // Signature (8), length (4), "IHDR" (4), width, height at 16 and 20; CRC over type+data at 29.
  for (int i = 0; i < 4; ++i) {
    png[16 + i] = char((w >> (24 - 8 * i)) & 0xff);
    png[20 + i] = char((h >> (24 - 8 * i)) & 0xff);
  }
  const quint32 c = crc32(png.mid(12, 17));
  for (int i = 0; i < 4; ++i) png[29 + i] = char((c >> (24 - 8 * i)) & 0xff);
  return png;
}

const QByteArray kBoxObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 3 4\nf 2 3 4\n";

/// An object folder: a sidecar naming model.urdf, whose one moving link is `mesh`.
QString writeObject(const QDir& dir, const QString& mesh = "meshes/knob.obj") {
  write(dir.filePath("meshes/knob.obj"), kBoxObj);
  write(dir.filePath("model.urdf"), QByteArray(R"(<?xml version="1.0"?>
<robot name="knob_box">
 <link name="base"><visual><geometry><box size="0.2 0.2 0.2"/></geometry></visual>
  <collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision></link>
 <link name="knob"><visual><geometry><mesh filename=")") +
                                        mesh.toUtf8() + R"(" scale="0.05 0.05 0.05"/></geometry></visual>
  <collision><geometry><box size="0.04 0.04 0.04"/></geometry></collision></link>
 <joint name="turn" type="revolute"><origin xyz="0.1 0 0.1"/><axis xyz="1 0 0"/>
  <parent link="base"/><child link="knob"/><limit lower="0" upper="1.5"/></joint>
</robot>
)");
  write(dir.filePath("object.json"), R"J({"task": "knob", "instruction": "turn the knob", "urdf": "model.urdf",
    "pose": {"xyz": [0.75, 0, 0], "yaw": 0},
    "parts": [{"link": "knob", "kind": "knob", "surface": "+x"}],
    "success": {"when": "turn > 0.5", "value": "turn", "threshold": 0.5, "quantity": "knob angle (rad)"}})J");
  return dir.filePath("object.json");
}

} // namespace

class TestHostileFiles : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void jsonDepthIsLimitedBeforeParsing() {
    QElapsedTimer t;
    t.start();
    const QString e = errorOf([] { parseJson(deepJson(100000).toStdString()); });
    QVERIFY2(e.contains("nested deeper than 512 levels"), qPrintable(e));
    QVERIFY(parseJsonOrDiscarded<nlohmann::ordered_json>(deepJson(100000).toStdString()).is_discarded());
    QVERIFY(t.elapsed() < 2000);
    // Brackets inside strings, escaped quotes included, are not nesting.
    const std::string text = "{\"a\\\"[[[\": \"" + std::string(2000, '[') +
                             "\", \"b\": " + deepJson(500).toStdString() + "}";
    QCOMPARE(parseJson(text)["a\"[[["].get<std::string>().size(), std::size_t(2000));
    QCOMPARE(jsonNestingDepth(deepJson(512).toStdString()), std::size_t(512));
  }

  void onlyRegularFilesOfBoundedSizeAreRead() {
    QTemporaryDir dir;
    linkToZero(dir.filePath("zero"));
    fifo(dir.filePath("fifo"));
    QDir(dir.path()).mkdir("folder");
    write(dir.filePath("big"), QByteArray(2000, 'x'));
    QVERIFY(QFile::link(dir.filePath("gone"), dir.filePath("dangling")));
    QElapsedTimer t;
    t.start();
    const auto refusal = [&](const char* name) {
      const std::string path = dir.filePath(name).toStdString();
      return errorOf([&] { readRegularFile(path, 1000, "a test file", "test"); });
    };
    QVERIFY2(refusal("zero").contains("is a character device, not a regular file"), qPrintable(refusal("zero")));
    QVERIFY2(refusal("fifo").contains("is a FIFO, not a regular file"), qPrintable(refusal("fifo")));
    QVERIFY2(refusal("folder").contains("is a folder"), qPrintable(refusal("folder")));
    QVERIFY2(refusal("big").contains("larger than the 1000 bytes limit for a test file"), qPrintable(refusal("big")));
    QVERIFY2(refusal("dangling").contains("No such file"), qPrintable(refusal("dangling")));
    QVERIFY(refusal("zero").contains(dir.filePath("zero")));
    QVERIFY(t.elapsed() < 2000);
    write(dir.filePath("small"), "hello");
    QCOMPARE(readRegularFile(dir.filePath("small").toStdString(), 5, "a test file", "test"), std::string("hello"));
  }

  void recordFolders() {
    QTemporaryDir dir;
    EpisodeRecord r;
    r.task = "bottle";
    r.seed = 1;
    r.cloud.points = {{0, 0, 0}, {1, 0, 0}};
    r.cloud.normals = {{0, 0, 1}, {0, 0, 1}};
    r.scores = {0.5f, 0.5f};
    const std::string rec = dir.filePath("rec").toStdString();
    writeEpisodeFolder(r, rec);
    const QString manifest = dir.filePath("rec/manifest.json"), cloud = dir.filePath("rec/part_cloud.ply");
    const QByteArray good = [&] {
      QFile f(manifest);
      f.open(QIODevice::ReadOnly);
      return f.readAll();
    }();
    QVERIFY(readEpisodeFolder(rec).cloud.size() == 2);

    const auto replayFails = [&](const QString& expected) {
      const QString lib = errorOf([&] { readEpisodeFolder(rec); });
      QVERIFY2(lib.contains(expected), qPrintable(lib));
      const Run run = runAdarpg({"replay", QString::fromStdString(rec)});
      QVERIFY2(run.status == 1 || run.status == 2, run.err.constData());
      QVERIFY2(QString::fromUtf8(run.err).contains(expected), run.err.constData());
      QVERIFY2(run.ms < 10000, qPrintable(QString::number(run.ms)));
    };
    linkToZero(manifest);
    replayFails("manifest.json: is a character device");
    fifo(manifest);
    replayFails("manifest.json: is a FIFO");
    QFile::remove(manifest);
    QDir().mkdir(manifest);
    replayFails("manifest.json: is a folder");
    QDir().rmdir(manifest);
    QByteArray deep = good;
    deep.insert(deep.lastIndexOf('}'), ", \"policy_log\": " + deepJson(100000));
    write(manifest, deep);
    replayFails("nested deeper than 512 levels");
    write(manifest, good);
    linkToZero(cloud);
    replayFails("part_cloud.ply: is a character device");
    QFile::remove(cloud);
    write(dir.filePath("rec/rgb.png"), pngClaiming(100000, 100000));
    replayFails("rgb.png is not a readable PNG image: it is 100000x100000, over the 16384 pixel limit");
  }

  void objectFilesAndUrdf() {
    QTemporaryDir dir;
    const QString object = writeObject(QDir(dir.path()));
    const auto checkFails = [&](const QString& path, const QString& expected) {
      const Run run = runAdarpg({"object", "check", path});
      QVERIFY2(run.status == 1 || run.status == 2, run.err.constData());
      QVERIFY2(QString::fromUtf8(run.err).contains(expected), run.err.constData());
      QVERIFY2(run.ms < 10000, qPrintable(QString::number(run.ms)));
    };
    const Run ok = runAdarpg({"object", "check", object});
    QVERIFY2(ok.status == 0, ok.err.constData());

    linkToZero(dir.filePath("zero.json"));
    checkFails(dir.filePath("zero.json"), "zero.json: is a character device");
    fifo(dir.filePath("fifo.json"));
    checkFails(dir.filePath("fifo.json"), "fifo.json: is a FIFO");
    write(dir.filePath("deep.json"), "{\"task\": \"knob\", \"parameters\": {\"w\": " + deepJson(100000) + "}}");
    checkFails(dir.filePath("deep.json"), "nested deeper than 512 levels");

    // The model and its meshes are the object's own files.
    QTemporaryDir elsewhere;
    write(elsewhere.filePath("other.obj"), kBoxObj);
    writeObject(QDir(dir.path()), QDir(dir.path()).relativeFilePath(elsewhere.filePath("other.obj")));
    checkFails(object, "lies outside the object's folder");
    writeObject(QDir(dir.path()), elsewhere.filePath("other.obj"));
    checkFails(object, "lies outside the object's folder");
    QVERIFY(QFile::link(elsewhere.filePath("other.obj"), dir.filePath("meshes/link.obj")));
    writeObject(QDir(dir.path()), "meshes/link.obj");
    checkFails(object, "lies outside the object's folder");
    writeObject(QDir(dir.path()), "package://knob_box/meshes/knob.obj");
    QVERIFY2(runAdarpg({"object", "check", object}).status == 0, "package:// inside the folder");
    writeObject(QDir(dir.path()));
    fifo(dir.filePath("model.urdf"));
    checkFails(object, "urdf: cannot read " + dir.filePath("model.urdf") + ": is a FIFO");
    writeObject(QDir(dir.path()), "meshes/bomb.ply");
    write(dir.filePath("meshes/bomb.ply"),
          "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
          "property float z\nelement face 10000000\nproperty list uchar int vertex_indices\n"
          "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 1\n");
    checkFails(object, "the header declares 10000000 face items");
  }

  void meshHeadersAreCheckedAgainstTheFileSize() {
    QTemporaryDir dir;
    const auto refusal = [&](const char* name, const QByteArray& bytes) {
      write(dir.filePath(name), bytes);
      return errorOf([&] { sim::loadMesh(dir.filePath(name).toStdString()); });
    };
    const QByteArray
        asciiFaces = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                     "element face 10000000\nproperty list uchar int vertex_indices\nend_header\n"
                     "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 1\n";
    QString e = refusal("faces.ply", asciiFaces);
    QVERIFY2(e.contains("faces.ply") && e.contains("10000000 face items"), qPrintable(e));
    QByteArray binary = "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
                        "property float y\nproperty float z\nend_header\n";
    binary += QByteArray(36, '\0');
    e = refusal("huge.ply", binary);
    QVERIFY2(e.contains("huge.ply") && e.contains("4000000000 items"), qPrintable(e));
    binary = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
             "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
    binary += QByteArray(36 + 1 + 8, '\0'); // a face cut short: 3 of its 4 indices... and less
    e = refusal("cut.ply", binary);
    QVERIFY2(e.contains("cut.ply") || e.contains("not a readable mesh") || e.contains("no triangles"), qPrintable(e));
    QByteArray stl(80, 'x');
    const quint32 n = 10000000;
    stl.append(reinterpret_cast<const char*>(&n), 4);
    stl.append(QByteArray(100, '\0'));
    e = refusal("cut.stl", stl);
    QVERIFY2(e.contains("cut.stl") && e.contains("declaring 10000000 triangles"), qPrintable(e));
    linkToZero(dir.filePath("zero.obj"));
    e = errorOf([&] { sim::loadMesh(dir.filePath("zero.obj").toStdString()); });
    QVERIFY2(e.contains("zero.obj: is a character device"), qPrintable(e));
    fifo(dir.filePath("fifo.stl"));
    e = errorOf([&] { sim::loadMesh(dir.filePath("fifo.stl").toStdString()); });
    QVERIFY2(e.contains("fifo.stl: is a FIFO"), qPrintable(e));
    e = refusal("text.ply", "not a ply at all\n");
    QVERIFY2(e.contains("not a PLY file"), qPrintable(e));
    QVERIFY(errorOf([&] {
              sim::loadMesh(refusal("ok.obj", kBoxObj).isEmpty() ? dir.filePath("ok.obj").toStdString() : "");
            }).isEmpty());
  }

  void weightsFiles() {
    QTemporaryDir dir;
    linkToZero(dir.filePath("zero.pt"));
    QElapsedTimer t;
    t.start();
    QString e = errorOf([&] { PointNet2::load(dir.filePath("zero.pt").toStdString()); });
    QVERIFY2(e.contains("zero.pt: is a character device"), qPrintable(e));
    fifo(dir.filePath("fifo.pt"));
    e = errorOf([&] { PointNet2::load(dir.filePath("fifo.pt").toStdString()); });
    QVERIFY2(e.contains("fifo.pt: is a FIFO"), qPrintable(e));
    QDir(dir.path()).mkdir("folder.pt");
    e = errorOf([&] { PointNet2::load(dir.filePath("folder.pt").toStdString()); });
    QVERIFY2(e.contains("folder.pt: is a folder"), qPrintable(e));
    QVERIFY(t.elapsed() < 2000);
    const Run run = runAdarpg({"episode", "--task", "bottle", "--affordance-weights", dir.filePath("zero.pt")});
    QVERIFY2(run.status == 1 || run.status == 2, run.err.constData());
    QVERIFY2(run.err.contains("zero.pt: is a character device"), run.err.constData());
  }

  void datasetEntries() {
    QTemporaryDir dir;
    write(dir.filePath("0001.json"), "{\"category\": \"x\", \"box\": " + deepJson(100000) + "}");
    write(dir.filePath("0001.ply"), "ply\n");
    QString e = errorOf([&] { loadPart(dir.filePath("0001.json").toStdString()); });
    QVERIFY2(e.contains("0001.json") && e.contains("nested deeper than 512 levels"), qPrintable(e));
    fifo(dir.filePath("0001.json"));
    e = errorOf([&] { loadPart(dir.filePath("0001.json").toStdString()); });
    QVERIFY2(e.contains("0001.json: is a FIFO"), qPrintable(e));
    write(dir.filePath("0002.json"), R"({"category": "handle", "box": {"pose": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1],
      "min": [0,0,0], "max": [1,1,1]}, "surface": {"normal": [0,0,1], "offset": 0}})");
    linkToZero(dir.filePath("0002.ply"));
    e = errorOf([&] { loadPart(dir.filePath("0002.json").toStdString()); });
    QVERIFY2(e.contains("0002.ply: is a character device"), qPrintable(e));
    fifo(dir.filePath("index.json"));
    e = errorOf([&] { loadDataset(dir.path().toStdString()); });
    QVERIFY2(e.contains("index.json: is a FIFO"), qPrintable(e));
  }

  void segmentationServerReplies_data() {
    QTest::addColumn<QByteArray>("body");
    QTest::addColumn<QString>("expected");
    QTest::newRow("deep") << QByteArray("{\"success\": true, \"bboxes\": " + deepJson(100000) + "}")
                          << "nested deeper than 512";
    const auto withMask = [](const QByteArray& mask) {
      return "{\"success\": true, \"bboxes\": [[1, 1, 5, 5]], \"phrases\": [\"knob\"], \"scores\": [0.9], \"masks\": "
             "[\"" +
             mask + "\"]}";
    };
    QTest::newRow("png bomb") << withMask(pngClaiming(100000, 100000).toBase64()) << "masks[0] is 100000x100000";
    QTest::newRow("huge base64") << withMask(QByteArray(3 << 20, 'A')) << "masks[0] is 3145728 characters";
  }
  void segmentationServerReplies() {
    QFETCH(QByteArray, body);
    QFETCH(QString, expected);
    LoopbackLlmServer server;
    ScriptedReply r;
    r.body = body;
    server.enqueue(r);
    HttpPerceptionConfig c;
    c.url = "http://127.0.0.1:" + std::to_string(server.port()) + "/";
    c.timeoutS = 5;
    c.retryDelayS = 0.05;
    GroundedSamClient client(c);
    Frame f;
    f.width = 16, f.height = 12;
    f.rgb.assign(std::size_t(16) * 12 * 3, 100);
    const QString e = errorOf([&] { client.detect(f, "knob"); });
    QVERIFY2(e.contains("malformed") && e.contains(expected), qPrintable(e));
  }

  void languageModelReplies() {
    LoopbackLlmServer server;
    ScriptedReply deep;
    deep.body = "{\"choices\": " + deepJson(100000) + "}";
    ScriptedReply huge;
    huge.body = QByteArray(40 << 20, ' ');
    server.enqueue(deep);
    server.enqueue(huge);
    LlmSettings s;
    s.baseUrl = server.baseUrl().toStdString();
    s.model = "gpt-4o";
    s.apiKey = "sk-test";
    s.requestTimeoutS = 10;
    s.connectTimeoutS = 5;
    s.retry.maxRetries = 0;
    OpenAiClient client(s);
    ChatRequest req;
    req.stage = "describe";
    req.user = "open the bottle";
    for (const char* expected : {"not JSON", "too large"}) {
      try {
        client.complete(req);
        QFAIL("a hostile reply was accepted");
      } catch (const LlmError& e) {
        QVERIFY2(e.failure() == LlmFailure::Malformed && QString(e.what()).contains(expected), e.what());
      }
    }
  }
};

QTEST_GUILESS_MAIN(TestHostileFiles)
#include "test_hostile_files.moc"
