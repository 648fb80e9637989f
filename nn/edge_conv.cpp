// SPDX-License-Identifier: BSD-3-Clause
#include "nn/edge_conv.hpp"

#include "nn/threads.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace nt::nn {
namespace {

// The column indices of the k smallest values of each row of `values` [rows,
// cols], in ascending order (of equal values the first): topk(k, largest =
// false) in a third to half of its time here. One pass over each row keeps
// the k best so far and skips blocks of 16 whose minimum cannot enter. NaN
// never enters.
template <typename T>
torch::Tensor smallest_per_row(const torch::Tensor& values, int64_t k) {
  const torch::Tensor v = values.contiguous();
  const int64_t rows = v.size(0), cols = v.size(1);
  torch::Tensor out = torch::empty({rows, k}, torch::kInt64);
  const T* data = v.data_ptr<T>();
  int64_t* index = out.data_ptr<int64_t>();
  constexpr int64_t kBlock = 16;
  at::parallel_for(0, rows, 64, [&](int64_t begin, int64_t end) {
    std::vector<T> best(static_cast<std::size_t>(k));
    std::vector<int64_t> at(static_cast<std::size_t>(k));
    for (int64_t r = begin; r < end; ++r) {
      const T* row = data + r * cols;
      int64_t filled = 0;
      auto offer = [&](T value, int64_t column) {
        if (filled == k && !(value < best[std::size_t(k - 1)])) return;
        int64_t j = filled < k ? filled++ : k - 1;
        for (; j > 0 && best[std::size_t(j - 1)] > value; --j) {
          best[std::size_t(j)] = best[std::size_t(j - 1)];
          at[std::size_t(j)] = at[std::size_t(j - 1)];
        }
        best[std::size_t(j)] = value;
        at[std::size_t(j)] = column;
      };
      int64_t c = 0;
      for (; c < k; ++c) offer(row[c], c);
      for (; c + kBlock <= cols; c += kBlock) {
        T low = row[c];
        for (int64_t q = 1; q < kBlock; ++q) low = std::min(low, row[c + q]);
        if (!(low < best[std::size_t(k - 1)])) continue;
        for (int64_t q = 0; q < kBlock; ++q) offer(row[c + q], c + q);
      }
      for (; c < cols; ++c) offer(row[c], c);
      std::copy(at.begin(), at.end(), index + r * k);
    }
  });
  return out;
}

}  // namespace

torch::Tensor nearest_neighbours(const torch::Tensor& queries, const torch::Tensor& points, int64_t k) {
  if (k > points.size(0))
    throw std::invalid_argument("nearest_neighbours: k = " + std::to_string(k) + " but only " +
                                std::to_string(points.size(0)) + " points");
  torch::NoGradGuard no_grad;
  const torch::Tensor q = queries.detach(), p = points.detach();
  // |q - p|^2 = |q|^2 - 2 q.p + |p|^2; |q|^2 is the same along a row and does not change the ranking.
  const torch::Tensor distance = torch::addmm(p.pow(2).sum(1).unsqueeze(0), q, p.t(), /*beta=*/1, /*alpha=*/-2);
  if (distance.scalar_type() == torch::kFloat32) return smallest_per_row<float>(distance, k);
  if (distance.scalar_type() == torch::kFloat64) return smallest_per_row<double>(distance, k);
  return std::get<1>(distance.topk(k, /*dim=*/1, /*largest=*/false, /*sorted=*/false));
}

EdgeConvImpl::EdgeConvImpl(const EdgeConvOptions& options) : options_(options) {
  if (options.k < 1) throw std::invalid_argument("EdgeConv: k must be >= 1, got " + std::to_string(options.k));
  std::vector<int64_t> sizes{2 * options.in};
  sizes.insert(sizes.end(), options.hidden.begin(), options.hidden.end());
  sizes.push_back(options.out);
  message_ = register_module("message", Mlp(sizes));
}

torch::Tensor EdgeConvImpl::forward(const torch::Tensor& x) {
  return options_.efficient ? forward_efficient(x) : forward_direct(x);
}

torch::Tensor EdgeConvImpl::forward_direct(const torch::Tensor& x) {
  const int64_t b = x.size(0), n = x.size(1), c = x.size(2), k = options_.k;
  std::vector<torch::Tensor> neighbours;
  for (int64_t i = 0; i < b; ++i) neighbours.push_back(nearest_neighbours(x[i], x[i], k) + i * n);
  const torch::Tensor index = torch::stack(neighbours).reshape({-1});  // [B*N*k]
  const torch::Tensor x_j = x.reshape({b * n, c}).index_select(0, index).reshape({b, n, k, c});
  const torch::Tensor x_i = x.unsqueeze(2).expand({b, n, k, c});
  const torch::Tensor messages = message_(torch::cat({x_i, x_j - x_i}, -1));  // [B, N, k, out]
  return messages.amax(2);
}

torch::Tensor EdgeConvImpl::forward_efficient(const torch::Tensor& x) {
  const int64_t b = x.size(0), n = x.size(1), c = x.size(2), k = options_.k;
  torch::nn::Linear& first = message_->layer(0);
  const torch::Tensor w_a = first->weight.narrow(1, 0, c), w_b = first->weight.narrow(1, c, c);
  const torch::Tensor self_part = torch::addmm(first->bias, x.reshape({b * n, c}), (w_a - w_b).t()).reshape({b, n, -1});
  const torch::Tensor neighbour_part = x.matmul(w_b.t());  // [B, N, H]

  // Work items are blocks of points of one cloud; each needs that whole cloud for its neighbours.
  const int64_t blocks_per_cloud = std::max<int64_t>(1, (item_parallelism() + b - 1) / b);
  const int64_t step = (n + blocks_per_cloud - 1) / blocks_per_cloud;
  std::vector<torch::Tensor> outputs(static_cast<std::size_t>(b * blocks_per_cloud));
  for_each_item(b * blocks_per_cloud, [&](int64_t item) {
    const int64_t cloud = item / blocks_per_cloud;
    const int64_t begin = (item % blocks_per_cloud) * step;
    const int64_t rows = std::min(n, begin + step) - begin;
    if (rows <= 0) return;
    const torch::Tensor points = x[cloud];
    const torch::Tensor index = nearest_neighbours(points.narrow(0, begin, rows), points, k).reshape({-1});
    torch::Tensor pre = neighbour_part[cloud].index_select(0, index).reshape({rows, k, -1});
    pre.add_(self_part[cloud].narrow(0, begin, rows).unsqueeze(1));
    // amax, not max: no indices to write (a tenth of the time here); the same gradient where the maximum is unique.
    outputs[static_cast<std::size_t>(item)] = message_->forward_after_first(std::move(pre)).amax(1);
  });
  std::vector<torch::Tensor> filled;
  for (auto& o : outputs)
    if (o.defined()) filled.push_back(o);
  return torch::cat(filled, 0).reshape({b, n, -1});
}

}  // namespace nt::nn
