#include "bench/ToyTorchModels.h"

#include <torch/script.h>

namespace adarpg::toy {
namespace {

std::string replaced(std::string src, const std::string& key, const std::string& value) {
  for (std::size_t at = src.find(key); at != std::string::npos; at = src.find(key, at + value.size()))
    src.replace(at, key.size(), value);
  return src;
}

} // namespace

void saveSamEncoder(const std::string& path, int grid) {
  const int block = 1024 / grid;
  torch::jit::Module m("ToySamEncoder");
  m.define("def forward(self, x):\n"
           "    pooled = x.view([1, 3, " +
           std::to_string(grid) + ", " + std::to_string(block) + ", " + std::to_string(grid) + ", " +
           std::to_string(block) +
           "]).mean([3, 5])\n"
           "    return pooled.repeat([1, 86, 1, 1]).narrow(1, 0, 256)\n");
  m.save(path);
}

void saveSamDecoder(const std::string& path, int heightDivisor) {
  torch::jit::Module m("ToySamDecoder");
  m.define(replaced(R"(
def forward(self, image_embeddings, point_coords, point_labels, mask_input, has_mask_input, orig_im_size):
    h = int(orig_im_size[0])
    w = int(orig_im_size[1])
    scale = 1024.0 / float(max(h, w))
    nh = int(h * scale + 0.5)
    nw = int(w * scale + 0.5)
    ys = (torch.arange(float(h)) + 0.5) * (float(nh) / float(h))
    xs = (torch.arange(float(w)) + 0.5) * (float(nw) / float(w))
    inx = (xs >= point_coords[0, 0, 0]) & (xs < point_coords[0, 1, 0])
    iny = (ys >= point_coords[0, 0, 1]) & (ys < point_coords[0, 1, 1])
    box = iny.unsqueeze(1) & inx.unsqueeze(0)
    gy = torch.floor(ys / 16.0).long()
    gx = torch.floor(xs / 16.0).long()
    bright = image_embeddings[0, 0].index_select(0, gy).index_select(1, gx) > 1.0
    prompted = box & bright
    ok = bool(point_labels[0, 0] == 2.0) and bool(point_labels[0, 1] == 3.0)
    ok = ok and bool(has_mask_input[0] == 0.0) and bool(mask_input.abs().sum() == 0.0)
    if not ok:
        prompted = torch.zeros_like(prompted)
    full = torch.ones_like(prompted)
    empty = torch.zeros_like(prompted)
    masks = torch.stack([full, prompted, empty]).unsqueeze(0).float() * 2.0 - 1.0
    masks = masks.narrow(2, 0, h // HDIV)
    iou = torch.tensor([[0.2, 0.9, 0.5]])
    return masks, iou, masks
)",
                    "HDIV", std::to_string(heightDivisor)));
  m.save(path);
}

void saveGroundingDino(const std::string& path, int vocabSize, const std::vector<DinoQuery>& queries, bool dictOutput,
                       int tokenColumns) {
  at::Tensor scores = torch::full({900, vocabSize}, -10.0f);
  at::Tensor boxes = torch::tensor({0.5f, 0.5f, 0.1f, 0.1f}).repeat({900, 1});
  for (const DinoQuery& q : queries) {
    for (const auto& [id, logit] : q.tokenLogits) scores[q.query][id] = logit;
    boxes[q.query] = torch::tensor({q.cx, q.cy, q.w, q.h});
  }
  torch::jit::Module m("ToyGroundingDino");
  m.register_buffer("scores", scores);
  m.register_buffer("boxes", boxes);
  const std::string ret = dictOutput ? "{'pred_logits': logits, 'pred_boxes': boxes}" : "(logits, boxes)";
  m.define(replaced(replaced(R"(
def forward(self, image, input_ids, attention_mask, position_ids, token_type_ids, text_token_mask):
    n = input_ids.size(1)
    per = self.scores.index_select(1, input_ids[0])
    gate = attention_mask[0] & text_token_mask[0].diagonal()
    per = torch.where(gate.unsqueeze(0), per, torch.full_like(per, -100.0))
    logits = torch.full([1, 900, COLUMNS], -100.0)
    logits[0, :, :n] = per.narrow(1, 0, min(n, COLUMNS))
    boxes = self.boxes.clone().unsqueeze(0)
    bright = image[0, 0] > 0.0
    fx = bright.any(0).float().mean()
    fy = bright.any(1).float().mean()
    boxes[0, 0] = torch.stack([fx * 0.5, fy * 0.5, fx, fy])
    return RETURN
)",
                             "COLUMNS", std::to_string(tokenColumns)),
                    "RETURN", ret));
  m.save(path);
}

} // namespace adarpg::toy
