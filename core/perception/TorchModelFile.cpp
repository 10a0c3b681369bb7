#include "core/perception/TorchModelFile.h"
#include "core/common/FileRead.h"
#include "core/common/Error.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <sstream>
#include <functional>
#include <string_view>

namespace adarpg::torchscript {
namespace {

std::string firstLine(const std::string& s) {
  const auto nl = s.find('\n');
  return nl == std::string::npos ? s : s.substr(0, nl);
}

} // namespace

torch::jit::Module loadModule(const std::string& path, const std::string& what, const std::string& flag) {
  if (path.empty()) throw Error("config", "the " + what + " TorchScript file is not set (" + flag + " FILE)");
  if (!pathExists(path)) throw Error("config", "the " + what + " TorchScript file does not exist: " + path);
  // Read here, bounded, rather than by torch from the path: a FIFO or a device there would
  // hang it or feed it until memory runs out.
  std::string bytes;
  try {
    bytes = readRegularFile(path, kMaxWeightsFileBytes, "a TorchScript file", "config");
  } catch (const Error& e) {
    throw Error("config", "the " + what + " TorchScript file: " + e.what());
  }
  try {
    std::istringstream in(std::move(bytes));
    torch::jit::Module m = torch::jit::load(in, torch::kCPU);
    m.eval();
    return m;
  } catch (const c10::Error& e) {
    throw Error("config", "the " + what + " file " + path +
                              " is not a loadable TorchScript module: " + firstLine(e.what_without_backtrace()));
  } catch (const std::exception& e) {
    throw Error("config",
                "the " + what + " file " + path + " is not a loadable TorchScript module: " + firstLine(e.what()));
  }
}

std::vector<at::Tensor> outputTensors(const c10::IValue& out, const std::vector<std::string>& keys,
                                      const std::string& what, const std::string& stage) {
  std::vector<at::Tensor> t;
  auto take = [&](const c10::IValue& v, const std::string& where) {
    if (!v.isTensor())
      throw Error(stage, "the " + what + " returned " + where + " that is not a tensor (" + v.tagKind() + ")");
    t.push_back(v.toTensor());
  };
  if (out.isTensor()) {
    t.push_back(out.toTensor());
  } else if (out.isTuple()) {
    for (const auto& v : out.toTupleRef().elements()) take(v, "a tuple element");
  } else if (out.isList()) {
    for (const auto& v : out.toListRef()) take(v, "a list element");
  } else if (out.isGenericDict()) {
    const auto d = out.toGenericDict();
    for (const auto& k : keys) {
      if (!d.contains(k)) throw Error(stage, "the " + what + " returned a dict without '" + k + "'");
      take(d.at(k), "'" + k + "'");
    }
  } else {
    throw Error(stage, "the " + what + " returned " + out.tagKind() + ", expected tensors");
  }
  return t;
}

std::string shapeText(c10::IntArrayRef shape) {
  std::string s;
  for (std::size_t i = 0; i < shape.size(); ++i) {
    if (i) s += 'x';
    s += shape[i] < 0 ? std::string("K") : std::to_string(shape[i]);
  }
  return s.empty() ? "scalar" : s;
}

void expectShape(const at::Tensor& t, const std::vector<std::int64_t>& expected, const std::string& what,
                 const std::string& stage) {
  bool ok = t.dim() == std::int64_t(expected.size());
  for (std::size_t i = 0; ok && i < expected.size(); ++i)
    ok = expected[i] < 0 || t.size(std::int64_t(i)) == expected[i];
  if (!ok)
    throw Error(stage,
                "the " + what + " returned a " + shapeText(t.sizes()) + " tensor; expected " + shapeText(expected));
}

void writeNormalisedChw(const Frame& frame, const ResizedSize& size, const std::array<float, 3>& mean,
                        const std::array<float, 3>& stdev, float* dst, int dstWidth, int dstHeight,
                        const std::string& stage) {
  if (frame.width <= 0 || frame.height <= 0 || frame.rgb.size() != std::size_t(frame.width) * frame.height * 3)
    throw Error(stage, "the frame's RGB buffer does not match its size " + std::to_string(frame.width) + "x" +
                           std::to_string(frame.height));
  if (size.width > dstWidth || size.height > dstHeight)
    throw Error(stage, "the resized image does not fit the model input");
  const cv::Mat src(frame.height, frame.width, CV_8UC3, const_cast<std::uint8_t*>(frame.rgb.data()));
  cv::Mat resized;
  if (size.width == frame.width && size.height == frame.height)
    resized = src;
  else
    cv::resize(src, resized, cv::Size(size.width, size.height), 0, 0, cv::INTER_LINEAR);
  const float scale[3] = {1 / stdev[0], 1 / stdev[1], 1 / stdev[2]};
  const float offset[3] = {-mean[0] / stdev[0], -mean[1] / stdev[1], -mean[2] / stdev[2]};
  const std::size_t plane = std::size_t(dstWidth) * dstHeight;
  for (int v = 0; v < size.height; ++v) {
    const std::uint8_t* row = resized.ptr<std::uint8_t>(v);
    float* r = dst + std::size_t(v) * dstWidth;
    float* g = r + plane;
    float* b = g + plane;
    for (int u = 0; u < size.width; ++u) {
      r[u] = row[3 * u] * scale[0] + offset[0];
      g[u] = row[3 * u + 1] * scale[1] + offset[1];
      b[u] = row[3 * u + 2] * scale[2] + offset[2];
    }
  }
}

std::size_t frameKey(const Frame& f) {
  return std::hash<std::string_view>()(std::string_view(reinterpret_cast<const char*>(f.rgb.data()), f.rgb.size())) ^
         (std::size_t(f.width) << 20) ^ std::size_t(f.height);
}

} // namespace adarpg::torchscript
