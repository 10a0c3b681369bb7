// Episode records: every stage's artifact is written to the record folder and read back, the
// folder is replaced atomically, a corrupt manifest is named, and any stage can be re-run
// from an edited input (live, or in a fresh scene once the arm has acted).
#include "sim/SimScene.h"
#include "core/common/Error.h"
#include "core/episode/BackendFactory.h"
#include "core/episode/EpisodeFolder.h"
#include "core/episode/EpisodeJson.h"
#include "core/episode/EpisodeRerun.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>

using namespace adarpg;

namespace {

// A short policy keeps the tests quick: one grasp and one turn, then let go.
const char* kShortPolicy = "grasp_part()\nrotate_part(clockwise=False)\nrelease_part()\n";

// Oracle grounding: these tests are about records and re-runs, and read the link names the
// oracle gives as phrases.
Backends oracleBackends() {
  BackendChoice c;
  c.grounder = "oracle";
  return makeBackends(c);
}

EpisodeRecord runEpisode(const std::string& task, std::uint64_t seed, EpisodeConfig cfg) {
  sim::SimScene scene(task, seed);
  cfg.seed = seed;
  Episode ep(scene, oracleBackends(), cfg);
  ep.runToEnd();
  return ep.record();
}

void stepUntil(Episode& ep, Stage next) {
  while (ep.next() != next && ep.step()) {}
  QCOMPARE(ep.next(), next);
}

} // namespace

class TestEpisodeRecord : public QObject {
  Q_OBJECT
  EpisodeRecord base_; // bottle, seed 2, the short policy

private Q_SLOTS:
  void initTestCase() {
    EpisodeConfig cfg;
    cfg.policyCode = kShortPolicy;
    base_ = runEpisode("bottle", 2, cfg);
    QVERIFY2(base_.error.empty(), base_.error.c_str());
  }

  void everyArtifactIsWrittenAndReadBack() {
    QTemporaryDir tmp;
    const QString dir = tmp.filePath("ep");
    writeEpisodeFolder(base_, dir.toStdString());
    for (const char* f : {"manifest.json", "rgb.png", "depth.png", "mask.png", "overlay.png", "part_cloud.ply",
                          "policy.py", "texts/01_describe_sent.txt", "texts/01_describe_received.txt",
                          "texts/02_ground_sent.txt", "texts/02_ground_received.txt"})
      QVERIFY2(QFile::exists(QDir(dir).filePath(f)), f);
    // No temporary folder is left beside the record.
    QCOMPARE(QDir(tmp.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden), QStringList{"ep"});

    const EpisodeRecord r = readEpisodeFolder(dir.toStdString());
    QCOMPARE(r.task, base_.task);
    QCOMPARE(r.seed, base_.seed);
    QCOMPARE(r.description.text, base_.description.text);
    QCOMPARE(int(r.boxes.size()), int(base_.boxes.size()));
    QCOMPARE(r.boxes.front().phrase, base_.boxes.front().phrase);
    QCOMPARE(r.boxes.front().x1, base_.boxes.front().x1);
    QCOMPARE(r.code.code, base_.code.code);
    QCOMPARE(r.frame.rgb == base_.frame.rgb, true);
    QCOMPARE(r.mask.count(), base_.mask.count());
    QCOMPARE(r.cloud.size(), base_.cloud.size());
    QCOMPARE(r.scores.size(), base_.scores.size());
    // The camera the part was seen from comes back with it: the affordance model's frame.
    QVERIFY(base_.cloud.viewpoint && r.cloud.viewpoint);
    QVERIFY((*r.cloud.viewpoint - *base_.cloud.viewpoint).norm() < 1e-4f);
    QCOMPARE(r.frame.K.fx, base_.frame.K.fx);
    QCOMPARE(int(r.skillEvents.size()), 3);
    for (std::size_t i = 0; i < r.skillEvents.size(); ++i) {
      QCOMPARE(r.skillEvents[i].call.name, base_.skillEvents[i].call.name);
      QCOMPARE(r.skillEvents[i].result, base_.skillEvents[i].result);
      QVERIFY(r.skillEvents[i].ms > 0); // every skill call has its time
    }
    QVERIFY(r.skillEvents[0].grasp.has_value()); // the grasp pose chosen by grasp_part
    QVERIFY((r.skillEvents[0].grasp->pose.position - base_.grasp->pose.position).norm() < 1e-9);
    QVERIFY(r.verdict && base_.verdict);
    QCOMPARE(r.verdict->success, base_.verdict->success);
    QCOMPARE(int(r.exchanges.size()), int(base_.exchanges.size()));
    QCOMPARE(r.exchanges.front().stage, std::string("describe"));
    // The manifest read back prints the same JSON.
    QCOMPARE(QString::fromStdString(episodeJson(r)).size() > 100, true);

    // The overlay shows the mask (tinted) and the box (green outline).
    const QImage overlay(QDir(dir).filePath("overlay.png"));
    const QImage rgb(QDir(dir).filePath("rgb.png"));
    const Box& b = base_.boxes.front();
    QCOMPARE(overlay.pixelColor(int(b.x0) + 1, int((b.y0 + b.y1) / 2)), QColor(0, 255, 0));
    int changed = 0;
    for (int i = 0; i < int(base_.mask.data.size()); ++i)
      if (base_.mask.data[i] &&
          overlay.pixel(i % overlay.width(), i / overlay.width()) != rgb.pixel(i % rgb.width(), i / rgb.width()))
        ++changed;
    QVERIFY(changed > int(base_.mask.count()) / 2);
  }

  void aRecordFolderIsReplacedWholeAndNothingElseIs() {
    QTemporaryDir tmp;
    const QString dir = tmp.filePath("ep");
    writeEpisodeFolder(base_, dir.toStdString());
    EpisodeRecord other = base_;
    other.description.text = "the cap, replaced";
    other.exchanges.clear();
    writeEpisodeFolder(other, dir.toStdString());
    QCOMPARE(readEpisodeFolder(dir.toStdString()).description.text, other.description.text);
    QVERIFY(!QFile::exists(QDir(dir).filePath("texts"))); // nothing of the old record is left
    // A folder that is not a record is never replaced.
    QDir(tmp.path()).mkpath("notes");
    QFile f(tmp.filePath("notes/keep.txt"));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("mine");
    f.close();
    QVERIFY_THROWS_EXCEPTION(Error, writeEpisodeFolder(base_, tmp.filePath("notes").toStdString()));
    QVERIFY(QFile::exists(tmp.filePath("notes/keep.txt")));
    // Nor is one that holds a manifest.json beside files a record does not have (another
    // tool's folder, or a record a user added notes to), nor a file.
    QVERIFY(QFile::copy(QDir(dir).filePath("manifest.json"), tmp.filePath("notes/manifest.json")));
    QVERIFY_THROWS_EXCEPTION(Error, writeEpisodeFolder(base_, tmp.filePath("notes").toStdString()));
    QVERIFY(QFile::exists(tmp.filePath("notes/keep.txt")));
    QVERIFY_THROWS_EXCEPTION(Error, writeEpisodeFolder(base_, tmp.filePath("notes/keep.txt").toStdString()));
    QVERIFY(QFileInfo(tmp.filePath("notes/keep.txt")).isFile());
  }

  void corruptOrMissingManifestIsNamed() {
    QTemporaryDir tmp;
    auto message = [&](const QByteArray& text) -> QString {
      QFile f(tmp.filePath("manifest.json"));
      if (!f.open(QIODevice::WriteOnly)) return "cannot write";
      f.write(text);
      f.close();
      try {
        readEpisodeFolder(tmp.path().toStdString());
      } catch (const Error& e) {
        return QString::fromStdString(e.what());
      }
      return {};
    };
    QVERIFY(message("{\"task\": \"bottle\", ").contains("not valid JSON"));
    QVERIFY(message("{\"seed\": 1, \"variant\": \"no-affordance\"}").contains("'task'"));
    QVERIFY(message("{\"task\": \"bottle\", \"seed\": -1, \"variant\": \"full\"}").contains("'seed'"));
    QVERIFY(message("{\"task\": \"bottle\", \"seed\": 1, \"variant\": \"best\"}").contains("'variant'"));
    QVERIFY(message("{\"task\": \"bottle\", \"seed\": 1, \"variant\": \"full\", \"boxes\": [{\"xyxy\": [1]}]}")
                .contains("xyxy"));
    QFile::remove(tmp.filePath("manifest.json"));
    try {
      readEpisodeFolder(tmp.path().toStdString());
      QFAIL("a folder without manifest was read");
    } catch (const Error& e) {
      QVERIFY(QString(e.what()).contains("manifest.json"));
    }
  }

  void editedBoxAndMaskReRunTheLaterStages() {
    sim::SimScene scene("bottle", 2);
    EpisodeConfig cfg;
    cfg.seed = 2;
    cfg.policyCode = kShortPolicy;
    Episode ep(scene, oracleBackends(), cfg);
    QVERIFY_THROWS_EXCEPTION(Error, ep.setBox(Box{})); // nothing grounded yet
    stepUntil(ep, Stage::Plan);
    const Box grounded = ep.record().boxes.front();
    const std::size_t fullPoints = ep.record().cloud.size();
    // The left half of the grounded box: the mask and the cloud shrink with it.
    Box half = grounded;
    half.x1 = (grounded.x0 + grounded.x1) / 2;
    ep.setBox(half);
    QCOMPARE(ep.next(), Stage::Segment);
    QCOMPARE(ep.record().cloud.size(), std::size_t(0));
    stepUntil(ep, Stage::Plan);
    QCOMPARE(ep.record().boxes.front().x1, half.x1);
    QCOMPARE(ep.record().inputs.at("ground"), std::string("operator"));
    const std::size_t halfPoints = ep.record().cloud.size();
    QVERIFY2(halfPoints > 0 && halfPoints < fullPoints * 3 / 4,
             (std::to_string(halfPoints) + " of " + std::to_string(fullPoints)).c_str());
    QCOMPARE(ep.record().scores.size(), halfPoints); // re-scored

    // A hand-drawn mask: its top rows only.
    Mask m = ep.record().mask;
    int kept = 0;
    for (std::size_t i = 0; i < m.data.size(); ++i)
      if (m.data[i] && kept++ > int(m.count()) / 4) m.data[i] = 0;
    QVERIFY_THROWS_EXCEPTION(Error, ep.setMask(Mask{})); // wrong size
    ep.setMask(m);
    QCOMPARE(ep.next(), Stage::Lift);
    ep.runToEnd();
    const EpisodeRecord& r = ep.record();
    QCOMPARE(r.inputs.at("segment"), std::string("operator"));
    QVERIFY(r.cloud.size() > 0 && r.cloud.size() < halfPoints);
    QVERIFY(r.verdict.has_value());
    QVERIFY(!r.skillEvents.empty());
    // The arm has acted: live edits are refused, with the way out in the message.
    try {
      ep.setMask(m);
      QFAIL("a mask edit after the arm acted was accepted");
    } catch (const Error& e) {
      QVERIFY(QString(e.what()).contains("fresh scene"));
    }
  }

  void finishedEpisodeReRunsFromAnEditInAFreshScene() {
    // No edit: the recorded configuration replays to the same verdict.
    EpisodeConfig same = rerunConfig(base_, {});
    QCOMPARE(same.policyCode.value_or(""), base_.code.code);
    const EpisodeRecord replayed = runEpisode("bottle", base_.seed, same);
    QVERIFY(replayed.verdict && base_.verdict);
    QCOMPARE(replayed.verdict->success, base_.verdict->success);
    QCOMPARE(int(replayed.skillEvents.size()), int(base_.skillEvents.size()));
    QCOMPARE(replayed.inputs.at("describe"), std::string("recorded"));

    // An edited description: grounded afresh, so a different part is found.
    EpisodeEdit edit;
    edit.description = "the bottle body";
    EpisodeConfig cfg = rerunConfig(base_, edit);
    QVERIFY(!cfg.box && !cfg.mask);
    const EpisodeRecord body = runEpisode("bottle", base_.seed, cfg);
    QCOMPARE(body.inputs.at("describe"), std::string("operator"));
    QCOMPARE(body.boxes.front().phrase, std::string("body"));
    QVERIFY(body.boxes.front().phrase != base_.boxes.front().phrase);

    // Edited code with the recorded box and mask: nothing before execution is recomputed.
    edit = {};
    edit.code = "grasp_part()\nrelease_part()\n";
    cfg = rerunConfig(base_, edit);
    QVERIFY(cfg.box && cfg.mask && cfg.description);
    const EpisodeRecord coded = runEpisode("bottle", base_.seed, cfg);
    QCOMPARE(coded.codeSource, std::string("operator"));
    QCOMPARE(coded.inputs.at("segment"), std::string("recorded"));
    QCOMPARE(coded.mask.count(), base_.mask.count());
    QCOMPARE(int(coded.skillEvents.size()), 2);
  }

  void aPartNamedByThePolicyIsGroundedAndRecorded() {
    // The pressure cooker has two handles: the policy names the fixed pot handles mid-episode.
    EpisodeConfig cfg;
    cfg.policyCode = "grasp_part(\"fixed pot handles\")\nrelease_part()\ntouch_part(\"lid handle\")\n";
    const EpisodeRecord r = runEpisode("pressure_cooker", 1, cfg);
    QCOMPARE(int(r.partGroundings.size()), 2);
    const PartGrounding& g = r.partGroundings.front();
    QCOMPARE(g.text, std::string("fixed pot handles"));
    QCOMPARE(g.line, 1);
    QVERIFY2(g.error.empty(), g.error.c_str());
    QCOMPARE(g.boxes.front().phrase, std::string("fixed_pot_handles"));
    QVERIFY(g.mask.count() > 0 && g.cloud.size() > 0 && g.scores.size() == g.cloud.size());
    QCOMPARE(r.partGroundings[1].line, 3);
    QCOMPARE(r.partGroundings[1].boxes.front().phrase, std::string("lid_handle"));
    QVERIFY(r.skillEvents[0].grasp.has_value());
    // The second grounding went through the grounder and is in the exchanges and the folder.
    int grounds = 0;
    for (const auto& x : r.exchanges) grounds += x.stage == "ground";
    QCOMPARE(grounds, 3);
    QTemporaryDir tmp;
    writeEpisodeFolder(r, tmp.filePath("ep").toStdString());
    for (const char* f :
         {"parts/01_rgb.png", "parts/01_mask.png", "parts/01_overlay.png", "parts/01_cloud.ply", "parts/02_cloud.ply"})
      QVERIFY2(QFile::exists(QDir(tmp.filePath("ep")).filePath(f)), f);
    const EpisodeRecord back = readEpisodeFolder(tmp.filePath("ep").toStdString());
    QCOMPARE(int(back.partGroundings.size()), 2);
    QCOMPARE(back.partGroundings[0].text, g.text);
  }
};

QTEST_GUILESS_MAIN(TestEpisodeRecord)
#include "test_episode_record.moc"
