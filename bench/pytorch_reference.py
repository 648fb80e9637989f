#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""A plain PyTorch eager NeuralTailor at the paper's sizes, for bench_nn's ratios.

The same architecture as nn/ (docs/FACTS.md "NeuralTailor (attention model)"),
written the way one would in PyTorch without tuning: two dynamic EdgeConv
layers (6-200-200-150 and 300-200-200-150, k = 5, the point itself among its
neighbours; the edge features [x_i, x_j - x_i] gathered for all N * k pairs,
then the MLP, then the max), the input xyz appended (153 features), per-point
attention scores 153-153-153-23 with SparseMax over the panel classes, one
code of 250 per class from the attention-weighted mean, and an LSTM of 3 x 250
fed the code at each of 14 steps, with a Linear to the edge and row logit, and
placement (7) and presence (1) from the code. float32, CPU.

Prints one line per measure, as bench/bench_vs_pytorch.sh reads them:
  inference_ms_per_garment BATCH VALUE
  train_samples_per_s BATCH VALUE

  OPENBLAS_NUM_THREADS=1 /usr/bin/python3 bench/pytorch_reference.py [--threads 1] [--seconds 5]
"""

import argparse
import time

import torch
import torch.nn.functional as F
from torch import nn

POINTS = 2000
CLASSES = 23
EDGES = 14


def mlp(sizes):
    layers = []
    for i in range(len(sizes) - 1):
        layers.append(nn.Linear(sizes[i], sizes[i + 1]))
        if i + 2 < len(sizes):
            layers.append(nn.ReLU())
    return nn.Sequential(*layers)


class EdgeConv(nn.Module):
    def __init__(self, features_in, hidden, features_out, k=5):
        super().__init__()
        self.k = k
        self.message = mlp([2 * features_in] + hidden + [features_out])

    def forward(self, x):  # [B, N, C]
        # cdist: of the usual idioms the fastest with this LibTorch (its
        # batched products and the broadcast |x|^2 - 2 x.y + |y|^2 of
        # DGCNN's knn() run 2 to 3 times slower here).
        with torch.no_grad():
            index = torch.cdist(x, x).topk(self.k, dim=-1, largest=False).indices  # [B, N, k]
        b, n, c = x.shape
        offset = (torch.arange(b) * n).view(b, 1, 1)
        neighbours = x.reshape(b * n, c)[(index + offset).reshape(-1)].reshape(b, n, self.k, c)
        centre = x.unsqueeze(2).expand(b, n, self.k, c)
        messages = self.message(torch.cat([centre, neighbours - centre], dim=-1))
        return messages.max(dim=2).values


def sparsemax(z):
    z = z - z.max(dim=-1, keepdim=True).values
    sorted_z = z.sort(dim=-1, descending=True).values
    cumulative = sorted_z.cumsum(dim=-1)
    rank = torch.arange(1, z.shape[-1] + 1, dtype=z.dtype)
    support = ((1 + rank * sorted_z) > cumulative).sum(dim=-1, keepdim=True)
    tau = (cumulative.gather(-1, support - 1) - 1) / support.to(z.dtype)
    return (z - tau).clamp(min=0)


class NeuralTailor(nn.Module):
    def __init__(self):
        super().__init__()
        self.conv1 = EdgeConv(3, [200, 200], 150)
        self.conv2 = EdgeConv(150, [200, 200], 150)
        self.scores = mlp([153, 153, 153, CLASSES])
        self.to_code = nn.Linear(153, 250)
        self.lstm = nn.LSTM(250, 250, num_layers=3, batch_first=True)
        self.to_edge = nn.Linear(250, 4 + 1)
        self.to_placement = nn.Linear(250, 7)
        self.to_presence = nn.Linear(250, 1)

    def forward(self, points):  # [B, N, 3]
        features = torch.cat([self.conv2(self.conv1(points)), points], dim=-1)  # [B, N, 153]
        weights = sparsemax(self.scores(features))  # [B, N, P]
        pooled = torch.matmul(weights.transpose(1, 2), features) / features.shape[1]
        codes = self.to_code(pooled).reshape(-1, 250)  # [B * P, 250]
        hidden, _ = self.lstm(codes.unsqueeze(1).expand(-1, EDGES, -1))
        per_step = self.to_edge(hidden)
        return per_step[..., :4], per_step[..., 4], self.to_presence(codes), self.to_placement(codes)


def measure(step, seconds):
    step()  # warm-up
    done, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds or done < 3:
        step()
        done += 1
    return (time.perf_counter() - start) / done


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--seconds", type=float, default=5.0, help="at least this long per measure")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    torch.manual_seed(1)
    model = NeuralTailor()

    model.eval()
    for batch in (1, 16):
        points = torch.randn(batch, POINTS, 3)
        with torch.inference_mode():
            seconds = measure(lambda: model(points), args.seconds)
        print(f"inference_ms_per_garment {batch} {1e3 * seconds / batch:.2f}", flush=True)

    model.train()
    adam = torch.optim.Adam(model.parameters(), lr=2e-3)
    batch = 8
    points = torch.randn(batch, POINTS, 3)
    edges = torch.randn(batch * CLASSES, EDGES, 4)
    rows = (torch.rand(batch * CLASSES, EDGES) < 0.5).float()
    presence = (torch.rand(batch * CLASSES, 1) < 0.5).float()
    placement = torch.rand(batch * CLASSES, 7)

    def train_step():
        adam.zero_grad()
        e, r, p, q = model(points)
        loss = (F.mse_loss(e, edges) + F.binary_cross_entropy_with_logits(r, rows)
                + F.binary_cross_entropy_with_logits(p, presence) + F.mse_loss(q, placement))
        loss.backward()
        adam.step()

    seconds = measure(train_step, args.seconds)
    print(f"train_samples_per_s {batch} {batch / seconds:.2f}", flush=True)


if __name__ == "__main__":
    main()
