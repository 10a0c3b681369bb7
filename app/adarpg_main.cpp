// adarpg: the headless command-line twin of the console.
#include "EpisodeCommand.h"
#include "SimCheckCommand.h"

#include <QCoreApplication>
#include <iostream>

namespace {

const char* kUsage =
    "usage: adarpg <command> [options]\n"
    "commands:\n"
    "  episode --task T --seed S [--variant no-affordance] [--reasoner offline|openai] [--grounder oracle]\n"
    "          [--llm-base-url URL] [--llm-model M] [--llm-mode live|record|replay] [--llm-store DIR]\n"
    "          [--policy-file F] [--out DIR] [--json]\n"
    "  policy check FILE [--json]\n"
    "  policy bench [--calls N] [--runs N] [--json]\n"
    "  sim-check --task T --policy oracle|naive --episodes N [--json]\n"
    "Run 'adarpg <command> --help' for the options of a command.\n";

} // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QCoreApplication::setApplicationName("adarpg");
  QStringList args = QCoreApplication::arguments();
  if (args.size() < 2) {
    std::cerr << kUsage;
    return 2;
  }
  const QString command = args.takeAt(1);
  if (command == "episode") return adarpg::cli::runEpisode(args);
  if (command == "sim-check") return adarpg::cli::runSimCheck(args);
  if (command == "policy" && args.size() >= 2 && args.at(1) == "check") {
    args.removeAt(1);
    return adarpg::cli::runPolicyCheck(args);
  }
  if (command == "policy" && args.size() >= 2 && args.at(1) == "bench") {
    args.removeAt(1);
    return adarpg::cli::runPolicyBench(args);
  }
  if (command == "--help" || command == "help") {
    std::cout << kUsage;
    return 0;
  }
  std::cerr << "adarpg: unknown command '" << command.toStdString() << "'\n" << kUsage;
  return 2;
}
