// The offline reasoner answers every task's instruction with a description and an adaptive
// policy that passes the sandbox check, is labelled "offline", and opens a small stand-in
// of the task's hidden mechanism whatever its random parameters (learned from feedback).
#include "core/episode/BackendFactory.h"
#include "core/policy/PolicyRunner.h"
#include "core/reasoning/OfflineReasoner.h"
#include "core/common/Error.h"

#include <QtTest>

#include <cmath>
#include <functional>
#include <memory>
#include <random>

using namespace adarpg;

namespace {

bool mentions(const std::string& part, const char* word) { return part.find(word) != std::string::npos; }

/// The hand's state shared by the stand-ins: what is held or touched.
class Mechanism : public SkillHandler {
public:
  bool invoke(const SkillCall& c) override {
    ++calls;
    if (c.name == "grasp_part") {
      touched.clear();
      held = c.part.empty() ? defaultPart : c.part;
      if (missFirstGrasp && grasps++ == 0) held.clear();
      return !held.empty();
    }
    if (c.name == "touch_part") {
      held.clear();
      touched = c.part.empty() ? defaultPart : c.part;
      return true;
    }
    if (c.name == "release_part") {
      held.clear();
      touched.clear();
      return true;
    }
    return act(c);
  }
  void log(const std::string& m, int) override { lines += m + "\n"; }
  virtual bool act(const SkillCall& c) = 0;
  virtual bool done() const = 0;

  std::string defaultPart = "part", held, touched, lines;
  bool missFirstGrasp = false;
  int grasps = 0, calls = 0;
};

/// A joint that must turn (one way, `unlock` of `range` steps) before another one slides,
/// along one of the three translations.
class TurnThenSlide : public Mechanism {
public:
  enum Way { Pull, MovePositive, MoveNegative };
  bool clockwise = true;
  int unlock = 3, range = 4, turned = 0, slid = 0;
  Way way = Pull;

  bool act(const SkillCall& c) override {
    if (held.empty()) return false;
    if (c.name == "rotate_part") {
      if (c.flag != clockwise || turned >= range) return false;
      ++turned;
      return true;
    }
    const bool matches = (c.name == "pull_part" && way == Pull) ||
                         (c.name == "move_part" && c.flag && way == MovePositive) ||
                         (c.name == "move_part" && !c.flag && way == MoveNegative);
    if (!matches || turned < unlock) return false;
    ++slid;
    return true;
  }
  bool done() const override { return slid >= 2; }
};

class Lamp : public Mechanism {
public:
  enum Kind { Press, Clockwise, CounterClockwise };
  Kind kind = Press;
  bool on = false;
  bool act(const SkillCall& c) override {
    if (c.name == "push_part" && !touched.empty() && kind == Press) return on = true;
    if (c.name == "rotate_part" && !held.empty() && kind != Press && c.flag == (kind == Clockwise)) return on = true;
    return false;
  }
  bool done() const override { return on; }
};

class Microwave : public Mechanism {
public:
  bool locked = true;
  int opened = 0;
  bool act(const SkillCall& c) override {
    if (c.name == "push_part" && mentions(touched, "button")) {
      locked = false;
      return true;
    }
    if ((c.name == "pull_part" || (c.name == "move_part" && !c.flag)) && mentions(held, "handle") && !locked) {
      ++opened;
      return true;
    }
    return false;
  }
  bool done() const override { return opened >= 2; }
};

/// Locked: the knob must turn 85% of its range. Unlocked: turning it past 15% locks it.
class Safe : public Mechanism {
public:
  bool initiallyLocked = true, clockwise = true;
  int range = 5, turned = 0, opened = 0;
  bool locked() const { return initiallyLocked ? turned < std::ceil(0.85 * range) : turned > 0.15 * range; }
  bool act(const SkillCall& c) override {
    if (c.name == "rotate_part" && mentions(held, "knob")) {
      if (c.flag != clockwise || turned >= range) return false;
      ++turned;
      return true;
    }
    if (c.name == "pull_part" && mentions(held, "handle") && !locked()) {
      ++opened;
      return true;
    }
    return false;
  }
  bool done() const override { return opened >= 2; }
};

std::unique_ptr<Mechanism> standIn(const std::string& task, std::mt19937& rng) {
  const auto coin = [&] { return std::uniform_int_distribution<int>(0, 1)(rng) == 1; };
  const auto between = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  if (task == "lamp") {
    auto m = std::make_unique<Lamp>();
    m->kind = static_cast<Lamp::Kind>(between(0, 2));
    return m;
  }
  if (task == "microwave") {
    auto m = std::make_unique<Microwave>();
    m->locked = coin();
    return m;
  }
  if (task == "safe") {
    auto m = std::make_unique<Safe>();
    m->initiallyLocked = coin();
    m->clockwise = coin();
    m->range = between(3, 6);
    return m;
  }
  auto m = std::make_unique<TurnThenSlide>();
  m->missFirstGrasp = coin();
  if (task == "bottle" || task == "pen" || task == "pressure_cooker" || task == "coffee_machine") {
    // A thread: random range, lift unlocks at 85% of it. Cooker and coffee machine turn one fixed way.
    m->range = between(2, 5);
    m->unlock = static_cast<int>(std::ceil(0.85 * m->range));
    m->clockwise = task == "pressure_cooker" || task == "coffee_machine" ? false : coin();
    m->way = task == "coffee_machine" ? (coin() ? TurnThenSlide::Pull : TurnThenSlide::MoveNegative)
                                      : TurnThenSlide::Pull;
  } else { // window, door: a handle turns either way and frees a sash or a door
    m->range = between(1, 3);
    m->unlock = m->range;
    m->clockwise = coin();
    m->way = static_cast<TurnThenSlide::Way>(between(0, 2));
  }
  return m;
}

int sentences(const std::string& text) {
  int n = 0;
  for (std::size_t i = 0; i < text.size(); ++i)
    if ((text[i] == '.' || text[i] == '!' || text[i] == '?') && (i + 1 == text.size() || text[i + 1] == ' ')) ++n;
  return n;
}

std::string instructionFor(const std::string& task) {
  std::string noun = task;
  for (char& c : noun)
    if (c == '_') c = ' ';
  return "open the " + noun;
}

} // namespace

class TestOfflineReasoner : public QObject {
  Q_OBJECT
  PolicyRunner runner_;

private Q_SLOTS:
  void instructionsFindTheirTask_data() {
    QTest::addColumn<QString>("instruction");
    QTest::addColumn<QString>("task");
    QTest::newRow("bottle, not pen in 'open'") << "open the bottle"
                                               << "bottle";
    QTest::newRow("pen") << "open the pen"
                         << "pen";
    QTest::newRow("pressure cooker") << "open the pressure cooker"
                                     << "pressure_cooker";
    QTest::newRow("pressure_cooker") << "open the pressure_cooker"
                                     << "pressure_cooker";
    QTest::newRow("coffee machine") << "Open the Coffee Machine."
                                    << "coffee_machine";
    QTest::newRow("window") << "open the window"
                            << "window";
    QTest::newRow("door") << "open the door"
                          << "door";
    QTest::newRow("lamp") << "turn on the lamp"
                          << "lamp";
    QTest::newRow("microwave door") << "open the microwave door"
                                    << "microwave";
    QTest::newRow("safe") << "open the safe"
                          << "safe";
    QTest::newRow("unknown") << "open the toaster"
                             << "";
    QTest::newRow("no whole word") << "open the penguin"
                                   << "";
  }
  void instructionsFindTheirTask() {
    QFETCH(QString, instruction);
    QFETCH(QString, task);
    QCOMPARE(QString::fromStdString(OfflineReasoner::taskOf(instruction.toStdString())), task);
  }

  void everyTaskAnswersWithCheckedCode() {
    OfflineReasoner r;
    QCOMPARE(r.name(), std::string("offline"));
    QCOMPARE(int(OfflineReasoner::tasks().size()), 9);
    for (const std::string& task : OfflineReasoner::tasks()) {
      const std::string instruction = instructionFor(task);
      const PartDescription d = r.describePart(Frame{}, instruction);
      QVERIFY2(!d.text.empty() && !d.partName.empty(), task.c_str());
      QVERIFY2(sentences(d.text) >= 1 && sentences(d.text) <= 3, (task + ": " + d.text).c_str());
      QVERIFY2(d.text.find("robot arm") != std::string::npos, task.c_str()); // the arm is named to be set aside
      const PolicyCode code = r.writePolicy(instruction, d);
      int lines = 0;
      for (char c : code.code) lines += c == '\n';
      QVERIFY2(lines > 10 && lines <= 70, task.c_str());
      const auto issues = runner_.check(code.code);
      for (const auto& i : issues) qWarning("%s line %d: %s", task.c_str(), i.line, i.message.c_str());
      QVERIFY2(issues.empty(), task.c_str());
    }
    QVERIFY_THROWS_EXCEPTION(Error, r.describePart(Frame{}, "open the toaster"));
    QVERIFY_THROWS_EXCEPTION(Error, r.writePolicy("open the toaster", {}));
  }

  void backendsAreLabelledOffline() {
    const Backends b = makeBackends({});
    QCOMPARE(b.reasoner->name(), std::string("offline"));
  }

  void policiesOpenTheirStandIns_data() {
    QTest::addColumn<QString>("task");
    for (const std::string& t : OfflineReasoner::tasks()) QTest::newRow(t.c_str()) << QString::fromStdString(t);
  }
  void policiesOpenTheirStandIns() {
    QFETCH(QString, task);
    OfflineReasoner r;
    const std::string instruction = instructionFor(task.toStdString());
    const std::string code = r.writePolicy(instruction, r.describePart(Frame{}, instruction)).code;
    std::mt19937 rng(42);
    int opened = 0, worst = 0;
    const int trials = 12;
    for (int seed = 0; seed < trials; ++seed) {
      auto m = standIn(task.toStdString(), rng);
      PolicyLimits l;
      l.seed = static_cast<std::uint64_t>(seed);
      l.wallSeconds = 60;
      const PolicyResult res = runner_.run(code, *m, l);
      QVERIFY2(res.ok(), res.summary().c_str());
      worst = std::max(worst, res.skillCalls);
      if (m->done())
        ++opened;
      else
        qWarning("%s, trial %d did not open:\n%s", qPrintable(task), seed, m->lines.c_str());
    }
    qInfo("%s: %d/%d stand-ins opened, at most %d skill calls", qPrintable(task), opened, trials, worst);
    QCOMPARE(opened, trials);
    QVERIFY(worst <= 80);
  }
};

QTEST_GUILESS_MAIN(TestOfflineReasoner)
#include "test_offline_reasoner.moc"
