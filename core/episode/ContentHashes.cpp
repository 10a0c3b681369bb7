#include "core/episode/ContentHashes.h"

#include <QCryptographicHash>
#include <QDirIterator>
#include <QFile>
#include <QStringList>

namespace adarpg {

std::string resourceTreeHash(const std::string& root, int* files) {
  QStringList paths;
  QDirIterator it(QString::fromStdString(root), QDir::Files, QDirIterator::Subdirectories);
  while (it.hasNext()) paths << it.next();
  paths.sort(); // the iteration order is not specified; the hash must not depend on it
  if (files) *files = int(paths.size());
  if (paths.isEmpty()) return {};
  QCryptographicHash h(QCryptographicHash::Sha256);
  for (const QString& p : paths) {
    h.addData(p.toUtf8());
    QFile f(p);
    if (f.open(QIODevice::ReadOnly)) h.addData(f.readAll());
  }
  return h.result().toHex().toStdString();
}

void addContentHashes(std::map<std::string, std::string>& b) {
  b["prompts_sha256"] = resourceTreeHash(":/prompts");
  b["policies_sha256"] = resourceTreeHash(":/policies");     // the offline reasoner's code
  const std::string weights = resourceTreeHash(":/weights"); // the affordance models
  b["weights_sha256"] = weights.empty() ? "none (no weights embedded in this build)" : weights;
}

} // namespace adarpg
