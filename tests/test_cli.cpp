// The command-line contract of docs/cli.md, through the real `adarpg` binary: one JSON object
// on stdout with --json, errors on stderr with a non-zero status.
#include "tests/AdarpgRun.h"
#include "tests/UrdfFixtures.h"
#include <QCryptographicHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QFileInfo>
#include <QRegularExpression>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

#include <cstdio>

using adarpg::testfix::Run;
using adarpg::testfix::runAdarpg;

namespace {

QJsonObject onlyObject(const QByteArray& out) {
  QJsonParseError e{};
  const QJsonDocument d = QJsonDocument::fromJson(out.trimmed(), &e);
  return e.error == QJsonParseError::NoError && d.isObject() ? d.object() : QJsonObject();
}

// The commands of the usage text: each line indented by two spaces starts with one ("episode",
// "policy check", "bench merge"); the words of the command end at its first option or argument.
QStringList commandsOfUsage(const QByteArray& usage) {
  static const QRegularExpression line(QStringLiteral("^  ([a-z][a-z-]*(?: [a-z][a-z-]*)*)(?: |$)"));
  QStringList commands;
  for (const QString& l : QString::fromUtf8(usage).split('\n')) {
    const QRegularExpressionMatch m = line.match(l);
    if (m.hasMatch()) commands << m.captured(1);
  }
  commands.sort();
  return commands;
}

// The commands the reference documents: one "## adarpg <command>" heading each.
QStringList commandsOfReference(const QByteArray& markdown) {
  static const QRegularExpression heading(QStringLiteral("^## adarpg (.+)$"));
  QStringList commands;
  for (const QString& l : QString::fromUtf8(markdown).split('\n')) {
    const QRegularExpressionMatch m = heading.match(l.trimmed());
    if (m.hasMatch()) commands << m.captured(1).trimmed();
  }
  commands.sort();
  return commands;
}

} // namespace

class TestCli : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void helpAndReferenceListTheSameCommands() {
    const Run help = runAdarpg({"--help"});
    QCOMPARE(help.status, 0);
    QStringList listed = commandsOfUsage(help.out);
    QVERIFY2(listed.contains("episode") && listed.contains("affordance train"), help.out.constData());
    QCOMPARE(listed.removeDuplicates(), 0);
    QFile reference(QStringLiteral(ADARPG_SOURCE_TREE "/docs/cli.md"));
    QVERIFY2(reference.open(QIODevice::ReadOnly | QIODevice::Text), qPrintable(reference.fileName()));
    QStringList documented = commandsOfReference(reference.readAll());
    QCOMPARE(documented.removeDuplicates(), 0);
    // Compared as text, so a failure names the command one side lacks.
    QCOMPARE(documented.join(QStringLiteral(", ")), listed.join(QStringLiteral(", ")));
    // With no command the usage goes to stderr, as a usage error.
    const Run none = runAdarpg({});
    QCOMPARE(none.status, 2);
    QCOMPARE(commandsOfUsage(none.err), listed);
  }

  void versionIsTheProjectVersion() {
    const Run r = runAdarpg({"--version"});
    QCOMPARE(r.status, 0);
    QCOMPARE(QString::fromUtf8(r.out), QStringLiteral("adarpg " ADARPG_PROJECT_VERSION "\n"));
    QVERIFY(r.err.isEmpty());
  }

  void episodePrintsOneJsonObject() {
    QTemporaryDir dir;
    const Run r = runAdarpg({"episode", "--task", "bottle", "--seed", "3", "--json", "--out", dir.filePath("ep")});
    QCOMPARE(r.status, 0);
    const QJsonObject j = onlyObject(r.out);
    QVERIFY2(!j.isEmpty(), r.out.left(300).constData());
    for (const char* key : {"task", "seed", "success", "variant", "backends", "stages", "primitive_calls", "error"})
      QVERIFY2(j.contains(key), key);
    QCOMPARE(j["task"].toString(), QString("bottle"));
    QCOMPARE(j["seed"].toInt(), 3);
    QCOMPARE(j["backends"].toObject()["grounder"].toString(), QString("embedded-geometric"));
    QCOMPARE(j["stages"].toArray().size(), 9);
    QVERIFY(QFile::exists(dir.filePath("ep/manifest.json")));
  }

  void couldNotRunIsAnErrorOnStderr() {
    const Run unknown = runAdarpg({"episode", "--task", "toaster", "--json"});
    QVERIFY(unknown.status != 0);
    QVERIFY(unknown.out.trimmed().isEmpty());
    QVERIFY(unknown.err.contains("toaster"));
    const Run badSeed = runAdarpg({"episode", "--seed", "minus one"});
    QVERIFY(badSeed.status != 0);
    QVERIFY(badSeed.err.contains("--seed"));
    const Run unavailable = runAdarpg({"episode", "--grounder", "torchscript"});
    QVERIFY(unavailable.status != 0);
    QVERIFY(unavailable.err.contains("torchscript"));
    // The TorchScript backend names the model file it cannot read, and checks its thresholds.
    const Run noModel = runAdarpg({"episode", "--grounder", "torchscript", "--bert-vocab", "/nonexistent/vocab.txt"});
    QVERIFY(noModel.status != 0);
    QVERIFY2(noModel.err.contains("/nonexistent/vocab.txt"), noModel.err.constData());
    const Run badThreshold = runAdarpg({"episode", "--grounder", "torchscript", "--box-threshold", "1.5"});
    QCOMPARE(badThreshold.status, 2);
    QVERIFY(badThreshold.err.contains("--box-threshold"));
  }

  void benchLoadsTheAffordanceWeightsItIsGiven() {
    const Run missing = runAdarpg(
        {"bench", "--tasks", "bottle", "--episodes", "1", "--affordance-weights", "/nonexistent/weights.pt", "--json"});
    QCOMPARE(missing.status, 2);
    QVERIFY2(missing.err.contains("/nonexistent/weights.pt"), missing.err.constData());
    // Every worker loads the file, and the table names its hash, not the embedded weights'.
    QTemporaryDir dir;
    const QString weights = dir.filePath("mine.pt");
    QVERIFY(QFile::copy(qEnvironmentVariable("ADARPG_SOURCE_DIR") + "/resources/weights/part_affordance.pt", weights));
    QFile f(weights);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QString sha = QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256).toHex();
    const Run r = runAdarpg(
        {"bench", "--tasks", "bottle", "--episodes", "1", "--workers", "1", "--affordance-weights", weights, "--json"});
    QCOMPARE(r.status, 0);
    const QJsonObject backends = onlyObject(r.out)["backends"].toObject();
    QCOMPARE(backends["weights_sha256"].toString(), sha);
    QVERIFY2(backends["affordance"].toString().contains("mine.pt"), qPrintable(backends["affordance"].toString()));
  }

  void aRebuildDuringABenchmarkDoesNotReachItsWorkers() {
    // A copy of the binary runs the benchmark; as soon as it has started, the file at its path
    // is replaced (written aside and renamed over it, as a linker's output replaces the old
    // one) by a program that leaves a mark. Every worker must still be this build.
    QTemporaryDir dir;
    const QString bin = dir.filePath("adarpg"), mark = dir.filePath("replacement-ran");
    QVERIFY(QFile::copy(qEnvironmentVariable("ADARPG_BIN"), bin));
    QVERIFY(QFile::setPermissions(bin, QFile::permissions(bin) | QFileDevice::ExeOwner));
    QProcess p;
    p.start(bin, {"bench", "--tasks", "bottle", "--episodes", "2", "--workers", "1", "--grounder", "oracle",
                  "--variant", "no-affordance", "--json"});
    QVERIFY(p.waitForStarted());
    QFile replacement(dir.filePath("adarpg.new"));
    QVERIFY(replacement.open(QIODevice::WriteOnly));
    replacement.write("#!/bin/sh\ntouch '" + mark.toUtf8() + "'\nexit 3\n");
    replacement.close();
    QVERIFY(replacement.setPermissions(replacement.permissions() | QFileDevice::ExeOwner));
    QVERIFY(std::rename(qPrintable(replacement.fileName()), qPrintable(bin)) == 0);
    QVERIFY(p.waitForFinished(300000));
    const QByteArray err = p.readAllStandardError();
    QVERIFY2(p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0, err.constData());
    QVERIFY2(!QFile::exists(mark), err.constData());
    const QJsonObject table = onlyObject(p.readAllStandardOutput());
    const QJsonObject bottle = table["tasks"].toObject()["bottle"].toObject();
    QCOMPARE(bottle["episodes"].toInt(), 2);
    // Judged episodes only: a worker that did not start or answer is a failure with its reason.
    for (const auto& e : table["episodes"].toArray())
      QVERIFY2(e.toObject()["success"].toBool() || e.toObject()["reason"].toString().contains("not above"),
               qPrintable(e.toObject()["reason"].toString()));
  }

  void policyCheckReportsTheLine() {
    QTemporaryDir dir;
    QFile f(dir.filePath("p.py"));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("grasp_part()\nimport os\n");
    f.close();
    const Run r = runAdarpg({"policy", "check", f.fileName(), "--json"});
    QVERIFY(r.status != 0);
    const QJsonObject j = onlyObject(r.out);
    QCOMPARE(j["ok"].toBool(true), false);
    QCOMPARE(j["errors"].toArray().at(0).toObject()["line"].toInt(), 2);

    // A file no policy could be, or one that never ends, is refused before it fills the memory.
    const Run endless = runAdarpg({"policy", "check", "/dev/zero", "--json"});
    QCOMPARE(endless.status, 2);
    QVERIFY2(endless.err.contains("larger than 1 MiB"), endless.err.constData());
  }

  void affordanceCommands() {
    QTemporaryDir dir;
    const Run gen = runAdarpg({"affordance", "generate", "--out", dir.filePath("parts"), "--views", "0", "--json"});
    QCOMPARE(gen.status, 0);
    const QJsonObject g = onlyObject(gen.out);
    QCOMPARE(g["parts"].toInt(), 124);
    QCOMPARE(g["samples"].toInt(), 124);
    QVERIFY(QFile::exists(dir.filePath("parts/index.json")) && QFile::exists(dir.filePath("parts/0123.ply")));
    const Run missing = runAdarpg({"affordance", "eval", "--weights", dir.filePath("none.pt"), "--json"});
    QVERIFY(missing.status != 0);
    QVERIFY(missing.out.trimmed().isEmpty());
    QVERIFY(missing.err.contains("none.pt"));
    const Run full = runAdarpg(
        {"episode", "--task", "bottle", "--variant", "full", "--affordance-weights", dir.filePath("none.pt")});
    QVERIFY(full.status != 0);
    QVERIFY(full.err.contains("none.pt"));
    const Run noOut = runAdarpg({"affordance", "generate"});
    QVERIFY(noOut.status != 0);
    QVERIFY(noOut.err.contains("--out"));
  }

  // The grounding figures a user reads: a mask's IoU with the part, and how much of it lies on
  // the part at all (a door's handle grounded for the door is on it, of a low IoU with it).
  void perceptionEvalSaysHowMuchOfTheMaskIsOnThePart() {
    const Run eval = runAdarpg({"perception", "eval", "--tasks", "door", "--scenes", "1", "--threads", "1", "--json"});
    QCOMPARE(eval.status, 0);
    const QJsonObject door = onlyObject(eval.out)["tasks"].toObject()["door"].toObject();
    QVERIFY2(door["iou"].toDouble() > 0.85, eval.out.constData());
    QVERIFY2(door["on_part"].toDouble() >= door["iou"].toDouble(), eval.out.constData());
    // The generic prompt grounds what is most in view, not the handle.
    const Run generic = runAdarpg({"perception", "eval", "--tasks", "door", "--scenes", "1", "--threads", "1",
                                   "--prompt", "the table", "--json"});
    QCOMPARE(generic.status, 0);
    QVERIFY2(onlyObject(generic.out)["tasks"].toObject()["door"].toObject()["on_part"].toDouble() < 0.5,
             generic.out.constData());
  }

  void networkCommandsWaitPassivelyUnlessTheUserChose() {
    // The commands that run the network re-execute with libgomp's passive wait policy (two
    // spinning threads made an inference several times slower); the user's own choice stands.
    // The others start once (half the start-up), which the command list in the program decides.
    const auto policyOf = [](const QString& userChoice) {
      QProcess p;
      QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
      env.remove("OMP_WAIT_POLICY");
      env.remove("GOMP_SPINCOUNT");
      if (!userChoice.isEmpty()) env.insert("OMP_WAIT_POLICY", userChoice);
      p.setProcessEnvironment(env);
      p.start(qEnvironmentVariable("ADARPG_BIN"),
              {"affordance", "bench", "--runs", "1", "--train-steps", "0", "--points", "1024", "--json"});
      if (!p.waitForFinished(120000)) return QString("did not finish");
      return onlyObject(p.readAllStandardOutput())["threads"].toString();
    };
    QVERIFY2(policyOf({}).endsWith("OpenMP wait policy PASSIVE"), qPrintable(policyOf({})));
    QVERIFY2(policyOf("ACTIVE").endsWith("OpenMP wait policy ACTIVE"), qPrintable(policyOf("ACTIVE")));
  }

  void simCheckReportsARate() {
    const Run r = runAdarpg({"sim-check", "--task", "bottle", "--policy", "naive", "--episodes", "2", "--json"});
    QCOMPARE(r.status, 0);
    const QJsonObject j = onlyObject(r.out);
    QCOMPARE(j["episodes"].toInt(), 2);
    QCOMPARE(j["policy"].toString(), QString("naive"));
    QVERIFY(j["rate"].toDouble(-1) >= 0 && j["rate"].toDouble(-1) <= 1);
    QCOMPARE(j["rate"].toDouble() * 2, double(j["successes"].toInt()));
  }

  void objectCheckNamesTheRaiseThatFreesADoorFromTheTable() {
    QTemporaryDir tmp;
    adarpg::test::write(QDir(tmp.path()).filePath("cabinet.urdf"), adarpg::test::dropDoorCabinetUrdf(0.0));
    adarpg::test::write(QDir(tmp.path()).filePath("adarpg.json"), adarpg::test::dropDoorCabinetSidecar("0.6, 0, 0"));
    const QString sidecar = QDir(tmp.path()).filePath("adarpg.json");
    const Run text = runAdarpg({"object", "check", sidecar});
    QCOMPARE(text.status, 0);
    // The door reaches as low as the cabinet, so the cabinet stands 5 mm up; opening, the door's
    // inner edge still sinks into the table, from 0.28 rad on.
    QVERIFY2(text.out.contains("stands 5.0 mm off the table, so that the links that move clear it") &&
                 text.out.contains("hinge (-1.50 to 0.00, from 0.00): meets the table at -0.2") &&
                 text.out.contains("; raise the object by 0.01 m ('pose.xyz' z) to clear the first half of the way "
                                   "(0.02 m clears all of it)"),
             text.out.constData());
    const QJsonObject check = onlyObject(runAdarpg({"object", "check", sidecar, "--json"}).out);
    QVERIFY(std::abs(check["stands_up_m"].toDouble() - 0.005) < 1e-9);
    const QJsonObject part = check["parts"][0].toObject();
    QCOMPARE(part["joint"].toString(), QString("hinge"));
    const QJsonObject way = part["meets_table"].toArray().at(0).toObject();
    QCOMPARE(way["towards"].toDouble(), -1.5);
    QVERIFY(way["sinks_halfway_m"].toDouble() > 0.005 && way["sinks_m"].toDouble() > way["sinks_halfway_m"].toDouble());
  }

  void objectExportThenCheckAndEpisode() {
    QTemporaryDir tmp;
    const QString dir = tmp.filePath("door2");
    const Run exported = runAdarpg({"object", "export", "--task", "door", "--seed", "2", "--out", dir, "--json"});
    QCOMPARE(exported.status, 0);
    const QString sidecar = onlyObject(exported.out)["sidecar"].toString();
    QVERIFY(QFile::exists(sidecar));

    const Run checked = runAdarpg({"object", "check", sidecar, "--json"});
    QCOMPARE(checked.status, 0);
    const QJsonObject j = onlyObject(checked.out);
    QCOMPARE(j["task"].toString(), QString("door"));
    QCOMPARE(j["parts"].toArray().size(), 1);
    QCOMPARE(j["parts"].toArray()[0].toObject()["kind"].toString(), QString("handle"));

    // An episode on the exported object names it in its record, so replay rebuilds it.
    const QString record = tmp.filePath("record");
    const Run ep = runAdarpg({"episode", "--object", sidecar, "--seed", "2", "--grounder", "oracle", "--variant",
                              "no-affordance", "--out", record, "--json"});
    QCOMPARE(ep.status, 0);
    QCOMPARE(onlyObject(ep.out)["configuration"].toObject()["object"].toString(), QFileInfo(sidecar).absoluteFilePath());
    const Run replayed = runAdarpg({"replay", record, "--json"});
    QVERIFY2(replayed.status == 0, replayed.err.constData());

    // The benchmark runs only the object's task, and names the file in its configuration.
    const Run bench = runAdarpg({"bench", "--object", sidecar, "--episodes", "1", "--workers", "1", "--grounder",
                                 "oracle", "--variant", "no-affordance", "--json"});
    QVERIFY2(bench.status == 0, bench.err.constData());
    const QJsonObject table = onlyObject(bench.out);
    QCOMPARE(table["tasks"].toObject().keys(), QStringList{"door"});
    QCOMPARE(table["backends"].toObject()["object"].toString(), QFileInfo(sidecar).absoluteFilePath());

    QFile::remove(dir + "/textured_objs/original-1.obj");
    const Run broken = runAdarpg({"object", "check", sidecar});
    QCOMPARE(broken.status, 2);
    QVERIFY2(broken.err.contains(sidecar.toUtf8() + ": urdf: ") &&
                 broken.err.contains("link 'door' visual: mesh 'textured_objs/original-1.obj' not found"),
             broken.err.constData());
  }
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
