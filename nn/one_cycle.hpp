// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The one-cycle learning-rate schedule of the paper's training: from max/25 up
// to max over the first `warmup` fraction of the steps (cosine), then down to
// max/1e4 (cosine).

#include <algorithm>
#include <cmath>

namespace nt::nn {

struct OneCycle {
  double max_lr = 0.002;
  double warmup = 0.3;
  double start_div = 25;
  double end_div = 1e4;
  long total_steps = 1;

  double at(long step) const {
    const double pi = 3.14159265358979323846;
    const double start = max_lr / start_div, end = max_lr / end_div;
    const double warm_steps = std::max(1.0, warmup * double(total_steps));
    const double s = double(std::clamp(step, 0L, total_steps));
    if (s < warm_steps) return start + (max_lr - start) * 0.5 * (1 - std::cos(pi * s / warm_steps));
    const double rest = std::max(1.0, double(total_steps) - warm_steps);
    return end + (max_lr - end) * 0.5 * (1 + std::cos(pi * std::min(1.0, (s - warm_steps) / rest)));
  }
};

}  // namespace nt::nn
