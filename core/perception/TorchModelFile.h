#pragma once
/// Internal to the TorchScript backends (includes torch): loading a model file, reading a
/// module's outputs, checking their shapes, and the frame as a float image tensor.
#include "core/geometry/Camera.h"
#include "core/perception/ModelInputs.h"

#include <ATen/Parallel.h>
#include <torch/script.h>

#include <array>
#include <chrono>
#include <string>
#include <vector>

namespace adarpg::torchscript {

/// Loads `path` for CPU inference in eval mode. `what` ("SAM image encoder") and `flag`
/// ("--sam-encoder") make the message of a path that is not set, a missing file, and a file
/// that is not TorchScript: adarpg::Error("config", ...) naming the file.
torch::jit::Module loadModule(const std::string& path, const std::string& what, const std::string& flag);

/// The tensors of a forward's result: a tensor, a tuple or list of tensors, or a dict read in
/// the order of `keys`. Throws Error(stage, ...) saying what came back instead.
std::vector<at::Tensor> outputTensors(const c10::IValue& out, const std::vector<std::string>& keys,
                                      const std::string& what, const std::string& stage);

/// "1x256x64x64"; -1 in `shape` prints as "K".
std::string shapeText(c10::IntArrayRef shape);

/// Throws Error(stage, ...) "<what> returned a AxB tensor; expected CxD" unless `t` has
/// `expected` (-1 matches any size).
void expectShape(const at::Tensor& t, const std::vector<std::int64_t>& expected, const std::string& what,
                 const std::string& stage);

/// The frame's RGB resized to `size` (bilinear) and normalised per channel, (v - mean) / std
/// on 0-255 values, written as planar CHW floats into `dst`, a 3 x dstHeight x dstWidth
/// buffer whose other pixels (the padding) are left as they are. Done in one pass in plain
/// C++: elementwise torch ops on the interleaved image are an order of magnitude slower.
/// Throws Error(stage, ...) when the frame's buffer does not match its size.
void writeNormalisedChw(const Frame& frame, const ResizedSize& size, const std::array<float, 3>& mean,
                        const std::array<float, 3>& stdev, float* dst, int dstWidth, int dstHeight,
                        const std::string& stage);

/// Sets torch's intra-op threads to `n` (0: leaves them) on the calling thread: with an
/// OpenMP build the setting belongs to the thread, and stages run on worker threads.
inline void useThreads(int n) {
  if (n > 0 && at::get_num_threads() != n) at::set_num_threads(n);
}

/// A hash of the frame's pixels, to know a frame seen before.
std::size_t frameKey(const Frame& frame);

inline double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace adarpg::torchscript
