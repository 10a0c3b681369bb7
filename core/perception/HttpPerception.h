#pragma once
/// Grounding and segmentation by a Grounded-SAM server on another machine (a GPU box):
/// `POST <url>/segment` with `{image: base64 PNG, text_prompt, box_threshold, text_threshold}`
/// and a bearer token; the reply is `{success, bboxes: [[x0, y0, x1, y1]], masks: [base64 PNG],
/// phrases, scores}`. One request answers both stages: the grounder asks, the segmenter picks
/// the returned mask of the box it is given. 5xx, timeouts and lost connections are retried;
/// 4xx and malformed replies are errors that say what was wrong.
#include "core/perception/Grounding.h"

#include <memory>
#include <mutex>

namespace adarpg {

class HttpTransport;

struct HttpPerceptionConfig {
  std::string url;      ///< server base, e.g. http://gpu-box:8000 ("/segment" is appended)
  std::string token;    ///< bearer token; empty sends no Authorization header
  double timeoutS = 30; ///< per attempt
  double connectTimeoutS = 5;
  int maxRetries = 2;         ///< retries after the first attempt (5xx, timeouts, lost connections)
  double retryDelayS = 0.5;   ///< first wait; doubles each retry
  double boxThreshold = 0.35; ///< GroundingDINO's defaults
  double textThreshold = 0.25;
};

/// One detection of the server: its box (with phrase and score) and its mask.
struct GroundedMask {
  Box box;
  Mask mask;
};

/// The client. Thread-safe; remembers the last reply so that segmenting after grounding one
/// frame asks nothing again.
class GroundedSamClient {
public:
  explicit GroundedSamClient(HttpPerceptionConfig config, std::shared_ptr<HttpTransport> transport = nullptr);
  const HttpPerceptionConfig& config() const { return config_; }

  /// Detections for `text` on `frame`, best score first. Throws adarpg::Error("ground", ...).
  std::vector<GroundedMask> detect(const Frame& frame, const std::string& text);
  /// The detections of the last detect() on this frame, empty when there was none.
  std::vector<GroundedMask> lastFor(const Frame& frame) const;
  /// Polled during a request and between its retries; detect() then throws Error("ground", ...).
  void setCancel(std::function<bool()> cancelled);

private:
  HttpPerceptionConfig config_;
  std::shared_ptr<HttpTransport> transport_;
  mutable std::mutex mutex_;
  std::size_t lastKey_ = 0;
  std::vector<GroundedMask> last_;
  std::function<bool()> cancel_;
};

/// The server's boxes, labelled "http:<url>".
class HttpGrounder : public Grounder {
public:
  explicit HttpGrounder(std::shared_ptr<GroundedSamClient> client) : client_(std::move(client)) {}
  std::string name() const override;
  std::vector<Box> ground(const Frame& frame, const std::string& text) override;
  void setCancel(std::function<bool()> cancelled) override { client_->setCancel(std::move(cancelled)); }

private:
  std::shared_ptr<GroundedSamClient> client_;
};

/// The server's mask of the detection whose box best matches the prompt box, clipped to the
/// box (an edited box narrows it). Throws adarpg::Error("segment", ...) when the frame was not
/// grounded by the same client first: the server takes no box prompt.
class HttpSegmenter : public Segmenter {
public:
  explicit HttpSegmenter(std::shared_ptr<GroundedSamClient> client) : client_(std::move(client)) {}
  std::string name() const override;
  Mask segment(const Frame& frame, const Box& box) override;

private:
  std::shared_ptr<GroundedSamClient> client_;
};

} // namespace adarpg
