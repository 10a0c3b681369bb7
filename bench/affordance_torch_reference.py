"""The part affordance network of `adarpg affordance bench` written in PyTorch, for a
side-by-side timing in the same run (bench/affordance_side_by_side.sh).

Same layout and widths as core/affordance/PointNet2.cpp: four set-abstraction levels at
1024/256/64/16 centres, 32 neighbours, radii 0.1/0.2/0.4/0.8 in the unit sphere, four
feature-propagation levels, a 64 -> 32 -> 1 head, xyz, unit normals, unit view
directions and the part's size as the input features (3 + 10 channels into the first level). Sampling and grouping use plain torch
operations (pairwise distances per level), as CPU-only PyTorch PointNet++ ports do.
Prints one JSON object.
"""
import argparse
import json
import time

import torch
import torch.nn as nn

CENTRES = [1024, 256, 64, 16]
RADII = [0.1, 0.2, 0.4, 0.8]
K = 32
SA = [[13, 16, 16, 32], [35, 32, 32, 64], [67, 64, 64, 128], [131, 128, 128, 128]]
FP = [[74, 64, 64], [160, 128, 64], [192, 128, 128], [256, 128, 128]]


def mlp(widths):
    layers = []
    for a, b in zip(widths[:-1], widths[1:]):
        layers += [nn.Linear(a, b), nn.ReLU()]
    return nn.Sequential(*layers)


def fps(xyz, m):
    b, n, _ = xyz.shape
    out = torch.zeros(b, m, dtype=torch.long)
    dist = torch.full((b, n), float("inf"))
    cur = torch.zeros(b, dtype=torch.long)
    ar = torch.arange(b)
    for s in range(m):
        out[:, s] = cur
        c = xyz[ar, cur].unsqueeze(1)
        dist = torch.minimum(dist, ((xyz - c) ** 2).sum(-1))
        cur = dist.argmax(-1)
    return out


def ball_query(xyz, centres, r, k):
    d = torch.cdist(centres, xyz) ** 2
    n = xyz.shape[1]
    idx = torch.arange(n).expand(d.shape).clone()
    idx[d >= r * r] = n
    idx = idx.sort(-1).values[..., :k]
    first = idx[..., :1].expand_as(idx)
    nearest = d.argmin(-1, keepdim=True).expand_as(idx)
    first = torch.where(first == n, nearest, first)
    return torch.where(idx == n, first, idx)


def gather(t, idx):
    b = t.shape[0]
    flat = idx.reshape(b, -1)
    g = torch.gather(t, 1, flat.unsqueeze(-1).expand(-1, -1, t.shape[-1]))
    return g.reshape(*idx.shape, t.shape[-1])


class Net(nn.Module):
    def __init__(self):
        super().__init__()
        self.sa = nn.ModuleList(mlp(w) for w in SA)
        self.fp = nn.ModuleList(mlp(w) for w in FP)
        self.head = nn.Sequential(nn.Linear(64, 32), nn.ReLU(), nn.Linear(32, 1))

    def forward(self, xyz, features):
        with torch.no_grad():
            pts, groups = [xyz], []
            for l in range(4):
                c = gather(pts[l], fps(pts[l], CENTRES[l]))
                groups.append(ball_query(pts[l], c, RADII[l], K))
                pts.append(c)
            nn3 = []
            for l in range(4):
                d, i = torch.cdist(pts[l], pts[l + 1]).topk(3, largest=False)
                w = 1.0 / (d + 1e-8)
                nn3.append((i, w / w.sum(-1, keepdim=True)))
        feats = [torch.cat([xyz, features], -1)]
        for l in range(4):
            gx = (gather(pts[l], groups[l]) - pts[l + 1].unsqueeze(2)) / RADII[l]
            gf = gather(feats[l], groups[l])
            feats.append(self.sa[l](torch.cat([gx, gf], -1)).max(2).values)
        up = feats[-1]
        for l in range(3, -1, -1):
            i, w = nn3[l]
            interp = (gather(up, i) * w.unsqueeze(-1)).sum(2)
            up = self.fp[l](torch.cat([interp, feats[l]], -1))
        return self.head(up).squeeze(-1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", type=int, default=2048)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--runs", type=int, default=10)
    ap.add_argument("--batch", type=int, default=8)
    a = ap.parse_args()
    torch.set_num_threads(a.threads)
    torch.manual_seed(1)
    xyz = torch.nn.functional.normalize(torch.randn(1, a.points, 3), dim=-1)  # on the unit sphere: xyz is its own normal
    # normals, one direction per point as a stand-in for the view ray, and the size
    feats = torch.cat([xyz, xyz, torch.zeros(1, a.points, 1)], -1)
    labels = (xyz[..., 2] > 0.5).float()
    net = Net()
    times = []
    with torch.no_grad():
        net.eval()
        net(xyz, feats)
        for _ in range(a.runs):
            t0 = time.perf_counter()
            net(xyz, feats)
            times.append(1000 * (time.perf_counter() - t0))
    net.train()
    opt = torch.optim.Adam(net.parameters(), 1e-4)
    bx, by = xyz.expand(a.batch, -1, -1).contiguous(), labels.expand(a.batch, -1).contiguous()
    bf = feats.expand(a.batch, -1, -1).contiguous()
    steps = []
    for s in range(max(1, a.runs // 3) + 1):
        t0 = time.perf_counter()
        opt.zero_grad()
        torch.nn.functional.binary_cross_entropy_with_logits(net(bx, bf), by).backward()
        opt.step()
        if s:  # the first step warms up
            steps.append(1000 * (time.perf_counter() - t0))
    times.sort()
    steps.sort()
    print(json.dumps({"implementation": "pytorch " + torch.__version__, "points": a.points,
                      "threads": torch.get_num_threads(), "inference_ms_median": times[len(times) // 2],
                      "train_step_ms_median": steps[len(steps) // 2], "batch": a.batch,
                      "train_clouds_per_s": 1000.0 * a.batch / steps[len(steps) // 2]}))


if __name__ == "__main__":
    main()
