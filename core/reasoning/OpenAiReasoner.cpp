#include "core/reasoning/OpenAiReasoner.h"
#include "core/geometry/FramePng.h"
#include "core/reasoning/CodeBlocks.h"
#include "core/reasoning/LlmError.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <sstream>

namespace adarpg {
namespace {

std::string trim(const std::string& s, const char* chars = " \t\r\n") {
  const auto a = s.find_first_not_of(chars);
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(chars) - a + 1);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// "**PART:** cap" -> {"part", "cap"}; models decorate labels with Markdown.
bool labelled(const std::string& line, std::string* label, std::string* rest) {
  const std::string bare = trim(line, " \t\r*#_->");
  const auto colon = bare.find(':');
  if (colon == std::string::npos || colon > 20) return false;
  *label = lower(trim(bare.substr(0, colon), " \t*_"));
  *rest = trim(bare.substr(colon + 1), " \t*_\"");
  return *label == "part" || *label == "part name" || *label == "description";
}

} // namespace

PartDescription parsePartDescription(const std::string& reply) {
  PartDescription d;
  std::istringstream in(reply);
  std::string line, label, rest, untagged;
  bool inDescription = false;
  while (std::getline(in, line)) {
    if (labelled(line, &label, &rest)) {
      inDescription = label == "description";
      if (inDescription)
        d.text = rest;
      else
        d.partName = trim(rest, " \t.\"'");
    } else if (inDescription) {
      if (!trim(line).empty()) d.text += (d.text.empty() ? "" : " ") + trim(line);
    } else {
      untagged += line + "\n";
    }
  }
  if (d.text.empty()) d.text = trim(untagged);
  d.text = trim(d.text, " \t\r\n\"");
  if (d.partName.empty()) d.partName = "part";
  return d;
}

OpenAiReasoner::OpenAiReasoner(OpenAiReasonerConfig config, std::shared_ptr<HttpTransport> transport)
    : cfg_(std::move(config)), prompts_(loadPrompts(cfg_.promptDir)), client_(cfg_.llm, std::move(transport)) {
  if (cfg_.llm.model.empty()) throw Error("config", "no model is set; pass --llm-model");
  if (cfg_.mode != LlmMode::Live) {
    if (cfg_.storeDir.empty())
      throw Error("config", std::string("--llm-mode ") + toString(cfg_.mode) +
                                " needs a response store folder (--llm-store DIR)");
    store_.emplace(cfg_.storeDir);
  }
  if (cfg_.mode != LlmMode::Replay && cfg_.llm.apiKey.empty() && !isLoopbackUrl(client_.endpoint()))
    throw LlmError("config", LlmFailure::MissingKey,
                   "OPENAI_API_KEY is not set, and " + client_.endpoint() +
                       " is not on this machine; set the key in the environment (a local server such as "
                       "Ollama on 127.0.0.1 needs none)");
}

std::string OpenAiReasoner::name() const {
  return std::string(cfg_.mode == LlmMode::Replay ? "replay:" : "openai:") + cfg_.llm.model;
}

ChatReply OpenAiReasoner::ask(const ChatRequest& request) {
  const std::string body = client_.requestBody(request);
  last_ = ReasonerExchange{};
  last_.sent = "[system]\n" + request.system + "\n[user]\n" + request.user;
  if (!request.imagePng.empty()) last_.sent += "\n[image: " + std::to_string(request.imagePng.size()) + " bytes PNG]";
  const auto started = std::chrono::steady_clock::now();
  // What the operator reads beside the answer: who answered, at what cost in tokens and time.
  const auto keep = [&](const ChatReply& reply) {
    last_.received = reply.content;
    last_.model = reply.model;
    last_.promptTokens = reply.promptTokens;
    last_.completionTokens = reply.completionTokens;
    last_.latencyMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  };
  if (cfg_.mode == LlmMode::Replay) {
    const std::string key = ResponseStore::keyOf(body);
    const auto stored = store_->load(key, request.stage);
    if (!stored)
      throw LlmError(request.stage, LlmFailure::NotRecorded,
                     "no recorded reply for this " + request.stage + " request in " + store_->dir() + " (key " +
                         key.substr(0, 12) +
                         "...); record it first with --llm-mode record, with the same model, "
                         "prompts, task and seed");
    ChatReply reply = client_.interpret(*stored, request.stage);
    keep(reply);
    return reply;
  }
  const std::string raw = client_.send(body, request.stage);
  ChatReply reply;
  try {
    reply = client_.interpret(raw, request.stage);
  } catch (const LlmError& e) {
    // A real reply is kept even when it is unusable (cut off, refused): replaying must
    // reproduce the failure too. Only what is not a chat completion at all is dropped.
    if (store_ && e.failure() != LlmFailure::Malformed)
      store_->save(ResponseStore::keyOf(body), body, raw, request.stage);
    throw;
  }
  if (store_) store_->save(ResponseStore::keyOf(body), body, raw, request.stage);
  keep(reply);
  return reply;
}

PartDescription OpenAiReasoner::describePart(const Frame& frame, const std::string& instruction) {
  ChatRequest r;
  r.stage = "describe";
  r.system = prompts_.partDescription.system;
  r.user = fillPrompt(prompts_.partDescription.user, {{"instruction", instruction}});
  r.imagePng = framePng(frame, "describe");
  const PartDescription d = parsePartDescription(ask(r).content);
  if (d.text.empty()) throw LlmError("describe", LlmFailure::Malformed, "the model's reply has no part description");
  return d;
}

PolicyCode OpenAiReasoner::writePolicy(const std::string& instruction, const PartDescription& part) {
  ChatRequest r;
  r.stage = "plan";
  r.system = prompts_.codeGeneration.system;
  r.user = fillPrompt(prompts_.codeGeneration.user,
                      {{"instruction", instruction}, {"part_name", part.partName}, {"part_description", part.text}});
  const ChatReply reply = ask(r);
  const auto code = extractPythonCode(reply.content);
  if (!code) {
    std::string start = reply.content.substr(0, 120);
    std::replace(start.begin(), start.end(), '\n', ' ');
    throw LlmError("plan", LlmFailure::NoCode,
                   "the model's reply has no fenced Python code block (```python ... ```): \"" + start +
                       (reply.content.size() > 120 ? "...\"" : "\""));
  }
  return {*code, {}}; // a model wrote it: no embedded policy
}

} // namespace adarpg
