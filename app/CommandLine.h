#pragma once
/// What every `adarpg` command does with its arguments before its own work.
#include <QCommandLineParser>
#include <QStringList>

#include <iostream>
#include <optional>

namespace adarpg::cli {

/// A usage error: the message on stderr, exit status 2.
inline int usageError(const QString& message) {
  std::cerr << "adarpg: " << message.toStdString() << "\n";
  return 2;
}

/// Parses `args` with `p` (which gets --help). Returns the exit status when the command is
/// already done (a usage error, or help printed), nothing when it should go on.
inline std::optional<int> parseCommand(QCommandLineParser& p, const QStringList& args) {
  p.addHelpOption();
  if (!p.parse(args)) return usageError(p.errorText());
  if (p.isSet("help")) {
    std::cout << p.helpText().toStdString();
    return 0;
  }
  return std::nullopt;
}

} // namespace adarpg::cli
