#include "core/common/StaleFolders.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <cerrno>
#include <csignal>
#include <sys/stat.h>
#include <unistd.h>

namespace adarpg {

QString ownedPrefix(const QString& prefix) {
  return prefix + QString::number(QCoreApplication::applicationPid()) + QLatin1Char('-');
}

int removeStaleFolders(const QString& dir, const QString& namePrefix) {
  int removed = 0;
  const QDir d(dir);
  const QStringList names = d.entryList({namePrefix + QStringLiteral("*")},
                                        QDir::Dirs | QDir::NoDotAndDotDot | QDir::Hidden);
  for (const QString& name : names) {
    const QString rest = name.mid(namePrefix.size());
    const qsizetype dash = rest.indexOf(QLatin1Char('-'));
    bool ok = false;
    const qint64 pid = dash > 0 ? rest.left(dash).toLongLong(&ok) : 0;
    if (!ok || pid <= 0 || pid == QCoreApplication::applicationPid()) continue;
    // kill(pid, 0) fails with ESRCH only when no such process exists (EPERM: it runs, as another user).
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    const QString path = d.filePath(name);
    struct stat st {};
    if (::lstat(QFile::encodeName(path).constData(), &st) != 0 || !S_ISDIR(st.st_mode) || st.st_uid != ::getuid())
      continue;
    if (QDir(path).removeRecursively()) ++removed;
  }
  return removed;
}

} // namespace adarpg
