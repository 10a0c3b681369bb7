#include "core/common/AtomicFolder.h"
#include "core/common/Error.h"
#include "core/common/StaleFolders.h"

#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

namespace adarpg {

void replaceFolder(const std::string& dirPath, const QStringList& ownNames, const std::string& stage,
                   const std::function<void(const QDir&)>& write) {
  const QFileInfo target(QDir::cleanPath(QString::fromStdString(dirPath)));
  if (target.exists() && !target.isDir())
    throw Error(stage, "will not replace " + target.filePath().toStdString() + ": it is a file, not a folder");
  const QDir existing(target.filePath());
  if (existing.exists()) {
    const QStringList entries = existing.entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden |
                                                   QDir::System);
    if (!entries.isEmpty() && !existing.exists(ownNames.front()))
      throw Error(stage, "will not replace " + existing.path().toStdString() + ": it is not empty and holds no " +
                             ownNames.front().toStdString());
    for (const QString& e : entries)
      if (!QDir::match(ownNames, e))
        throw Error(stage, "will not replace " + existing.path().toStdString() + ": it holds '" + e.toStdString() +
                               "', which this folder's writer does not write (move it, or write elsewhere)");
  }
  const QString parent = target.absolutePath();
  if (!QDir().mkpath(parent)) throw Error(stage, "cannot create folder " + parent.toStdString());
  // A writer killed mid-write leaves its temporary folder; the next writer of the same folder
  // removes those whose process is gone.
  const QString tmpName = "." + target.fileName() + ".tmp-";
  removeStaleFolders(parent, tmpName);
  QTemporaryDir tmp(ownedPrefix(parent + "/" + tmpName) + "XXXXXX");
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
