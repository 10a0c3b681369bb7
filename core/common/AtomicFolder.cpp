#include "common/AtomicFolder.h"
#include "common/Error.h"

#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

namespace adarpg {

void replaceFolder(const std::string& dirPath, const std::string& marker, const std::string& stage,
                   const std::function<void(const QDir&)>& write) {
  const QFileInfo target(QDir::cleanPath(QString::fromStdString(dirPath)));
  const QDir existing(target.filePath());
  if (existing.exists()) {
    const bool empty = existing.entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden).isEmpty();
    if (!empty && !existing.exists(QString::fromStdString(marker)))
      throw Error(stage, "will not replace " + existing.path().toStdString() + ": it is not empty and holds no " +
                             marker);
  }
  const QString parent = target.absolutePath();
  if (!QDir().mkpath(parent)) throw Error(stage, "cannot create folder " + parent.toStdString());
  QTemporaryDir tmp(parent + "/." + target.fileName() + ".tmp-XXXXXX");
  if (!tmp.isValid()) throw Error(stage, "cannot create a temporary folder in " + parent.toStdString());
  write(QDir(tmp.path()));
  QFile::setPermissions(tmp.path(), QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner |
                                        QFileDevice::ReadGroup | QFileDevice::ExeGroup | QFileDevice::ReadOther |
                                        QFileDevice::ExeOther);
  const QString final = target.absoluteFilePath();
  QString old;
  if (QFileInfo::exists(final)) { // move the old folder aside first
    old = tmp.path() + ".old";
    if (!QDir().rename(final, old)) throw Error(stage, "cannot move the old folder " + final.toStdString() + " aside");
  }
  if (!QDir().rename(tmp.path(), final)) {
    if (!old.isEmpty()) QDir().rename(old, final);
    throw Error(stage, "cannot rename the new folder to " + final.toStdString());
  }
  tmp.setAutoRemove(false);
  if (!old.isEmpty()) QDir(old).removeRecursively();
}

} // namespace adarpg
