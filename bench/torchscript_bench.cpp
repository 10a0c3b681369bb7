// adarpg-torchscript-bench: wall time of the TorchScript backends' pre- and post-processing
// and of the stand-in modules (bench/ToyTorchModels) on one 640x480 frame. The stand-ins are
// not the real networks: their forward times say nothing about SAM's or GroundingDINO's; the
// pre/post-processing times are those the real models would see.
#include "bench/ToyTorchModels.h"
#include "core/perception/TorchScriptPerception.h"

#include <ATen/Parallel.h>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QSaveFile>
#include <QTemporaryDir>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <vector>

using namespace adarpg;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

// A 640x480 scene-like image: a gradient background with a bright block.
Frame benchFrame(int w, int h) {
  Frame f;
  f.width = w, f.height = h;
  f.rgb.resize(std::size_t(w) * h * 3);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const bool block = u > 200 && u < 420 && v > 120 && v < 360;
      std::uint8_t* p = &f.rgb[(std::size_t(v) * w + u) * 3];
      p[0] = block ? 240 : std::uint8_t(u * 255 / w);
      p[1] = block ? 230 : std::uint8_t(v * 255 / h);
      p[2] = block ? 220 : 90;
    }
  return f;
}

nlohmann::json stats(const std::vector<TorchStageTimes>& t) {
  std::vector<double> pre, model, post, total;
  for (const auto& s : t) {
    pre.push_back(s.preprocessMs), model.push_back(s.modelMs), post.push_back(s.postprocessMs);
    total.push_back(s.preprocessMs + s.modelMs + s.postprocessMs);
  }
  return {{"preprocess_ms", median(pre)},
          {"model_ms", median(model)},
          {"postprocess_ms", median(post)},
          {"total_ms", median(total)}};
}

} // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QCommandLineParser p;
  p.setApplicationDescription(
      "Pre/post-processing time of the TorchScript grounder and segmenter on stand-in modules.");
  p.addHelpOption();
  p.addOptions({{"threads", "libtorch intra-op threads.", "N", "2"},
                {"runs", "Timed runs of each stage (medians are reported).", "N", "20"},
                {"width", "Frame width.", "W", "640"},
                {"height", "Frame height.", "H", "480"},
                {"write-models",
                 "Only write the stand-in model files and their vocab.txt into DIR (for trying the "
                 "--grounder torchscript wiring end to end), then exit.",
                 "DIR"},
                {"json", "Print one JSON object on stdout."}});
  p.process(app);
  const int threads = std::max(1, p.value("threads").toInt());
  const int runs = std::max(1, p.value("runs").toInt());
  const int w = std::max(16, p.value("width").toInt()), h = std::max(16, p.value("height").toInt());

  QTemporaryDir tmp;
  const bool writeOnly = p.isSet("write-models");
  const QDir dir(writeOnly ? p.value("write-models") : tmp.path());
  if (writeOnly && !QDir().mkpath(dir.path())) {
    std::cerr << "adarpg-torchscript-bench: cannot create " << dir.path().toStdString() << "\n";
    return 1;
  }
  if (!writeOnly && !tmp.isValid()) {
    std::cerr << "adarpg-torchscript-bench: no temporary folder\n";
    return 1;
  }
  const std::string encoder = dir.filePath("sam_encoder.pt").toStdString();
  const std::string decoder = dir.filePath("sam_decoder.pt").toStdString();
  const std::string dino = dir.filePath("groundingdino.pt").toStdString();
  const std::string vocab = dir.filePath("vocab.txt").toStdString();
  {
    QSaveFile f(QString::fromStdString(vocab));
    if (!f.open(QIODevice::WriteOnly)) return 1;
    f.write("[PAD]\n[UNK]\n[CLS]\n[SEP]\n.\n,\nthe\nupper\nmovable\nlid\nhandle\nnot\nfixed\non\npot\nbody\n");
    if (!f.commit()) {
      std::cerr << "adarpg-torchscript-bench: cannot write " << vocab << "\n";
      return 1;
    }
  }
  toy::saveSamEncoder(encoder);
  toy::saveSamDecoder(decoder);
  toy::saveGroundingDino(
      dino, 16, {{0, {{9, 2.0f}, {10, 1.0f}}, 0.5f, 0.5f, 0.3f, 0.4f}, {1, {{10, 0.5f}}, 0.4f, 0.6f, 0.2f, 0.2f}});
  if (writeOnly) {
    std::cout << "stand-in models (not SAM or GroundingDINO) in " << dir.absolutePath().toStdString()
              << ":\n  --sam-encoder " << encoder << " --sam-decoder " << decoder << " --grounding-dino " << dino
              << " --bert-vocab " << vocab << "\n";
    return 0;
  }

  GroundingDinoConfig gc;
  gc.modelPath = dino, gc.vocabPath = vocab, gc.threads = threads;
  SamConfig sc;
  sc.encoderPath = encoder, sc.decoderPath = decoder, sc.threads = threads;
  GroundingDinoGrounder grounder(gc);
  SamSegmenter segmenter(sc);

  const std::string text = "The upper, movable lid handle, not the fixed handle on the pot body.";
  std::vector<Frame> frames = {benchFrame(w, h), benchFrame(w, h)};
  frames[1].rgb[0] ^= 1; // a second frame, so that every SAM run encodes afresh
  std::vector<TorchStageTimes> ground, segment, segmentCached;
  Box box;
  box.x0 = 200, box.y0 = 120, box.x1 = 420, box.y1 = 360;
  for (int i = 0; i < 2; ++i) { // warm-up: first forward passes optimise the graph
    grounder.ground(frames[0], text);
    segmenter.segment(frames[std::size_t(i)], box);
  }
  std::size_t boxes = 0;
  for (int i = 0; i < runs; ++i) {
    boxes = grounder.ground(frames[std::size_t(i % 2)], text).size();
    ground.push_back(grounder.lastTimes());
    segmenter.segment(frames[std::size_t(i % 2)], box); // the other frame was encoded last
    segment.push_back(segmenter.lastTimes());
    segmenter.segment(frames[std::size_t(i % 2)], box);
    segmentCached.push_back(segmenter.lastTimes());
  }
  const nlohmann::json out = {
      {"frame", std::to_string(w) + "x" + std::to_string(h)},
      {"torch_threads", at::get_num_threads()},
      {"openblas_threads", qEnvironmentVariable("OPENBLAS_NUM_THREADS", "unset").toStdString()},
      {"runs", runs},
      {"models", "stand-in TorchScript modules (bench/ToyTorchModels), not SAM or GroundingDINO"},
      {"ground", stats(ground)},
      {"ground_boxes", boxes},
      {"segment", stats(segment)},
      {"segment_cached_embedding", stats(segmentCached)}};
  if (p.isSet("json")) {
    std::cout << out.dump() << std::endl;
  } else {
    std::printf("frame %s, torch threads %d, OPENBLAS_NUM_THREADS %s, %d runs (medians; stand-in modules)\n",
                out["frame"].get<std::string>().c_str(), at::get_num_threads(),
                out["openblas_threads"].get<std::string>().c_str(), runs);
    for (const char* k : {"ground", "segment", "segment_cached_embedding"})
      std::printf("  %-25s pre %7.2f ms  model %7.2f ms  post %7.2f ms  total %7.2f ms\n", k,
                  out[k]["preprocess_ms"].get<double>(), out[k]["model_ms"].get<double>(),
                  out[k]["postprocess_ms"].get<double>(), out[k]["total_ms"].get<double>());
  }
  return 0;
}
