// The policy sandbox: static rejection, skill RPC and feedback, host-side limits.
#include "core/policy/PolicyRunner.h"

#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QThread>
#include <QtTest>

#include <algorithm>
#include <cerrno>
#include <sys/wait.h>

#include <string>
#include <utility>
#include <vector>

using namespace adarpg;

namespace {

/// Records every call and answers from a script of feedback values.
class FakeSkills : public SkillHandler {
public:
  std::vector<SkillCall> calls;
  std::vector<std::pair<std::string, int>> logs;
  std::vector<bool> answers; ///< feedback for the first calls, in order
  bool fallback = true;      ///< feedback once `answers` runs out
  int cancelAfterCalls = -1;

  bool invoke(const SkillCall& call) override {
    calls.push_back(call);
    const std::size_t i = calls.size() - 1;
    return i < answers.size() ? answers[i] : fallback;
  }
  void log(const std::string& message, int line) override { logs.emplace_back(message, line); }
  bool cancelled() const override {
    return cancelAfterCalls >= 0 && static_cast<int>(calls.size()) >= cancelAfterCalls;
  }
};

/// A bottle whose cap turns only counter-clockwise, `turns` times, then comes off.
class FakeBottle : public SkillHandler {
public:
  int turns = 4;
  int turned = 0;
  bool held = false;
  bool off = false;
  int pulls = 0;
  int grasps = 0;
  std::vector<std::string> logLines;

  bool invoke(const SkillCall& c) override {
    if (c.name == "grasp_part") return held = (++grasps > 1); // the first approach misses
    if (c.name == "release_part") {
      held = false;
      return true;
    }
    if (!held) return false;
    if (c.name == "rotate_part") {
      if (c.flag || turned >= turns) return false;
      ++turned;
      return true;
    }
    if (c.name == "pull_part") {
      ++pulls;
      if (turned >= turns) off = true;
      return off;
    }
    return false;
  }
  void log(const std::string& message, int) override { logLines.push_back(message); }
};

PolicyLimits quickLimits() {
  PolicyLimits l;
  l.wallSeconds = 120;
  l.computeSeconds = 30;
  l.cpuSeconds = 60;
  return l;
}

// No child of this process is left running or unreaped.
bool noChildren() {
  int st = 0;
  const pid_t p = ::waitpid(-1, &st, WNOHANG | __WALL);
  return p == -1 && errno == ECHILD;
}

QString fromResource(const char* path) {
  QFile f(QString::fromLatin1(path));
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(f.readAll());
}

} // namespace

class TestPolicySandbox : public QObject {
  Q_OBJECT

  PolicyRunner runner_;

private Q_SLOTS:
  void initTestCase() {
    QVERIFY2(!runner_.interpreter().empty(), "no python3 to run the sandbox");
    qInfo("sandbox interpreter: %s", runner_.interpreter().c_str());
  }

  void rejectsBeforeRunning_data() {
    QTest::addColumn<QString>("code");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("words");
    QTest::newRow("import") << "grasp_part()\nimport os\n" << 2 << "import is not allowed";
    QTest::newRow("__import__") << "grasp_part()\nx = 1\n__import__('os')\n" << 3 << "__import__";
    QTest::newRow("from import") << "grasp_part()\nfrom x import y\n" << 2 << "import is not allowed";
    QTest::newRow("attribute") << "grasp_part()\n\n\nx = ().__class__\n" << 4 << "attribute access";
    QTest::newRow("dunder string") << "grasp_part()\nlog('__class__')\n" << 2 << "special names";
    QTest::newRow("open") << "grasp_part()\nf = open('/etc/passwd')\n" << 2 << "call of 'open'";
    QTest::newRow("getattr") << "grasp_part()\ngetattr(1, 'real')\n" << 2 << "call of 'getattr'";
    QTest::newRow("lambda") << "grasp_part()\nf = lambda: 1\n" << 2 << "lambda";
    QTest::newRow("class") << "grasp_part()\nclass A:\n  pass\n" << 2 << "class";
    QTest::newRow("try") << "grasp_part()\ntry:\n  pass\nexcept:\n  pass\n" << 2 << "try";
    QTest::newRow("syntax") << "grasp_part()\nif True\n  pass\n" << 2 << "syntax error";
  }

  void rejectsBeforeRunning() {
    QFETCH(QString, code);
    QFETCH(int, line);
    QFETCH(QString, words);
    const std::vector<PolicyIssue> issues = runner_.check(code.toStdString());
    QVERIFY(!issues.empty());
    QCOMPARE(issues.front().line, line);
    QVERIFY2(QString::fromStdString(issues.front().message).contains(words), issues.front().message.c_str());

    FakeSkills skills;
    const PolicyResult r = runner_.run(code.toStdString(), skills, quickLimits());
    QCOMPARE(r.status, PolicyResult::Status::Rejected);
    QCOMPARE(r.skillCalls, 0);
    QVERIFY(skills.calls.empty()); // line 1 calls grasp_part: nothing ran
    QVERIFY(QString::fromStdString(r.summary()).startsWith("rejected: line " + QString::number(line)));
  }

  void callsAndFeedback() {
    const std::string code = "grasp_part('bottle cap')\n"
                             "turns = 0\n"
                             "while rotate_part(clockwise=False):\n"
                             "    turns += 1\n"
                             "log(f'turned {turns}')\n"
                             "if pull_part():\n"
                             "    move_part(positive=False)\n"
                             "release_part()\n";
    FakeSkills skills;
    skills.answers = {true, true, true, true, false, true, true, true};
    const PolicyResult r = runner_.run(code, skills, quickLimits());
    QVERIFY2(r.ok(), r.summary().c_str());
    const std::vector<std::string> names = {"grasp_part",  "rotate_part", "rotate_part", "rotate_part",
                                            "rotate_part", "pull_part",   "move_part",   "release_part"};
    QCOMPARE(skills.calls.size(), names.size());
    for (std::size_t i = 0; i < names.size(); ++i) QCOMPARE(skills.calls[i].name, names[i]);
    QCOMPARE(skills.calls[0].part, std::string("bottle cap"));
    QCOMPARE(skills.calls[0].line, 1);
    QCOMPARE(skills.calls[1].flag, false);
    QCOMPARE(skills.calls[1].line, 3);
    QCOMPARE(skills.calls[6].flag, false);
    QCOMPARE(skills.calls[6].line, 7);
    QCOMPARE(r.skillCalls, 8);
    QCOMPARE(skills.logs.size(), std::size_t(1));
    QCOMPARE(skills.logs[0].first, std::string("turned 3"));
    QCOMPARE(skills.logs[0].second, 5);

    // The other branch: a failed pull skips the move.
    FakeSkills refused;
    refused.answers = {true, false, false};
    const PolicyResult r2 = runner_.run(code, refused, quickLimits());
    QVERIFY2(r2.ok(), r2.summary().c_str());
    QCOMPARE(refused.calls.size(), std::size_t(4));
    QCOMPARE(refused.calls[3].name, std::string("release_part"));
    QCOMPARE(refused.logs[0].first, std::string("turned 0"));
  }

  void defaultsAndFunctions() {
    const std::string code = "def turn(n, cw=True):\n"
                             "    done = 0\n"
                             "    for _ in range(n):\n"
                             "        if rotate_part(cw):\n"
                             "            done += 1\n"
                             "    return done\n"
                             "touch_part()\n"
                             "log(turn(2))\n"
                             "move_part()\n";
    FakeSkills skills;
    const PolicyResult r = runner_.run(code, skills, quickLimits());
    QVERIFY2(r.ok(), r.summary().c_str());
    QCOMPARE(skills.calls.size(), std::size_t(4));
    QCOMPARE(skills.calls[0].name, std::string("touch_part"));
    QVERIFY(skills.calls[0].part.empty());
    QCOMPARE(skills.calls[1].line, 4);
    QVERIFY(skills.calls[1].flag);
    QVERIFY(skills.calls[3].flag);
    QCOMPARE(skills.logs[0].first, std::string("2"));
  }

  void logAndPrintLines() {
    FakeSkills skills;
    const PolicyResult r = runner_.run("log('first')\n\nprint('a', 2, sep='-')\nprint()\n", skills, quickLimits());
    QVERIFY2(r.ok(), r.summary().c_str());
    QCOMPARE(skills.logs.size(), std::size_t(3));
    QCOMPARE(skills.logs[0], std::make_pair(std::string("first"), 1));
    QCOMPARE(skills.logs[1], std::make_pair(std::string("a-2"), 3));
    QCOMPARE(skills.logs[2], std::make_pair(std::string(), 4));
    QCOMPARE(r.output, std::string("first\na-2\n"));
  }

  void busyLoopTimesOut() {
    PolicyLimits l = quickLimits();
    l.computeSeconds = 1;
    FakeSkills skills;
    QElapsedTimer t;
    t.start();
    const PolicyResult r = runner_.run("push_part()\nwhile True:\n    pass\n", skills, l);
    QCOMPARE(r.status, PolicyResult::Status::Timeout);
    QCOMPARE(r.skillCalls, 1);
    QVERIFY2(t.elapsed() < 20000, "the timeout took far too long");
  }

  void cpuLimitStopsTheChild() {
    PolicyLimits l = quickLimits();
    l.cpuSeconds = 1; // the child's own RLIMIT_CPU fires before the host's compute limit
    FakeSkills skills;
    const PolicyResult r = runner_.run("x = 0\nwhile True:\n    x += 1\n", skills, l);
    QCOMPARE(r.status, PolicyResult::Status::Timeout);
    QVERIFY2(QString::fromStdString(r.summary()).contains("CPU"), r.summary().c_str());
  }

  void callLimit() {
    PolicyLimits l = quickLimits();
    l.maxSkillCalls = 20;
    FakeSkills skills;
    const PolicyResult r = runner_.run("while True:\n    push_part()\n", skills, l);
    QCOMPARE(r.status, PolicyResult::Status::CallLimit);
    QCOMPARE(r.skillCalls, 20);
    QCOMPARE(skills.calls.size(), std::size_t(20));
    QVERIFY(!r.issues.empty());
    QCOMPARE(r.issues.front().line, 2);
  }

  void printFlood() {
    PolicyLimits l = quickLimits();
    l.maxOutputBytes = 4096;
    FakeSkills skills;
    const PolicyResult r = runner_.run("while True:\n    print('x' * 100)\n", skills, l);
    QCOMPARE(r.status, PolicyResult::Status::OutputLimit);
    QVERIFY(r.output.size() <= l.maxOutputBytes);
    QVERIFY(skills.logs.size() < 50);

    // One giant line is cut off while it is read, not buffered whole.
    FakeSkills giant;
    const PolicyResult r2 = runner_.run("log('y' * 5000000)\n", giant, l);
    QCOMPARE(r2.status, PolicyResult::Status::OutputLimit);
    QVERIFY(giant.logs.empty());
  }

  void runtimeErrors_data() {
    QTest::addColumn<QString>("code");
    QTest::addColumn<int>("line");
    QTest::addColumn<QString>("words");
    QTest::newRow("zero division") << "x = 1\ny = x / 0\n" << 2 << "ZeroDivisionError";
    QTest::newRow("bad argument") << "grasp_part()\nrotate_part('left')\n" << 2 << "True or False";
    QTest::newRow("bad part") << "grasp_part(3)\n" << 1 << "expects text";
    QTest::newRow("missing builtin") << "\nx = open\n" << 2 << "NameError";
    QTest::newRow("recursion") << "def f(n):\n    return f(n + 1)\nf(0)\n" << 2 << "RecursionError";
    QTest::newRow("memory") << "\nx = 'a' * (2 ** 34)\n" << 2 << "MemoryError";
  }

  void runtimeErrors() {
    QFETCH(QString, code);
    QFETCH(int, line);
    QFETCH(QString, words);
    FakeSkills skills;
    const PolicyResult r = runner_.run(code.toStdString(), skills, quickLimits());
    QCOMPARE(r.status, PolicyResult::Status::RuntimeError);
    QVERIFY(!r.issues.empty());
    QCOMPARE(r.issues.front().line, line);
    QVERIFY2(QString::fromStdString(r.issues.front().message).contains(words), r.summary().c_str());
  }

  void cancellation() {
    FakeSkills skills;
    skills.cancelAfterCalls = 3;
    const PolicyResult r = runner_.run("while True:\n    pull_part()\n", skills, quickLimits());
    QCOMPARE(r.status, PolicyResult::Status::Cancelled);
    QCOMPARE(skills.calls.size(), std::size_t(3));
  }

  void seededRandom() {
    const std::string code = "log(random())\nlog(random())\n";
    PolicyLimits l = quickLimits();
    l.seed = 7;
    FakeSkills a, b, c;
    QVERIFY(runner_.run(code, a, l).ok());
    QVERIFY(runner_.run(code, b, l).ok());
    l.seed = 8;
    QVERIFY(runner_.run(code, c, l).ok());
    QCOMPARE(a.logs, b.logs);
    QVERIFY(a.logs != c.logs);
    const double v = std::stod(a.logs[0].first);
    QVERIFY(v >= 0.0 && v < 1.0);
  }

  void missingInterpreter() {
    PolicyRunner none("/nonexistent/bin/python3");
    QVERIFY(none.interpreter().empty());
    FakeSkills skills;
    const PolicyResult r = none.run("pass\n", skills);
    QCOMPARE(r.status, PolicyResult::Status::Crashed);
    QVERIFY2(QString::fromStdString(r.summary()).contains("no python3"), r.summary().c_str());
    QVERIFY(!none.check("pass\n").empty()); // unchecked code never passes
  }

  void crashedChildIsReported() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const auto fakePython = [&](const char* name, const char* body) {
      const QString path = dir.filePath(QString::fromLatin1(name));
      QFile f(path);
      if (!f.open(QIODevice::WriteOnly)) return QString();
      f.write(QByteArray("#!/bin/sh\n") + body + "\n");
      f.close();
      f.setPermissions(QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
      return path;
    };
    FakeSkills skills;
    PolicyRunner exits(fakePython("exits", "echo boom >&2; exit 3").toStdString());
    const PolicyResult r = exits.run("pass\n", skills, quickLimits());
    QCOMPARE(r.status, PolicyResult::Status::Crashed);
    QVERIFY2(QString::fromStdString(r.summary()).contains("boom"), r.summary().c_str());
    QVERIFY2(QString::fromStdString(r.summary()).contains("code 3"), r.summary().c_str());

    PolicyRunner killed(fakePython("killed", "kill -9 $$").toStdString());
    const PolicyResult r2 = killed.run("pass\n", skills, quickLimits());
    QCOMPARE(r2.status, PolicyResult::Status::Crashed);
    QVERIFY2(QString::fromStdString(r2.summary()).contains("signal 9"), r2.summary().c_str());
  }

  void bottlePolicy() {
    const QString code = fromResource(":/policies/bottle.py");
    QVERIFY(!code.isEmpty());
    const std::vector<PolicyIssue> issues = runner_.check(code.toStdString());
    for (const PolicyIssue& i : issues) qWarning("line %d: %s", i.line, i.message.c_str());
    QVERIFY(issues.empty());

    FakeBottle bottle;
    PolicyLimits l = quickLimits();
    l.seed = 3;
    const PolicyResult r = runner_.run(code.toStdString(), bottle, l);
    QVERIFY2(r.ok(), r.summary().c_str());
    QVERIFY2(bottle.off, r.output.c_str());
    QCOMPARE(bottle.turned, bottle.turns);
    QVERIFY(r.skillCalls <= 70);
  }

  void worksFromWorkerThreads() {
    // Two runs at once, each on its own thread with no event loop.
    FakeSkills a, b;
    PolicyResult ra, rb;
    const std::string code = "for _ in range(50):\n    push_part()\n";
    QThread* ta = QThread::create([&] { ra = runner_.run(code, a, quickLimits()); });
    QThread* tb = QThread::create([&] { rb = runner_.run(code, b, quickLimits()); });
    ta->start();
    tb->start();
    QVERIFY(ta->wait(60000));
    QVERIFY(tb->wait(60000));
    delete ta;
    delete tb;
    QVERIFY2(ra.ok(), ra.summary().c_str());
    QVERIFY2(rb.ok(), rb.summary().c_str());
    QCOMPARE(a.calls.size(), std::size_t(50));
    QCOMPARE(b.calls.size(), std::size_t(50));
  }

  void healthyAfterwards() {
    FakeSkills skills;
    const PolicyResult r = runner_.run("grasp_part()\n", skills, quickLimits());
    QVERIFY2(r.ok(), r.summary().c_str());
    QCOMPARE(r.summary(), std::string("finished: 1 skill call"));
    QVERIFY2(noChildren(), "a sandbox process was left behind");
  }

  // Reported, not asserted: timing targets belong to benchmarks. Best of three, since the
  // machine may be busy.
  void reportTimings() {
    FakeSkills skills;
    PolicyLimits l = quickLimits();
    l.maxSkillCalls = 2000;
    const int n = 1000;
    const std::string loop = "for _ in range(" + std::to_string(n) + "):\n    push_part()\n";
    double startMs = 1e9, callUs = 1e9;
    for (int rep = 0; rep < 3; ++rep) {
      QElapsedTimer t;
      t.start();
      QVERIFY(runner_.run("pass\n", skills, l).ok());
      const double emptyMs = t.nsecsElapsed() / 1e6;
      t.restart();
      const PolicyResult r = runner_.run(loop, skills, l);
      const double loopMs = t.nsecsElapsed() / 1e6;
      QVERIFY2(r.ok(), r.summary().c_str());
      startMs = std::min(startMs, emptyMs);
      callUs = std::min(callUs, (loopMs - emptyMs) * 1000.0 / n);
    }
    qInfo("sandbox start-up (empty policy, start to reap): %.1f ms; skill call round trip: %.1f us "
          "(%d calls)",
          startMs, callUs, n);
  }
};

QTEST_GUILESS_MAIN(TestPolicySandbox)
#include "test_policy_sandbox.moc"
