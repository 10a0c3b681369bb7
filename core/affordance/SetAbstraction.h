#pragma once
/// One PointNet++ set-abstraction level (group, shared three-layer MLP with ReLU, max over
/// each group) as a single fused libtorch autograd operation. Internal to the affordance
/// library: only PointNet2.cpp and its tests include it (it brings in the torch headers).
///
/// Why fused: composed of torch ops, the level materialises every grouped row of every
/// layer (32,768 x 32 floats per cloud at the first level), which costs more in allocation,
/// page faults and memory traffic than the products themselves. Here the rows of a few
/// centres at a time are gathered, pushed through the MLP (Eigen products) and max-pooled
/// while they are in cache; the backward pass recomputes each chunk instead of storing it
/// and keeps only the arg-max of every pooled channel.
#include <torch/torch.h>

namespace adarpg::detail {

/// Pooled features [B*S, C3] of the groups `groups` (B*S*K global row indices into `xyz`
/// [B*N, 3] and `feats` [B*N, C]) around `centres` [B*S, 3]. The MLP input of a row is the
/// neighbour's offset from its centre divided by `radius`, then its features. The weights
/// follow torch's Linear layout (w [out, in], b [out]). Gradients flow to `feats` and the
/// weights, not to the coordinates. Forward chunks run on at::parallel_for; the backward
/// pass runs its chunks in a fixed order, so results do not depend on the thread count.
torch::Tensor setAbstraction(const torch::Tensor& xyz, const torch::Tensor& feats, const torch::Tensor& centres,
                             const torch::Tensor& groups, std::int64_t k, double radius, const torch::Tensor& w1,
                             const torch::Tensor& b1, const torch::Tensor& w2, const torch::Tensor& b2,
                             const torch::Tensor& w3, const torch::Tensor& b3);

} // namespace adarpg::detail
