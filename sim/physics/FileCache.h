#pragma once
/// Files read once per process (a benchmark builds the same object for every seed): a file is
/// read again when its modification time or size changed.
#include <QFileInfo>

#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace adarpg::sim {

template <class T>
class FileCache {
public:
  /// What `read()` gave for `path` (and `extra`, what else the result depends on) before, or
  /// its result now. An exception from `read` leaves nothing behind.
  template <class Read>
  std::shared_ptr<const T> get(const std::string& path, const std::string& extra, Read read) {
    const QFileInfo info(QString::fromStdString(path));
    const std::string key = info.absoluteFilePath().toStdString() + "|" +
                            std::to_string(info.lastModified().toMSecsSinceEpoch()) + "|" +
                            std::to_string(info.size()) + "|" + extra;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = cache_.find(key);
      if (it != cache_.end()) return it->second;
    }
    std::shared_ptr<const T> value = read();
    std::lock_guard<std::mutex> lock(mutex_);
    cache_[key] = value;
    return value;
  }

private:
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const T>> cache_;
};

} // namespace adarpg::sim
