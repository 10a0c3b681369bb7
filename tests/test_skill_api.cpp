// The skill API table against everything that must agree with it: the sandbox runner (which
// makes its skill functions from the table and offers the helpers itself), the host's reading
// of the calls, the arguments shown for a call, and the code-generation prompt's skill list.
#include "core/policy/PolicyRunner.h"
#include "core/reasoning/Prompts.h"
#include "core/skills/SkillApi.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QtTest>

#include <algorithm>
#include <set>
#include <sstream>
#include <string>
#include <vector>

using namespace adarpg;

namespace {

/// Records every call; every skill succeeds.
class RecordingSkills : public SkillHandler {
public:
  std::vector<SkillCall> calls;
  std::vector<std::string> logs;
  bool invoke(const SkillCall& call) override {
    calls.push_back(call);
    return true;
  }
  void log(const std::string& message, int) override { logs.push_back(message); }
};

PolicyLimits quickLimits() {
  PolicyLimits l;
  l.wallSeconds = 120;
  l.computeSeconds = 30;
  l.cpuSeconds = 60;
  return l;
}

// The Python built-ins a policy may call besides the API; the runner's own business.
const std::set<std::string> kPythonBuiltins = {"range", "len", "min", "max", "abs", "print"};

QJsonObject tableEntry(const char* name, bool part, const QJsonValue& flag) {
  return QJsonObject{{"name", name}, {"part", part}, {"flag", flag}, {"default", true}};
}

} // namespace

class TestSkillApi : public QObject {
  Q_OBJECT

  PolicyRunner runner_;

  /// Runs the runner script directly with `first` as its first message; its first reply.
  QJsonObject runnerReply(const QJsonObject& first) {
    QFile f(QStringLiteral(":/policy/sandbox_runner.py"));
    if (!f.open(QIODevice::ReadOnly)) return {};
    QProcess p;
    p.start(QString::fromStdString(runner_.interpreter()),
            {QStringLiteral("-I"), QStringLiteral("-S"), QStringLiteral("-c"), QString::fromUtf8(f.readAll())});
    if (!p.waitForStarted(15000)) return {};
    p.write(QJsonDocument(first).toJson(QJsonDocument::Compact) + "\n");
    p.closeWriteChannel();
    if (!p.waitForFinished(15000)) {
      p.kill();
      p.waitForFinished();
      return {};
    }
    const QByteArray line = p.readAllStandardOutput().split('\n').value(0);
    return QJsonDocument::fromJson(line).object();
  }

private Q_SLOTS:
  void initTestCase() { QVERIFY2(!runner_.interpreter().empty(), "no python3 to run the sandbox"); }

  void tableIsConsistent() {
    std::set<std::string> names;
    for (const SkillSpec& s : skillSpecs()) {
      QVERIFY2(names.insert(s.name).second, s.name);
      QCOMPARE(findSkill(s.name), &s);
      QCOMPARE(skillSpec(s.id).name, s.name);
      QVERIFY(!(s.flagName && std::string(s.flagName) == "part"));
      QVERIFY(std::string(s.summary).size() > 10);
    }
    for (const HelperSpec& h : helperSpecs()) QVERIFY2(names.insert(h.name).second, h.name);
    QCOMPARE(apiNames().size(), names.size());
    QVERIFY(!findSkill("random"));
    QVERIFY(!findSkill("no_such_part"));
    QCOMPARE(signatureOf(*findSkill("grasp_part")), std::string("grasp_part(part=None)"));
    QCOMPARE(signatureOf(*findSkill("rotate_part")), std::string("rotate_part(clockwise=True)"));
    QCOMPARE(signatureOf(*findSkill("release_part")), std::string("release_part()"));
  }

  void argumentsAsPythonWritesThem() {
    SkillCall c;
    c.name = "rotate_part";
    c.flag = false;
    QCOMPARE(argumentsOf(c), std::string("clockwise=False"));
    c.name = "move_part";
    c.flag = true;
    QCOMPARE(argumentsOf(c), std::string("positive=True"));
    c.name = "grasp_part";
    QCOMPARE(argumentsOf(c), std::string());
    c.part = "the door handle";
    QCOMPARE(argumentsOf(c), std::string("part=\"the door handle\""));
    c.name = "push_part";
    QCOMPARE(argumentsOf(c), std::string());
  }

  // Every skill of the table exists in the sandbox with exactly the table's parameters:
  // called bare, positionally and by keyword, it reaches the host as the table says.
  void sandboxDefinesEveryTableSkill() {
    std::ostringstream code;
    std::vector<SkillCall> expected;
    int line = 0;
    const auto expect = [&](const SkillSpec& s, const std::string& part, bool flag) {
      SkillCall c;
      c.name = s.name;
      c.part = part;
      c.flag = flag;
      c.line = ++line;
      expected.push_back(c);
    };
    for (const SkillSpec& s : skillSpecs()) {
      const std::string n = s.name;
      const bool dflt = s.flagName ? s.flagDefault : true;
      code << n << "()\n";
      expect(s, "", dflt);
      if (s.takesPart) {
        code << n << "('the knob')\n";
        expect(s, "the knob", dflt);
        code << n << "(part='the lid')\n";
        expect(s, "the lid", dflt);
      }
      if (s.flagName) {
        const char* other = s.flagDefault ? "False" : "True";
        if (!s.takesPart) { // positionally the flag comes after the part
          code << n << "(" << other << ")\n";
          expect(s, "", !s.flagDefault);
        }
        code << n << "(" << s.flagName << "=" << other << ")\n";
        expect(s, "", !s.flagDefault);
      }
    }
    for (const HelperSpec& h : helperSpecs()) { // the helpers run too
      code << "log(" << h.name << ")\n";
      ++line;
    }
    code << "log(random() < 1)\n";
    RecordingSkills skills;
    const PolicyResult r = runner_.run(code.str(), skills, quickLimits());
    QVERIFY2(r.ok(), (r.summary() + "\n" + code.str()).c_str());
    QCOMPARE(skills.calls.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
      const std::string where = expected[i].name + " at line " + std::to_string(expected[i].line);
      QVERIFY2(skills.calls[i].name == expected[i].name, where.c_str());
      QVERIFY2(skills.calls[i].part == expected[i].part, where.c_str());
      QVERIFY2(skills.calls[i].flag == expected[i].flag, where.c_str());
      QVERIFY2(skills.calls[i].line == expected[i].line, where.c_str());
    }
    QCOMPARE(skills.logs.back(), std::string("True"));
  }

  // Nothing beyond the table's parameters is accepted.
  void sandboxRefusesOtherArguments() {
    for (const SkillSpec& s : skillSpecs()) {
      std::vector<std::string> bad = {std::string(s.name) + "(extra=1)\n"};
      const int params = int(s.takesPart) + int(s.flagName != nullptr);
      std::string tooMany = std::string(s.name) + "(";
      for (int i = 0; i <= params; ++i) tooMany += i ? ", True" : "True";
      bad.push_back(tooMany + ")\n");
      if (!s.takesPart) bad.push_back(std::string(s.name) + "(part='x')\n");
      for (const std::string& code : bad) {
        RecordingSkills skills;
        const PolicyResult r = runner_.run(code, skills, quickLimits());
        QVERIFY2(r.status == PolicyResult::Status::RuntimeError, (code + r.summary()).c_str());
        QVERIFY2(QString::fromStdString(r.summary()).contains("TypeError"), r.summary().c_str());
        QVERIFY(skills.calls.empty());
      }
    }
  }

  // The names the static check lets a policy call are the table's skills and helpers (and
  // a few Python built-ins), no more and no fewer: a helper added to one side only fails here.
  void checkAllowsExactlyTheApi() {
    const std::vector<PolicyIssue> issues = runner_.check("no_such_skill()\n");
    QCOMPARE(issues.size(), std::size_t(1));
    static const QRegularExpression allowed(QStringLiteral("\\(allowed: (.*) and functions defined with def\\)"));
    const QRegularExpressionMatch m = allowed.match(QString::fromStdString(issues.front().message));
    QVERIFY2(m.hasMatch(), issues.front().message.c_str());
    std::set<std::string> listed;
    for (const QString& n : m.captured(1).split(QStringLiteral(", "))) listed.insert(n.toStdString());
    std::set<std::string> api(kPythonBuiltins);
    for (const std::string& n : apiNames()) api.insert(n);
    QCOMPARE(listed, api);
    for (const std::string& n : apiNames()) QVERIFY2(runner_.check(n + "()\n").empty(), n.c_str());
  }

  // The runner has no skills of its own: given a table of one, the others do not exist.
  void runnerTakesItsSkillsFromTheTable() {
    QJsonObject first{{"mode", "check"},
                      {"code", "grasp_part()\npush_part()\n"},
                      {"limits", QJsonObject{{"cpu", 10}, {"memory_mib", 256}}},
                      {"skills", QJsonArray{tableEntry("grasp_part", true, QJsonValue::Null)}}};
    const QJsonArray issues = runnerReply(first).value("issues").toArray();
    QCOMPARE(issues.size(), 1);
    QCOMPARE(issues[0].toObject().value("line").toInt(), 2);
    QVERIFY(issues[0].toObject().value("message").toString().contains("call of 'push_part'"));
  }

  // The table itself is checked: it can never make a special or built-in name callable.
  void runnerRefusesAMalformedTable_data() {
    QTest::addColumn<QJsonValue>("table");
    QTest::newRow("missing") << QJsonValue(QJsonValue::Undefined);
    QTest::newRow("not a list") << QJsonValue(QJsonObject{{"name", "grasp_part"}});
    QTest::newRow("empty") << QJsonValue(QJsonArray{});
    QTest::newRow("dunder name") << QJsonValue(QJsonArray{tableEntry("__import__", false, QJsonValue::Null)});
    QTest::newRow("helper name") << QJsonValue(QJsonArray{tableEntry("range", false, QJsonValue::Null)});
    QTest::newRow("keyword") << QJsonValue(QJsonArray{tableEntry("lambda", false, QJsonValue::Null)});
    QTest::newRow("odd characters") << QJsonValue(QJsonArray{tableEntry("grasp.part", false, QJsonValue::Null)});
    QTest::newRow("repeated") << QJsonValue(
        QJsonArray{tableEntry("push_part", false, QJsonValue::Null), tableEntry("push_part", false, QJsonValue::Null)});
    QTest::newRow("flag named part") << QJsonValue(QJsonArray{tableEntry("move_part", false, "part")});
    QTest::newRow("dunder flag") << QJsonValue(QJsonArray{tableEntry("move_part", false, "__class__")});
    QTest::newRow("part not a flag") << QJsonValue(QJsonArray{QJsonObject{{"name", "grasp_part"}, {"part", 1}}});
  }

  void runnerRefusesAMalformedTable() {
    QFETCH(QJsonValue, table);
    QJsonObject first{{"mode", "run"}, {"code", "log(1)\n"}, {"limits", QJsonObject{{"cpu", 10}}}};
    if (!table.isUndefined()) first.insert("skills", table);
    const QJsonObject reply = runnerReply(first);
    QVERIFY2(reply.value("fatal").toString().contains("malformed skill table"),
             QJsonDocument(reply).toJson().constData());
  }

  // The prompt's SKILLS list names exactly the table's skills and helpers, in its order and
  // with its signatures.
  void promptListsTheTable() {
    const PromptSet prompts = loadPrompts();
    std::istringstream in(prompts.codeGeneration.system);
    std::string line;
    while (std::getline(in, line) && line.rfind("SKILLS.", 0) != 0) {}
    QVERIFY2(in, "the code-generation prompt has no SKILLS section");
    std::vector<std::string> listed;
    while (std::getline(in, line) && !line.empty())
      if (line.rfind("- ", 0) == 0) listed.push_back(line.substr(2, line.find("):") - 1));
    std::vector<std::string> table;
    for (const SkillSpec& s : skillSpecs()) table.push_back(signatureOf(s));
    for (const HelperSpec& h : helperSpecs()) table.push_back(signatureOf(h));
    QCOMPARE(listed, table);
  }
};

QTEST_GUILESS_MAIN(TestSkillApi)
#include "test_skill_api.moc"
