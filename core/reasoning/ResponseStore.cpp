#include "core/reasoning/ResponseStore.h"
#include "core/common/FileRead.h"
#include "core/common/JsonRead.h"
#include "core/reasoning/LlmError.h"

#include <QCryptographicHash>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QSaveFile>

#include <nlohmann/json.hpp>

namespace adarpg {
namespace {

using json = nlohmann::json;

constexpr const char* kFormat = "adarpg-llm-reply/1";

std::string sha256(const std::string& bytes) {
  return QCryptographicHash::hash(QByteArray::fromRawData(bytes.data(), static_cast<qsizetype>(bytes.size())),
                                  QCryptographicHash::Sha256)
      .toHex()
      .toStdString();
}

// Images are the bulk of a request and say nothing to a reader: keep their size and hash.
void summariseImages(json& j) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (it.key() == "url" && it->is_string()) {
        const std::string url = it->get<std::string>();
        const auto comma = url.find(',');
        if (url.rfind("data:", 0) == 0 && comma != std::string::npos) {
          const std::string payload = url.substr(comma + 1);
          *it = url.substr(0, comma) + ",<" + std::to_string(payload.size()) + " base64 characters, sha256 " +
                sha256(payload) + ">";
        }
      } else {
        summariseImages(*it);
      }
    }
  } else if (j.is_array()) {
    for (json& item : j) summariseImages(item);
  }
}

} // namespace

const char* toString(LlmMode m) {
  switch (m) {
  case LlmMode::Live: return "live";
  case LlmMode::Record: return "record";
  case LlmMode::Replay: return "replay";
  }
  return "?";
}

LlmMode parseLlmMode(const std::string& name) {
  if (name == "live") return LlmMode::Live;
  if (name == "record") return LlmMode::Record;
  if (name == "replay") return LlmMode::Replay;
  throw Error("config", "unknown language-model mode '" + name + "' (live, record, replay)");
}

ResponseStore::ResponseStore(std::string dir) : dir_(std::move(dir)) {}

std::string ResponseStore::keyOf(const std::string& requestBody) { return sha256(requestBody); }

std::string ResponseStore::pathOf(const std::string& key) const {
  return QDir(QString::fromStdString(dir_)).filePath(QString::fromStdString(key) + ".json").toStdString();
}

std::optional<std::string> ResponseStore::load(const std::string& key, const std::string& stage) const {
  const QString path = QString::fromStdString(pathOf(key));
  if (!pathExists(path.toStdString())) return std::nullopt;
  std::string text;
  try {
    text = readRegularFile(path.toStdString(), kMaxJsonFileBytes, "a stored reply", stage);
  } catch (const Error& e) {
    throw LlmError(stage, LlmFailure::Store, e.what());
  }
  const json j = parseJsonOrDiscarded(text);
  if (j.is_discarded() || !j.is_object() || j.value("format", "") != kFormat || !j.contains("reply") ||
      j.value("key", "") != key)
    throw LlmError(stage, LlmFailure::Store, path.toStdString() + " is not a stored reply for this request");
  const json& reply = j["reply"];
  return reply.is_string() ? reply.get<std::string>() : reply.dump();
}

void ResponseStore::save(const std::string& key, const std::string& requestBody, const std::string& replyBody,
                         const std::string& stage) const {
  const QString dir = QString::fromStdString(dir_);
  if (!QDir().mkpath(dir)) throw LlmError(stage, LlmFailure::Store, "cannot create the response store folder " + dir_);
  json request = parseJsonOrDiscarded(requestBody);
  if (request.is_discarded()) request = "<not JSON>";
  summariseImages(request);
  json reply = parseJsonOrDiscarded(replyBody);
  json record = {{"format", kFormat},
                 {"key", key},
                 {"recorded_at", QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString()},
                 {"request", request},
                 {"reply", reply.is_discarded() ? json(replyBody) : reply}};
  const std::string text = record.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
  const QString path = QString::fromStdString(pathOf(key));
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) ||
      f.write(text.data(), static_cast<qint64>(text.size())) != static_cast<qint64>(text.size()) || !f.commit())
    throw LlmError(stage, LlmFailure::Store,
                   "cannot write " + path.toStdString() + ": " + f.errorString().toStdString());
}

} // namespace adarpg
