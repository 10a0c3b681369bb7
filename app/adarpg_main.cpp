// adarpg: the headless command-line twin of the console.
#include "app/AffordanceCommand.h"
#include "app/AnnotateCommand.h"
#include "app/BenchCommand.h"
#include "app/EpisodeCommand.h"
#include "app/ObjectCommand.h"
#include "app/PerceiveCommand.h"
#include "app/ReplayCommand.h"
#include "app/RobotServerCommand.h"
#include "app/SimCheckCommand.h"
#include "app/PerceptionEvalCommand.h"
#include "app/OpenMpWaitPolicy.h"
#include "core/common/PrintableText.h"

#include <QCoreApplication>
#include <QGuiApplication>
#include <cstring>
#include <iostream>
#include <memory>

namespace {

const char* kUsage =
    "usage: adarpg <command> [options]\n"
    "commands:\n"
    "  episode --task T --seed S [--variant full|no-prompt|no-affordance] [--reasoner offline|openai] [--grounder "
    "embedded|oracle|http|torchscript]\n"
    "          [--sam-encoder F --sam-decoder F --grounding-dino F --bert-vocab F]\n"
    "          [--llm-base-url URL] [--llm-model M] [--llm-mode live|record|replay] [--llm-store DIR]\n"
    "          [--object FILE] [--policy-file F] [--robot tcp://HOST:PORT|spawn] [--out DIR] [--json]\n"
    "  perceive --frame DIR [--description TEXT | --instruction TEXT --reasoner offline|openai] [--grounder G]\n"
    "           [--variant V] [--out DIR] [--json]\n"
    "  robot-server --task T --seed S [--bind tcp://HOST:PORT] [--control URL] [--heartbeat-timeout S]\n"
    "               [--max-speed V] [--max-force F] [--object FILE] [--json]\n"
    "  policy check FILE [--json]\n"
    "  policy bench [--calls N] [--runs N] [--json]\n"
    "  sim-check --task T --policy oracle|naive --episodes N [--object FILE] [--json]\n"
    "  object check FILE [--seed S] [--json]\n"
    "  object export --task T --seed S --out DIR [--json]\n"
    "  replay DIR [--out DIR2] [--json]\n"
    "  bench --tasks all|T1,T2 --episodes N [--workers K] [--variant V] [--repeats R] [--shard i/n] [--object FILE]\n"
    "        [--objects DIR] [--grounder G] [--timeout S] [--robot spawn|tcp://HOST:PORT] [--out FILE] [--report DIR] "
    "[--json]\n"
    "  bench merge FILE... [--out FILE] [--report DIR] [--json]\n"
    "  perception eval [--tasks all|T1,T2] [--scenes N] [--grounder embedded|oracle|http|torchscript] [--dump DIR] "
    "[--json]\n"
    "  affordance generate --out DIR [--seed S] [--whole-object] [--json]\n"
    "  affordance train [--epochs N] [--out FILE] [--seed S] [--whole-object] [--data DIR] [--json]\n"
    "  affordance eval [--weights FILE] [--baseline-weights FILE] [--scenes N] [--json]\n"
    "  affordance bench [--points N] [--threads N] [--runs N] [--json]\n"
    "  affordance annotate --cloud FILE|--urdf FILE --link L [--box fit|FILE] [--face F|--plane n,d] --category C "
    "[--kind K] --out DIR [--json]\n"
    "  affordance dataset list|check DIR [--category C] [--json]\n"
    "Run 'adarpg <command> --help' for the options of a command, 'adarpg --version' for the version.\n";

} // namespace

static int dispatch(int argc, char** argv) {
  adarpg::cli::ensurePassiveOpenMpWaiting(argc, argv);
  // `bench --report` draws its chart with QPainter, which needs a GUI application; the
  // offscreen platform needs no display.
  // `affordance train` plots its loss curve the same way.
  const bool gui = argc > 1 && (std::strcmp(argv[1], "bench") == 0 || std::strcmp(argv[1], "affordance") == 0);
  if (gui && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  std::unique_ptr<QCoreApplication> app(gui ? new QGuiApplication(argc, argv) : new QCoreApplication(argc, argv));
  QCoreApplication::setApplicationName("adarpg");
  QStringList args = QCoreApplication::arguments();
  if (args.size() < 2) {
    std::cerr << kUsage;
    return 2;
  }
  const QString command = args.takeAt(1);
  if (command == "episode") return adarpg::cli::runEpisode(args);
  if (command == "perceive") return adarpg::cli::runPerceive(args);
  if (command == "robot-server") return adarpg::cli::runRobotServer(args);
  if (command == "sim-check") return adarpg::cli::runSimCheck(args);
  if (command == "replay") return adarpg::cli::runReplay(args);
  if (command == "bench") return adarpg::cli::runBench(args);
  if (command == "perception" && args.size() >= 2 && args.at(1) == "eval") {
    args.removeAt(1);
    return adarpg::cli::runPerceptionEval(args);
  }
  if (command == "affordance" && args.size() >= 2) {
    const QString sub = args.takeAt(1);
    if (sub == "generate") return adarpg::cli::runAffordanceGenerate(args);
    if (sub == "train") return adarpg::cli::runAffordanceTrain(args);
    if (sub == "eval") return adarpg::cli::runAffordanceEval(args);
    if (sub == "bench") return adarpg::cli::runAffordanceBench(args);
    if (sub == "annotate") return adarpg::cli::runAffordanceAnnotate(args);
    if (sub == "dataset") return adarpg::cli::runAffordanceDataset(args);
    std::cerr << "adarpg: unknown affordance command '" << sub.toStdString()
              << "' (generate, train, eval, bench, annotate, dataset)\n";
    return 2;
  }
  if (command == "object" && args.size() >= 2) {
    const QString sub = args.takeAt(1);
    if (sub == "check") return adarpg::cli::runObjectCheck(args);
    if (sub == "export") return adarpg::cli::runObjectExport(args);
    std::cerr << "adarpg: unknown object command '" << sub.toStdString() << "' (check, export)\n";
    return 2;
  }
  if (command == "policy" && args.size() >= 2 && args.at(1) == "check") {
    args.removeAt(1);
    return adarpg::cli::runPolicyCheck(args);
  }
  if (command == "policy" && args.size() >= 2 && args.at(1) == "bench") {
    args.removeAt(1);
    return adarpg::cli::runPolicyBench(args);
  }
  if (command == "--version") {
    // ADARPG_VERSION is CMake's project version (app/CMakeLists.txt).
    std::cout << "adarpg " << ADARPG_VERSION << "\n";
    return 0;
  }
  if (command == "--help" || command == "help") {
    std::cout << kUsage;
    return 0;
  }
  std::cerr << "adarpg: unknown command '" << command.toStdString() << "'\n" << kUsage;
  return 2;
}

// Whatever a command lets escape is reported and ends the process with the could-not-run
// status, never an abort (which a bench counts as a crashed worker).
int main(int argc, char** argv) {
  try {
    return dispatch(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "adarpg: internal error: " << adarpg::printable(e.what()) << "\n";
    return 3;
  }
}
