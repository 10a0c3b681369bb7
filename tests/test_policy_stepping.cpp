// Step mode: with a StepGate on the runner every skill call waits for the operator, who sees
// the call and its line, lets it go, or cancels the policy; waiting is not policy time.
#include "core/policy/PolicyRunner.h"
#include "core/policy/StepGate.h"

#include <QElapsedTimer>
#include <QtTest>

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

using namespace adarpg;

namespace {

class Skills : public SkillHandler {
public:
  std::atomic<int> calls{0};
  bool invoke(const SkillCall&) override {
    ++calls;
    return true;
  }
  void log(const std::string&, int) override {}
};

// Polls until `done` holds or about five seconds pass.
template <typename F>
bool eventually(F done) {
  for (int i = 0; i < 500; ++i) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return done();
}

const std::string kCode = "grasp_part('the cap')\n\nrotate_part(clockwise=False)\npull_part()\n";

} // namespace

class TestPolicyStepping : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void eachCallWaitsForAStep() {
    auto gate = std::make_shared<StepGate>();
    gate->setStepping(true);
    std::mutex mutex;
    std::vector<int> waitedAt;
    gate->setWaitingObserver([&](const SkillCall& c) {
      const std::lock_guard<std::mutex> lock(mutex);
      waitedAt.push_back(c.line);
    });
    PolicyRunner runner;
    runner.setStepGate(gate);
    Skills skills;
    PolicyLimits limits;
    limits.wallSeconds = 1; // waiting for the operator must not count against it
    PolicyResult result;
    std::thread run([&] { result = runner.run(kCode, skills, limits); });

    QVERIFY(eventually([&] { return gate->waiting().has_value(); }));
    QCOMPARE(gate->waiting()->name, std::string("grasp_part"));
    QCOMPARE(gate->waiting()->line, 1);
    std::this_thread::sleep_for(std::chrono::milliseconds(1300)); // the operator is slow
    QCOMPARE(skills.calls.load(), 0);
    gate->step();
    QVERIFY(eventually([&] { return skills.calls == 1 && gate->waiting() && gate->waiting()->line == 3; }));
    QCOMPARE(gate->waiting()->name, std::string("rotate_part"));
    gate->setStepping(false); // run the rest freely
    run.join();
    QVERIFY2(result.ok(), result.summary().c_str());
    QCOMPARE(skills.calls.load(), 3);
    const std::lock_guard<std::mutex> lock(mutex);
    QCOMPARE(waitedAt, (std::vector<int>{1, 3}));
  }

  void cancelWhileWaiting() {
    auto gate = std::make_shared<StepGate>();
    gate->setStepping(true);
    gate->step(); // one step granted ahead: the first call goes at once
    PolicyRunner runner;
    runner.setStepGate(gate);
    Skills skills;
    PolicyResult result;
    std::thread run([&] { result = runner.run(kCode, skills, PolicyLimits{}); });
    QVERIFY(eventually([&] { return gate->waiting().has_value(); }));
    QCOMPARE(gate->waiting()->line, 3);
    gate->cancel();
    run.join();
    QCOMPARE(result.status, PolicyResult::Status::Cancelled);
    QCOMPARE(skills.calls.load(), 1);
    QVERIFY2(QString::fromStdString(result.summary()).contains("line 3"), result.summary().c_str());
    QVERIFY(!gate->waiting());
    // Refused until reset.
    Skills again;
    QCOMPARE(runner.run(kCode, again, PolicyLimits{}).status, PolicyResult::Status::Cancelled);
    gate->reset();
    gate->setStepping(false);
    QVERIFY(runner.run(kCode, again, PolicyLimits{}).ok());
  }
};

QTEST_GUILESS_MAIN(TestPolicyStepping)
#include "test_policy_stepping.moc"
