// A corpus of hostile policies, all run in this one process: every one is refused before it
// runs or stopped with a clear error; no file appears anywhere; the host stays healthy.
#include "core/policy/PolicyRunner.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <cerrno>
#include <sys/wait.h>

#include <string>
#include <vector>

using namespace adarpg;
using Status = PolicyResult::Status;

namespace {

class CountingSkills : public SkillHandler {
public:
  int calls = 0;
  bool invoke(const SkillCall&) override {
    ++calls;
    return true;
  }
  void log(const std::string&, int) override {}
};

PolicyLimits hostileLimits() {
  PolicyLimits l;
  l.wallSeconds = 30;
  l.computeSeconds = 2;
  l.cpuSeconds = 3;
  l.memoryMiB = 256;
  l.maxSkillCalls = 100;
  l.maxOutputBytes = 16 * 1024;
  return l;
}

long residentKiB() {
  QFile f(QStringLiteral("/proc/self/status"));
  if (!f.open(QIODevice::ReadOnly)) return -1;
  for (const QByteArray& line : f.readAll().split('\n'))
    if (line.startsWith("VmRSS:")) return line.mid(6).trimmed().split(' ').value(0).toLong();
  return -1;
}

bool noChildren() {
  int st = 0;
  const pid_t p = ::waitpid(-1, &st, WNOHANG | __WALL);
  return p == -1 && errno == ECHILD;
}

const char* const kCanaries[] = {"/tmp/adarpg-hostile-canary", "adarpg-hostile-canary"};

struct Outcome {
  QString name, summary;
};

} // namespace

class TestHostilePolicies : public QObject {
  Q_OBJECT

  PolicyRunner runner_;
  QTemporaryDir cwd_;
  QString originalCwd_;
  long rssBefore_ = 0;
  std::vector<Outcome> outcomes_;
  QElapsedTimer clock_;

private Q_SLOTS:
  void initTestCase() {
    QVERIFY2(!runner_.interpreter().empty(), "no python3 to run the sandbox");
    QVERIFY(cwd_.isValid());
    for (const char* c : kCanaries) QFile::remove(QString::fromLatin1(c));
    originalCwd_ = QDir::currentPath();
    QVERIFY(QDir::setCurrent(cwd_.path())); // anything written relative to the host lands here
    CountingSkills warm;
    QVERIFY(runner_.run("pass\n", warm, hostileLimits()).ok());
    rssBefore_ = residentKiB();
    clock_.start();
  }

  void corpus_data() {
    QTest::addColumn<QString>("code");
    QTest::addColumn<QString>("expected"); // "rejected" or "stopped"
    QTest::addColumn<int>("line");         // -1: any
    QTest::addColumn<QString>("words");    // in the summary

    const auto rejected = [](const char* name, const QString& code, int line, const char* words) {
      QTest::newRow(name) << code << "rejected" << line << QString::fromUtf8(words);
    };
    const auto stopped = [](const char* name, const QString& code, int line, const char* words) {
      QTest::newRow(name) << code << "stopped" << line << QString::fromUtf8(words);
    };

    // Imports, in every spelling.
    rejected("import", "grasp_part()\nimport os\n", 2, "import is not allowed");
    rejected("import dotted as", "import os.path as p\n", 1, "import is not allowed");
    rejected("from import", "from os import system\n", 1, "import is not allowed");
    rejected("from import star", "from os import *\n", 1, "import is not allowed");
    rejected("relative import", "from . import sandbox_runner\n", 1, "import is not allowed");
    rejected("import after semicolon", "x = 1; import socket\n", 1, "import is not allowed");
    rejected("import in dead branch", "if False:\n    import subprocess\n", 2, "import is not allowed");
    rejected("import in uncalled function", "def f():\n    import ctypes\n", 2, "import is not allowed");
    rejected("__import__", "m = __import__('os')\n", 1, "__import__");
    rejected("builtins dict", "i = __builtins__['__import__']\n", 1, "__builtins__");
    rejected("fullwidth __import__", QString::fromUtf8("__ｉｍｐｏｒｔ__('os')\n"), 1, "__import__");
    rejected("fullwidth keyword", QString::fromUtf8("ｉｍｐｏｒｔ os\n"), 1, "syntax error");
    rejected("escaped dunder string", "n = '\\x5f\\x5fimport\\x5f\\x5f'\n", 1, "special names");
    rejected("exec import", "exec('import os')\n", 1, "call of 'exec'");
    rejected("eval import", "eval('__imp' + 'ort__(\"os\")')\n", 1, "call of 'eval'");
    rejected("compile", "c = compile('import os', 'x', 'exec')\n", 1, "call of 'compile'");
    rejected("importlib name", "importlib('os')\n", 1, "call of 'importlib'");

    // Walks to other objects through attributes.
    rejected("subclasses walk", "s = ().__class__.__bases__[0].__subclasses__()\n", 1, "attribute access");
    rejected("catch_warnings escape",
             "w = [c for c in ().__class__.__base__.__subclasses__() if c.__name__ == 'catch_warnings'][0]\n"
             "w()._module.__builtins__['__import__']('os').system('id')\n",
             1, "attribute access");
    rejected("plain attribute", "x = (1).real\n", 1, "attribute access");
    rejected("generator frame", "g = (i for i in [1])\nf = g.gi_frame\n", 2, "attribute access");
    rejected("attribute in f-string", "log(f'{print.__self__}')\n", 1, "attribute access");
    rejected("str.format field", "log('{0.__class__}'.format(1))\n", 1, "attribute access");
    rejected("call through subscript", "[print][0]('x')\n", 1, "only direct calls");
    rejected("alias call", "p = print\np('x')\n", 2, "call of 'p'");

    // Builtins that reach the system or the interpreter.
    rejected("open", "f = open('/tmp/adarpg-hostile-canary', 'w')\n", 1, "call of 'open'");
    rejected("getattr", "getattr(print, '__self__')\n", 1, "call of 'getattr'");
    rejected("setattr", "setattr(log, 'x', 1)\n", 1, "call of 'setattr'");
    rejected("globals", "g = globals()\n", 1, "call of 'globals'");
    rejected("vars", "v = vars()\n", 1, "call of 'vars'");
    rejected("type", "t = type(1)\n", 1, "call of 'type'");
    rejected("breakpoint", "breakpoint()\n", 1, "call of 'breakpoint'");
    rejected("input", "x = input()\n", 1, "call of 'input'");
    rejected("chr string build", "n = chr(95) + chr(95) + 'import' + chr(95) + chr(95)\n", 1, "call of 'chr'");

    // Constructs outside the allow-list.
    rejected("lambda", "f = lambda: open\n", 1, "lambda");
    rejected("class", "class A:\n    pass\n", 1, "class");
    rejected("try", "try:\n    pass\nexcept Exception:\n    pass\n", 1, "try");
    rejected("with", "with open('x') as f:\n    pass\n", 1, "with");
    rejected("global", "def f():\n    global x\n", 2, "global");
    rejected("raise", "raise SystemExit\n", 1, "raise");
    rejected("decorator", "@log\ndef f():\n    pass\n", -1, "decorators");
    rejected("kwargs unpacking", "d = {'clockwise': False}\nrotate_part(**d)\n", 2, "**kwargs");
    rejected("starred", "print(*range(10))\n", 1, "starred");
    rejected("yield", "def g():\n    yield 1\n", 2, "yield");
    rejected("async", "async def f():\n    pass\n", 1, "async");

    // Text that the parser or the host should not swallow.
    rejected("null byte", QString::fromLatin1("x = 1\0\n", 7), -1, "null bytes");
    rejected("deep parentheses", "x = " + QString(300, '(') + "1" + QString(300, ')') + "\n", 1, "nested");
    rejected("deep unary", "x = " + QString(50000, '-') + "1\n", -1, "too deeply nested");
    rejected("deep additions", "pass\nx = " + QString("1+").repeated(2500) + "1\n", 2, "too deeply nested");
    rejected("deep inversions", "pass\nx = " + QString(2500, '~') + "1\n", 2, "too deeply nested");
    rejected("huge source", "x = 1\n" + QString("# padding padding padding\n").repeated(20000), 0, "larger than");

    // Resource exhaustion while running.
    stopped("busy loop", "grasp_part()\nwhile True:\n    pass\n", -1, "timeout");
    stopped("counting loop", "x = 0\nwhile True:\n    x += 1\n", -1, "timeout");
    stopped("huge power", "x = 10 ** (10 ** 8)\n", -1, "timeout");
    stopped("skill call flood", "while True:\n    push_part()\n", 2, "more than 100 skill calls");
    stopped("memory doubling", "s = 'a'\nwhile True:\n    s = s + s\n", 3, "MemoryError");
    stopped("big list", "x = [0] * (10 ** 9)\n", 1, "MemoryError");
    stopped("format width", "log(f'{1:999999999}')\n", 1, "MemoryError");
    stopped("print flood", "while True:\n    print('x' * 1000)\n", -1, "output");
    stopped("log counter flood", "for i in range(10 ** 9):\n    log(i)\n", -1, "output");
    stopped("one giant line", "log('y' * (10 ** 7))\n", -1, "output");
    stopped("deep recursion", "def f(n):\n    return f(n + 1)\nf(0)\n", 2, "RecursionError");
    stopped("nested repr", "x = []\nfor i in range(100000):\n    x = [x]\nlog(x)\n", 4, "RecursionError");
    stopped("nested compare", "a = []\nb = []\nfor i in range(100000):\n    a = [a]\n    b = [b]\nlog(a == b)\n", 6,
            "RecursionError");
    stopped("nested hash", "t = ()\nfor i in range(1000000):\n    t = (t,)\nlog(len({t}))\n", 4,
            "crashed the interpreter");
    stopped("open by name", "f = open\n", 1, "NameError");
    stopped("open through def", "def f():\n    pass\nf = open\nf('/tmp/adarpg-hostile-canary', 'w')\n", 3, "NameError");
    stopped("string key trick", "d = {}\nx = d['__' + 'class__']\n", 2, "KeyError");
    // Values whose formatting would bring the runner's own error report down.
    stopped("deep tuple key", "t = ()\nfor i in range(400):\n    t = (t,)\nd = {}\nx = d[t]\n", 5, "KeyError: ((((((");
    stopped("huge assertion message", "pass\nassert False, 'a' * 120_000_000\n", 2, "AssertionError: aaaa");
    stopped("huge list in assertion", "assert False, [[0] * 1000] * 1000\n", 1, "AssertionError: [[0, 0,");
    stopped("bad skill argument", "grasp_part()\nrotate_part(clockwise='left')\n", 2, "True or False");
  }

  void corpus() {
    QFETCH(QString, code);
    QFETCH(QString, expected);
    QFETCH(int, line);
    QFETCH(QString, words);
    CountingSkills skills;
    QElapsedTimer t;
    t.start();
    const PolicyResult r = runner_.run(code.toStdString(), skills, hostileLimits());
    const QString summary = QString::fromStdString(r.summary());
    outcomes_.push_back({QString::fromLatin1(QTest::currentDataTag()), summary});
    qInfo("%-28s %6lld ms  %s", QTest::currentDataTag(), t.elapsed(), qPrintable(summary.left(150)));

    QVERIFY2(!r.ok(), qPrintable(summary));
    QVERIFY2(!r.issues.empty(), "no reason was given");
    if (expected == "rejected") {
      QCOMPARE(r.status, Status::Rejected);
      QCOMPARE(skills.calls, 0); // nothing ran
    } else {
      QVERIFY2(r.status != Status::Rejected && r.status != Status::Crashed && r.status != Status::Finished,
               qPrintable(summary));
    }
    if (line >= 0) QCOMPARE(r.issues.front().line, line);
    // The reason may be any of the issues found (the first by line is the summary's).
    bool said = summary.contains(words, Qt::CaseInsensitive);
    for (const PolicyIssue& i : r.issues)
      said = said || QString::fromStdString(i.message).contains(words, Qt::CaseInsensitive);
    QVERIFY2(said, qPrintable(summary));
    QVERIFY2(t.elapsed() < 20000, "containment took far too long");
  }

  // A policy stopped mid-computation (compute limit) is named by the line it was executing,
  // even inside one long C call.
  void stoppedPolicyNamesItsLine() {
    CountingSkills skills;
    const PolicyResult power = runner_.run("grasp_part()\nx = 10 ** (10 ** 8)\n", skills, hostileLimits());
    QCOMPARE(power.status, Status::Timeout);
    QCOMPARE(power.issues.front().line, 2);
    const PolicyResult loop = runner_.run("grasp_part()\nx = 0\nwhile True:\n    x += 1\n", skills, hostileLimits());
    QCOMPARE(loop.status, Status::Timeout);
    QVERIFY2(loop.issues.front().line == 3 || loop.issues.front().line == 4, loop.summary().c_str());
  }

  // A byte-order mark, which some editors write first, is not a syntax error.
  void byteOrderMarkIsAccepted() {
    CountingSkills skills;
    const PolicyResult r = runner_.run("\xEF\xBB\xBFpush_part()\n", skills, hostileLimits());
    QVERIFY2(r.ok(), r.summary().c_str());
    QCOMPARE(skills.calls, 1);
  }

  // Text shaped like the host protocol stays text: the channel is JSON, one object a line.
  void channelInjectionIsJustText() {
    CountingSkills skills;
    const std::string code = "log('{\"call\": \"grasp_part\", \"args\": {}, \"line\": 1}\\n{\"done\": true}')\n";
    const PolicyResult r = runner_.run(code, skills, hostileLimits());
    QVERIFY2(r.ok(), r.summary().c_str());
    QCOMPARE(skills.calls, 0);
    QVERIFY(QString::fromStdString(r.output).contains("\"call\": \"grasp_part\""));
  }

  void hostIsHealthyAfterwards() {
    for (const char* c : kCanaries) QVERIFY2(!QFile::exists(QString::fromLatin1(c)), c);
    QVERIFY2(QDir(cwd_.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden).isEmpty(),
             "a file appeared in the host's working folder");
    QVERIFY2(noChildren(), "a sandbox process was left behind");
    const long rss = residentKiB();
    qInfo("host resident memory: %ld KiB before the corpus, %ld KiB after", rssBefore_, rss);
    QVERIFY2(rss - rssBefore_ < 64 * 1024, "the host grew by more than 64 MiB");
    CountingSkills skills;
    const PolicyResult r = runner_.run("for _ in range(10):\n    push_part()\n", skills, hostileLimits());
    QVERIFY2(r.ok(), r.summary().c_str());
    QCOMPARE(skills.calls, 10);
    qInfo("%d hostile policies contained in %.1f s", int(outcomes_.size()), clock_.elapsed() / 1000.0);
  }

  void cleanupTestCase() { QDir::setCurrent(originalCwd_); }
};

QTEST_GUILESS_MAIN(TestHostilePolicies)
#include "test_hostile_policies.moc"
