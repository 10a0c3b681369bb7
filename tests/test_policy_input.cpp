// Hostile policy files through the real `adarpg` binary: whatever the bytes (wrong encoding,
// a byte-order mark, truncated, oversized, nested thousands deep, special files), `policy
// check` and `episode --policy-file` end with a clear policy error naming its line, or a
// clear refusal of the file, never a signal; records stay valid JSON; terminal output is
// escaped; and a host killed mid-policy leaves no sandbox running.
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>
#include <QtTest>

#include <csignal>
#include <sys/stat.h>
#include <unistd.h>

namespace {

struct Run {
  bool signalled = true; // crashed, killed or hung
  int status = -1;
  QByteArray out, err;
};

Run adarpg(const QStringList& args, const QString& tmp) {
  QProcess p;
  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  env.insert(QStringLiteral("TMPDIR"), tmp); // the sandbox's working folders land here
  p.setProcessEnvironment(env);
  p.start(qEnvironmentVariable("ADARPG_BIN"), args);
  Run r;
  if (!p.waitForFinished(300000)) {
    p.kill();
    p.waitForFinished();
    return r;
  }
  r.signalled = p.exitStatus() != QProcess::NormalExit;
  r.status = r.signalled ? -1 : p.exitCode();
  r.out = p.readAllStandardOutput();
  r.err = p.readAllStandardError();
  return r;
}

QJsonObject onlyObject(const QByteArray& out) {
  QJsonParseError e{};
  const QJsonDocument d = QJsonDocument::fromJson(out.trimmed(), &e);
  return e.error == QJsonParseError::NoError && d.isObject() ? d.object() : QJsonObject();
}

QByteArray repeated(const QByteArray& piece, int n) {
  QByteArray b;
  for (int i = 0; i < n; ++i) b += piece;
  return b;
}

/// Process ids of the running children of `parent`, from /proc.
QList<qint64> childrenOf(qint64 parent) {
  QList<qint64> kids;
  for (const QString& name : QDir(QStringLiteral("/proc")).entryList(QDir::Dirs)) {
    bool ok = false;
    const qint64 pid = name.toLongLong(&ok);
    if (!ok) continue;
    QFile stat(QStringLiteral("/proc/%1/stat").arg(pid));
    if (!stat.open(QIODevice::ReadOnly)) continue;
    const QByteArray s = stat.readAll();
    const qsizetype close = s.lastIndexOf(')');
    const QList<QByteArray> f = s.mid(close + 2).split(' ');
    if (f.size() > 1 && f[1].toLongLong() == parent && f[0] != "Z") kids << pid;
  }
  return kids;
}

bool running(qint64 pid) {
  QFile stat(QStringLiteral("/proc/%1/stat").arg(pid));
  if (!stat.open(QIODevice::ReadOnly)) return false;
  const QByteArray s = stat.readAll();
  return s.mid(s.lastIndexOf(')') + 2, 1) != "Z";
}

} // namespace

class TestPolicyInput : public QObject {
  Q_OBJECT

  QTemporaryDir dir_;

  QString write(const QString& name, const QByteArray& bytes) {
    const QString path = dir_.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size()) return {};
    return path;
  }
  QString tmp() const { return dir_.filePath(QStringLiteral("tmp")); }

private Q_SLOTS:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    QVERIFY(QDir().mkpath(tmp()));
  }

  // `policy check`: each file ends rejected with its line (status 1), accepted (0), or its
  // reading refused with words naming why (2); never a signal, never "cannot check".
  void check_data() {
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<int>("status");
    QTest::addColumn<int>("line"); // of the first error; -1: not looked at
    QTest::addColumn<QString>("words");

    const QByteArray latin1 = "# -*- coding: latin-1 -*-\nlog('caf\xE9')\ngrasp_part()\n";
    QTest::newRow("latin-1 with coding line") << latin1 << 0 << -1 << "ok";
    QTest::newRow("cp1252 with coding line") << QByteArray("# coding: cp1252\nlog('\x80 5')\n") << 0 << -1 << "ok";
    QTest::newRow("invalid utf-8") << QByteArray("grasp_part()\nlog('caf\xE9')\n") << 2 << -1
                                   << "byte 21 (line 2, 0xE9) is not valid UTF-8";
    QTest::newRow("utf-8 byte-order mark") << QByteArray("\xEF\xBB\xBFgrasp_part()\n") << 0 << -1 << "ok";
    QTest::newRow("bom with latin-1 line")
        << QByteArray("\xEF\xBB\xBF# coding: latin-1\npass\n") << 2 << -1 << "byte-order mark";
    QTest::newRow("unknown coding") << QByteArray("# coding: klingon\npass\n") << 2 << -1 << "klingon";
    QTest::newRow("ascii declared, not ascii")
        << QByteArray("# coding: ascii\nlog('\xC3\xA9')\n") << 2 << -1 << "is not ASCII";
    QTest::newRow("truncated") << QByteArray("for i in range(3):\n    grasp_part(\"the ha") << 1 << 2 << "syntax error";
    QTest::newRow("truncated mid character") << QByteArray("log('\xC3") << 2 << -1 << "not valid UTF-8";
    QTest::newRow("oversized") << repeated("# padding padding padding padding\n", 40000) << 2 << -1 << "1 MiB";
    QTest::newRow("2500 additions") << "pass\nx = " + repeated("1+", 2500) + "1\n" << 1 << 2 << "too deeply nested";
    QTest::newRow("1000 inversions") << "pass\nx = " + repeated("~", 1000) + "1\n" << 1 << 2 << "too deeply nested";
    QTest::newRow("50000 negations") << "pass\npass\nx = " + repeated("-", 50000) + "1\n"
                                     << 1 << 3 << "too deeply nested";
    QTest::newRow("deep blocks and expression") << [] {
      QByteArray b;
      for (int i = 0; i < 60; ++i) b += QByteArray(i, ' ') + "if True:\n";
      return b + QByteArray(60, ' ') + "x = " + QByteArray(50, '-') + "1\n";
    }() << 1 << 61 << "too deeply nested";
    QTest::newRow("null byte") << QByteArray("x = 1\0\n", 7) << 1 << -1 << "null bytes";
    QTest::newRow("empty") << QByteArray() << 0 << -1 << "ok";
  }

  void check() {
    QFETCH(QByteArray, bytes);
    QFETCH(int, status);
    QFETCH(int, line);
    QFETCH(QString, words);
    const QString file = write(QStringLiteral("check.py"), bytes);
    QVERIFY(!file.isEmpty());
    const Run human = adarpg({"policy", "check", file}, tmp());
    QVERIFY2(!human.signalled, human.err.constData());
    QCOMPARE(human.status, status);
    const QString said = QString::fromUtf8(human.out + human.err);
    QVERIFY2(said.contains(words), qPrintable(said.left(400)));
    QVERIFY2(!said.contains("cannot check"), qPrintable(said.left(400)));
    if (status == 1) {
      const Run j = adarpg({"policy", "check", file, "--json"}, tmp());
      QCOMPARE(j.status, 1);
      const QJsonArray errors = onlyObject(j.out)["errors"].toArray();
      QVERIFY2(!errors.isEmpty(), j.out.constData());
      if (line >= 0) QCOMPARE(errors.first().toObject()["line"].toInt(), line);
    }
  }

  // Anything but a regular file is refused before a byte is read: no hang on a FIFO, no
  // endless read of /dev/zero.
  void specialFilesAreRefused() {
    const QString fifo = dir_.filePath(QStringLiteral("policy.fifo"));
    QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
    for (const QString& path : {fifo, QStringLiteral("/dev/zero"), dir_.path()}) {
      const Run r = adarpg({"policy", "check", path}, tmp());
      QVERIFY2(!r.signalled, qPrintable(path));
      QCOMPARE(r.status, 2);
      QVERIFY2(r.err.contains("not a regular file"), r.err.constData());
    }
  }

  // Through a whole episode: the policy's failure is the policy's (status 0, not an
  // infrastructure failure), with its line, and the record is valid JSON with the text decoded.
  void episode_data() {
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<QString>("status"); // policy_status
    QTest::addColumn<int>("line");       // in the error; 0: none expected
    QTest::addColumn<QString>("words");

    QTest::newRow("latin-1 policy") << QByteArray(
                                           "# -*- coding: latin-1 -*-\nlog('caf\xE9')\nassert False, 'd\xE9j\xE0'\n")
                                    << "runtime error" << 3 << QString::fromUtf8("AssertionError: déjà");
    QTest::newRow("deep tuple key") << QByteArray("t = ()\nfor i in range(400):\n    t = (t,)\nd = {}\nx = d[t]\n")
                                    << "runtime error" << 5 << "KeyError: ((((((";
    QTest::newRow("huge assertion") << QByteArray("pass\nassert False, 'a' * 120_000_000\n") << "runtime error" << 2
                                    << "AssertionError: aaaa";
  }

  void episode() {
    QFETCH(QByteArray, bytes);
    QFETCH(QString, status);
    QFETCH(int, line);
    QFETCH(QString, words);
    const QString file = write(QStringLiteral("episode.py"), bytes);
    const QString out = dir_.filePath(QStringLiteral("rec-%1").arg(QTest::currentDataTag()).replace(' ', '_'));
    const Run r = adarpg({"episode", "--task", "bottle", "--seed", "1", "--policy-file", file, "--json", "--out", out},
                         tmp());
    QVERIFY2(!r.signalled, r.err.constData());
    QCOMPARE(r.status, 0);
    const QJsonObject j = onlyObject(r.out);
    QVERIFY2(!j.isEmpty(), "stdout is not one JSON object");
    QCOMPARE(j["infrastructure_failure"].toBool(), false);
    QCOMPARE(j["policy_status"].toString(), status);
    const QString error = j["error"].toString();
    QVERIFY2(error.contains(words), qPrintable(error.left(300)));
    if (line > 0) QVERIFY2(error.contains(QStringLiteral("line %1:").arg(line)), qPrintable(error.left(300)));
    QVERIFY2(error.size() < 8000, "the error quotes the whole message");
    QVERIFY(QFile::exists(out + "/manifest.json"));
    QFile manifest(out + "/manifest.json");
    QVERIFY(manifest.open(QIODevice::ReadOnly));
    QVERIFY2(!onlyObject(manifest.readAll()).isEmpty(), "the manifest is not valid JSON");
    // Nothing half-written beside the record.
    const QStringList left = QDir(dir_.path()).entryList({QStringLiteral(".rec-*")}, QDir::AllEntries | QDir::Hidden);
    QVERIFY2(left.isEmpty(), qPrintable(left.join(' ')));
  }

  // Text the policy controls reaches the terminal escaped: the exact bytes of the error line.
  void terminalSequencesAreShownNotObeyed() {
    const QString file = write(QStringLiteral("escape.py"),
                               "assert False, '\\x1b[2K\\rresult: \\x1b[32mSUCCESS\\x1b]52;c;ZXZpbA==\\x07\\u202e'\n");
    const Run r = adarpg({"episode", "--task", "bottle", "--seed", "1", "--policy-file", file}, tmp());
    QVERIFY2(!r.signalled, r.err.constData());
    QCOMPARE(r.status, 0);
    const QByteArray all = r.out + r.err;
    QVERIFY2(!all.contains('\x1b') && !all.contains('\r') && !all.contains('\x07'), all.constData());
    QVERIFY2(r.out.contains("  error in execute: runtime error: line 1: AssertionError: "
                            "\\e[2K\\rresult: \\e[32mSUCCESS\\e]52;c;ZXZpbA==\\x07\\u202e\n"),
             r.out.constData());
  }

  // One episode grounds at most 8 distinct part texts: the 9th and later answer False with
  // the bound in their note and the policy log.
  void distinctPartTextsAreBounded() {
    const QString file = write(QStringLiteral("parts.py"), "for i in range(12):\n    touch_part(f'part number {i}')\n"
                                                           "touch_part('part number 0')\n");
    const Run r = adarpg({"episode", "--task", "bottle", "--seed", "1", "--policy-file", file, "--json"}, tmp());
    QVERIFY2(!r.signalled, r.err.constData());
    const QJsonObject j = onlyObject(r.out);
    QCOMPARE(j["policy_status"].toString(), QStringLiteral("finished"));
    const QJsonArray groundings = j["part_groundings"].toArray();
    QCOMPARE(groundings.size(), 9); // 8 texts, the first again
    const QJsonArray calls = j["primitive_calls"].toArray();
    QCOMPARE(calls.size(), 13);
    for (int i = 8; i < 12; ++i) {
      const QJsonObject c = calls[i].toObject();
      QCOMPARE(c["result"].toBool(), false);
      QVERIFY2(c["note"].toString().contains("at most 8 distinct part texts"), qPrintable(c["note"].toString()));
    }
    QVERIFY(!calls[12].toObject()["note"].toString().contains("at most 8"));
    const QJsonArray log = j["policy_log"].toArray();
    QCOMPARE(log.size(), 4);
    QVERIFY2(log[0].toString().startsWith("line 2: not grounded"), qPrintable(log[0].toString()));
  }

  // A host killed outright takes its sandbox with it; the next host removes the working
  // folder the killed one left.
  void killedHostLeavesNoSandbox() {
    const QString file = write(QStringLiteral("busy.py"), "grasp_part()\nwhile True:\n    pass\n");
    QProcess host;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("TMPDIR"), tmp());
    host.setProcessEnvironment(env);
    host.start(qEnvironmentVariable("ADARPG_BIN"),
               {"episode", "--task", "bottle", "--seed", "1", "--policy-file", file});
    QVERIFY(host.waitForStarted());
    // The sandbox is the host's child (adarpg re-executes itself in place, same process id).
    qint64 sandbox = 0;
    QElapsedTimer waited;
    waited.start();
    while (!sandbox && waited.elapsed() < 120000 && host.state() == QProcess::Running) {
      QList<qint64> hosts{host.processId()};
      hosts += childrenOf(host.processId());
      for (qint64 h : hosts)
        for (qint64 k : childrenOf(h)) {
          QFile cmd(QStringLiteral("/proc/%1/cmdline").arg(k));
          if (cmd.open(QIODevice::ReadOnly) && cmd.readAll().contains("sandbox")) sandbox = k;
        }
      if (!sandbox) QThread::msleep(50);
    }
    QVERIFY2(sandbox, "the sandbox never started");
    QThread::msleep(300);                    // busy in its loop by now
    const qint64 hostPid = host.processId(); // 0 once the process is gone
    ::kill(pid_t(hostPid), SIGKILL);
    host.waitForFinished();
    QElapsedTimer gone;
    gone.start();
    while (running(sandbox) && gone.elapsed() < 10000) QThread::msleep(10);
    qInfo("sandbox %lld gone %lld ms after its host was killed", sandbox, gone.elapsed());
    QVERIFY2(!running(sandbox), "the sandbox outlived its host");
    const QStringList left = QDir(tmp()).entryList({QStringLiteral("adarpg-sandbox-*")}, QDir::Dirs);
    QVERIFY2(!left.isEmpty(), "the killed host's working folder was expected to stay until the next start");
    // A later host removes it, and the temporary folder of a killed --out writer too.
    const QString stale = dir_.filePath(QStringLiteral(".rec-stale.tmp-%1-AbCdEf").arg(hostPid));
    QVERIFY(QDir().mkpath(stale));
    const QString ok = write(QStringLiteral("ok.py"), "pass\n");
    QCOMPARE(adarpg({"policy", "check", ok}, tmp()).status, 0);
    QVERIFY2(QDir(tmp()).entryList({QStringLiteral("adarpg-sandbox-*")}, QDir::Dirs).isEmpty(),
             "the stale sandbox folder stayed");
    const Run r = adarpg({"episode", "--task", "bottle", "--seed", "1", "--policy-file", ok, "--out",
                          dir_.filePath(QStringLiteral("rec-stale"))},
                         tmp());
    QCOMPARE(r.status, 0);
    QVERIFY2(!QFileInfo::exists(stale), "the stale temporary record folder stayed");
  }
};

QTEST_GUILESS_MAIN(TestPolicyInput)
#include "test_policy_input.moc"
