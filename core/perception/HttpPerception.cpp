#include "core/perception/HttpPerception.h"
#include "core/common/JsonRead.h"
#include "core/common/Error.h"
#include "core/geometry/FramePng.h"
#include "core/reasoning/HttpTransport.h"

#include <QBuffer>
#include <QByteArray>
#include <QImage>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string_view>

namespace adarpg {
namespace {

using nlohmann::json;

std::size_t frameKey(const Frame& f) {
  return std::hash<std::string_view>()(std::string_view(reinterpret_cast<const char*>(f.rgb.data()), f.rgb.size())) ^
         (std::size_t(f.width) << 20) ^ std::size_t(f.height);
}

std::string pngBase64(const Frame& f) {
  return QByteArray::fromStdString(framePng(f, "ground")).toBase64().toStdString();
}

[[noreturn]] void malformed(const std::string& what) {
  throw Error("ground", "the segmentation server's reply is malformed: " + what);
}

Mask decodeMask(const json& v, std::size_t i, const Frame& f) {
  const std::string field = "masks[" + std::to_string(i) + "]";
  if (!v.is_string()) malformed(field + " is not a base64 string");
  // A PNG mask of the frame's size is far smaller than 8 bytes a pixel (16-bit RGBA): a string
  // beyond that is refused before it is decoded.
  const std::size_t most = (std::size_t(f.width) * f.height * 8 + (1u << 20)) / 3 * 4 + 4;
  if (v.get_ref<const std::string&>().size() > most)
    malformed(field + " is " + std::to_string(v.get_ref<const std::string&>().size()) +
              " characters, more than a mask of " + std::to_string(f.width) + "x" + std::to_string(f.height) +
              " can be");
  const auto raw = QByteArray::fromBase64Encoding(QByteArray::fromStdString(v.get<std::string>()));
  if (!raw) malformed(field + " is not valid base64");
  QImage img;
  if (const std::string why = decodePng(*raw, &img, f.width, f.height); !why.empty()) malformed(field + " " + why);
  img = img.convertToFormat(QImage::Format_Grayscale8);
  Mask m;
  m.width = f.width, m.height = f.height;
  m.data.assign(std::size_t(f.width) * f.height, 0);
  for (int v2 = 0; v2 < f.height; ++v2) {
    const uchar* row = img.constScanLine(v2);
    for (int u = 0; u < f.width; ++u) m.data[std::size_t(v2) * f.width + u] = row[u] > 127 ? 1 : 0;
  }
  return m;
}

std::vector<GroundedMask> parseReply(const std::string& body, const Frame& f) {
  json r;
  try {
    r = parseJson(body);
  } catch (const json::exception& e) {
    malformed(std::string("not JSON (") + e.what() + ")");
  }
  if (!r.is_object()) malformed("not a JSON object");
  if (!r.contains("success") || !r["success"].is_boolean()) malformed("'success' is missing or not a boolean");
  if (!r["success"].get<bool>()) {
    std::string why = "no reason given";
    for (const char* k : {"error", "message", "detail"})
      if (r.contains(k) && r[k].is_string()) {
        why = r[k].get<std::string>();
        break;
      }
    throw Error("ground", "the segmentation server could not segment the image: " + why);
  }
  for (const char* k : {"bboxes", "masks", "phrases", "scores"})
    if (!r.contains(k) || !r[k].is_array()) malformed(std::string("'") + k + "' is missing or not a list");
  const std::size_t n = r["bboxes"].size();
  if (r["masks"].size() != n || r["phrases"].size() != n || r["scores"].size() != n)
    malformed("bboxes, masks, phrases and scores differ in length (" + std::to_string(n) + ", " +
              std::to_string(r["masks"].size()) + ", " + std::to_string(r["phrases"].size()) + ", " +
              std::to_string(r["scores"].size()) + ")");
  std::vector<GroundedMask> out;
  for (std::size_t i = 0; i < n; ++i) {
    const json& b = r["bboxes"][i];
    const std::string field = "bboxes[" + std::to_string(i) + "]";
    if (!b.is_array() || b.size() != 4 || !std::all_of(b.begin(), b.end(), [](const json& x) { return x.is_number(); }))
      malformed(field + " is not four numbers [x0, y0, x1, y1]");
    GroundedMask g;
    g.box.x0 = b[0].get<double>(), g.box.y0 = b[1].get<double>(), g.box.x1 = b[2].get<double>(),
    g.box.y1 = b[3].get<double>();
    if (!(g.box.x1 > g.box.x0 && g.box.y1 > g.box.y0) || g.box.x1 <= 0 || g.box.y1 <= 0 || g.box.x0 >= f.width ||
        g.box.y0 >= f.height)
      malformed(field + " is empty or outside the image");
    if (!r["scores"][i].is_number()) malformed("scores[" + std::to_string(i) + "] is not a number");
    if (!r["phrases"][i].is_string()) malformed("phrases[" + std::to_string(i) + "] is not a string");
    g.box.score = r["scores"][i].get<double>();
    g.box.phrase = r["phrases"][i].get<std::string>();
    g.mask = decodeMask(r["masks"][i], i, f);
    g.mask.score = g.box.score;
    out.push_back(std::move(g));
  }
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.box.score > b.box.score; });
  return out;
}

std::string serverMessage(const std::string& body) {
  try {
    const json r = parseJson(body);
    for (const char* k : {"error", "message", "detail"})
      if (r.contains(k) && r[k].is_string()) return r[k].get<std::string>();
  } catch (const json::exception&) {}
  return body.substr(0, 200);
}

double boxIou(const Box& a, const Box& b) {
  Box i;
  i.x0 = std::max(a.x0, b.x0), i.y0 = std::max(a.y0, b.y0), i.x1 = std::min(a.x1, b.x1), i.y1 = std::min(a.y1, b.y1);
  const double inter = i.area(), uni = a.area() + b.area() - inter;
  return uni > 0 ? inter / uni : 0.0;
}

} // namespace

GroundedSamClient::GroundedSamClient(HttpPerceptionConfig config, std::shared_ptr<HttpTransport> transport)
    : config_(std::move(config)), transport_(std::move(transport)) {
  if (config_.url.empty()) throw Error("config", "the segmentation server needs a URL (--grounder-url)");
  if (config_.url.rfind("http://", 0) != 0 && config_.url.rfind("https://", 0) != 0)
    throw Error("config", "the segmentation server URL must start with http:// or https://: " + config_.url);
  if (!(config_.timeoutS > 0) || config_.maxRetries < 0)
    throw Error("config", "the segmentation server timeout must be positive and retries >= 0");
  while (!config_.url.empty() && config_.url.back() == '/') config_.url.pop_back();
  if (!transport_) transport_ = makeCurlTransport();
}

std::vector<GroundedMask> GroundedSamClient::detect(const Frame& frame, const std::string& text) {
  const json body = {{"image", pngBase64(frame)},
                     {"text_prompt", text},
                     {"box_threshold", config_.boxThreshold},
                     {"text_threshold", config_.textThreshold}};
  HttpRequest req;
  req.url = config_.url + "/segment";
  req.headers = {{"Content-Type", "application/json"}};
  if (!config_.token.empty()) req.headers.emplace_back("Authorization", "Bearer " + config_.token);
  req.body = body.dump();
  req.timeoutMs = long(config_.timeoutS * 1000);
  req.connectTimeoutMs = long(config_.connectTimeoutS * 1000);
  std::function<bool()> cancelled;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    cancelled = cancel_;
  }
  const auto stop = [&req] {
    return Error("ground", "the request to the segmentation server at " + req.url + " was cancelled");
  };
  std::string lastFailure;
  for (int attempt = 0; attempt <= config_.maxRetries; ++attempt) {
    if (attempt > 0 && !sleepUnlessCancelled(config_.retryDelayS * std::pow(2.0, attempt - 1), cancelled)) throw stop();
    if (cancelled && cancelled()) throw stop();
    const HttpResponse res = transport_->post(req, cancelled);
    if (res.failure == HttpResponse::Failure::Cancelled) throw stop();
    if (res.failure != HttpResponse::Failure::None) {
      const bool retry = res.failure == HttpResponse::Failure::Timeout ||
                         res.failure == HttpResponse::Failure::Unreachable ||
                         res.failure == HttpResponse::Failure::Other;
      lastFailure = (res.failure == HttpResponse::Failure::Timeout ? "timed out: " : "no answer: ") + res.failureText;
      if (retry) continue;
      break;
    }
    if (res.status >= 500) {
      lastFailure = "HTTP " + std::to_string(res.status) + ": " + serverMessage(res.body);
      continue;
    }
    if (res.status >= 400)
      throw Error("ground", "the segmentation server at " + req.url + " refused the request (HTTP " +
                                std::to_string(res.status) +
                                (res.status == 401 || res.status == 403 ? ", check the token" : "") +
                                "): " + serverMessage(res.body));
    if (res.status != 200)
      throw Error("ground", "the segmentation server answered HTTP " + std::to_string(res.status) + ", expected 200");
    std::vector<GroundedMask> out = parseReply(res.body, frame);
    std::lock_guard<std::mutex> lock(mutex_);
    lastKey_ = frameKey(frame);
    last_ = out;
    return out;
  }
  throw Error("ground", "the segmentation server at " + req.url + " failed after " +
                            std::to_string(config_.maxRetries + 1) + " attempts (" + lastFailure + ")");
}

void GroundedSamClient::setCancel(std::function<bool()> cancelled) {
  std::lock_guard<std::mutex> lock(mutex_);
  cancel_ = std::move(cancelled);
}

std::vector<GroundedMask> GroundedSamClient::lastFor(const Frame& frame) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return lastKey_ == frameKey(frame) ? last_ : std::vector<GroundedMask>{};
}

std::string HttpGrounder::name() const { return "http:" + client_->config().url; }

std::vector<Box> HttpGrounder::ground(const Frame& frame, const std::string& text) {
  std::vector<Box> out;
  for (const auto& g : client_->detect(frame, text)) out.push_back(g.box);
  return out;
}

std::string HttpSegmenter::name() const { return "http:" + client_->config().url; }

Mask HttpSegmenter::segment(const Frame& frame, const Box& box) {
  const std::vector<GroundedMask> last = client_->lastFor(frame);
  if (last.empty())
    throw Error("segment",
                "the segmentation server takes no box prompt: ground this frame with the http grounder first");
  const GroundedMask* best = &last.front();
  for (const auto& g : last)
    if (boxIou(g.box, box) > boxIou(best->box, box)) best = &g;
  Mask m = best->mask;
  const int x0 = std::max(0, int(std::floor(box.x0))), y0 = std::max(0, int(std::floor(box.y0)));
  const int x1 = std::min(frame.width, int(std::ceil(box.x1))), y1 = std::min(frame.height, int(std::ceil(box.y1)));
  for (int v = 0; v < m.height; ++v)
    for (int u = 0; u < m.width; ++u)
      if (u < x0 || u >= x1 || v < y0 || v >= y1) m.data[std::size_t(v) * m.width + u] = 0;
  return m;
}

} // namespace adarpg
