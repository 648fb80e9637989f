// SPDX-License-Identifier: BSD-3-Clause
#include "nn/edge_conv.hpp"

#include "nn/threads.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <mutex>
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

// values[c] = (norms ? norms[c] : norm) - 2 gram[c]: one vectorised pass.
template <typename T>
void distances(const T* norms, const T* gram, T norm, int64_t count, T* values) {
  if (norms)
    for (int64_t c = 0; c < count; ++c) values[c] = norms[c] - 2 * gram[c];
  else
    for (int64_t c = 0; c < count; ++c) values[c] = norm - 2 * gram[c];
}

// flags[c] = values[c] <= limits[c]: one vectorised pass, as the flagged
// candidates are few.
template <typename T>
void flag_at_most(const T* values, const T* limits, int64_t count, uint8_t* flags) {
  for (int64_t c = 0; c < count; ++c) flags[c] = values[c] <= limits[c];
}

// offer(c) for each flagged c in [begin, end), in order, eight flags at a time.
template <typename Offer>
void offer_flagged(const uint8_t* flags, int64_t begin, int64_t end, Offer&& offer) {
  int64_t c = begin;
  for (; c + 8 <= end; c += 8) {
    uint64_t word;
    std::memcpy(&word, flags + c, 8);
    if (word == 0) continue;
    for (int64_t q = 0; q < 8; ++q)
      if (flags[c + q]) offer(c + q);
  }
  for (; c < end; ++c)
    if (flags[c]) offer(c);
}

// The k nearest of each of the N points of `points` [N, C] among them all,
// by the order (distance, index). Distances are symmetric, so the Gram matrix
// is computed only for tile pairs (i, j >= i): strip i is tile i's rows
// against the points from tile i on, one product each, and every value serves
// two rows, r (as |p_c|^2 - 2 p_r.p_c, the row's own |p_r|^2 dropped as it
// does not change the ranking) and c (as |p_r|^2 - 2 p_r.p_c). Strips run
// concurrently, each chunk of strips into its own best lists, merged at the
// end; the tiles do not depend on the thread count, nor does the result.
template <typename T>
torch::Tensor smallest_among_themselves(const torch::Tensor& points, int64_t k) {
  constexpr int64_t kTile = 128;
  const torch::Tensor p = points.contiguous();
  const int64_t n = p.size(0);
  const torch::Tensor norm_tensor = p.pow(2).sum(1).contiguous();
  const T* norm = norm_tensor.data_ptr<T>();
  const int64_t strips = (n + kTile - 1) / kTile;
  // Strips from both ends alternately, so that contiguous chunks get similar work.
  std::vector<int64_t> order;
  for (int64_t lo = 0, hi = strips - 1; lo <= hi; ++lo, --hi) {
    order.push_back(lo);
    if (hi != lo) order.push_back(hi);
  }
  struct Best {
    std::vector<T> value;           // [n, k], ascending per row
    std::vector<int64_t> index;     // [n, k]
    std::vector<T> worst;           // [n]: value[r, k - 1], contiguous for the column test
    Best(int64_t n, int64_t k)
        : value(std::size_t(n * k), std::numeric_limits<T>::infinity()),
          index(std::size_t(n * k), std::numeric_limits<int64_t>::max()),
          worst(std::size_t(n), std::numeric_limits<T>::infinity()) {}
    void offer(int64_t row, int64_t k, T v, int64_t column) {
      T* bv = value.data() + row * k;
      int64_t* bi = index.data() + row * k;
      auto before = [&](int64_t j) { return v < bv[j] || (v == bv[j] && column < bi[j]); };
      if (!before(k - 1)) return;  // NaN never enters
      int64_t j = k - 1;
      for (; j > 0 && before(j - 1); --j) bv[j] = bv[j - 1], bi[j] = bi[j - 1];
      bv[j] = v, bi[j] = column;
      worst[std::size_t(row)] = bv[k - 1];
    }
  };
  std::mutex merging;
  std::vector<Best> chunks;
  at::parallel_for(0, strips, 1, [&](int64_t begin, int64_t end) {
    Best best(n, k);
    std::vector<T> values(static_cast<std::size_t>(n));
    std::vector<uint8_t> flags(static_cast<std::size_t>(n));
    for (int64_t s = begin; s < end; ++s) {
      const int64_t i = order[std::size_t(s)], first = i * kTile, rows = std::min(kTile, n - first);
      const torch::Tensor gram = torch::mm(p.narrow(0, first, rows), p.narrow(0, first, n - first).t()).contiguous();
      const int64_t cols = n - first;
      const T* g = gram.data_ptr<T>();
      for (int64_t r = 0; r < rows; ++r) {
        const int64_t row = first + r;
        const T* gr = g + r * cols;
        // As row `row`: every column from the tile on (the tile's own pairs
        // are all in the strip), in order, skipping blocks of 16 whose least
        // value cannot enter.
        distances<T>(norm + first, gr, T(0), cols, values.data());
        int64_t c = 0;
        for (; c + 16 <= cols; c += 16) {
          const T* v = values.data() + c;
          T low = v[0];
          for (int64_t q = 1; q < 16; ++q) low = v[q] < low ? v[q] : low;
          if (!(low <= best.worst[std::size_t(row)])) continue;
          for (int64_t q = 0; q < 16; ++q) best.offer(row, k, v[q], first + c + q);
        }
        for (; c < cols; ++c) best.offer(row, k, values[std::size_t(c)], first + c);
        // As a column of the later points' rows.
        distances<T>(nullptr, gr + rows, norm[row], cols - rows, values.data());
        flag_at_most<T>(values.data(), best.worst.data() + first + rows, cols - rows, flags.data());
        offer_flagged(flags.data(), 0, cols - rows,
                      [&](int64_t c) { best.offer(first + rows + c, k, values[std::size_t(c)], row); });
      }
    }
    std::lock_guard<std::mutex> lock(merging);
    chunks.push_back(std::move(best));
  });
  Best& all = chunks.front();
  for (std::size_t m = 1; m < chunks.size(); ++m)
    for (int64_t r = 0; r < n; ++r)
      for (int64_t j = 0; j < k; ++j) {
        const int64_t at = r * k + j;
        if (chunks[m].index[std::size_t(at)] != std::numeric_limits<int64_t>::max())
          all.offer(r, k, chunks[m].value[std::size_t(at)], chunks[m].index[std::size_t(at)]);
      }
  torch::Tensor out = torch::empty({n, k}, torch::kInt64);
  int64_t* index = out.data_ptr<int64_t>();
  for (int64_t r = 0; r < n; ++r)
    for (int64_t j = 0; j < k; ++j) {
      const int64_t found = all.index[std::size_t(r * k + j)];
      index[r * k + j] = found == std::numeric_limits<int64_t>::max() ? r : found;  // only where values are NaN
    }
  return out;
}

void check_k(const torch::Tensor& points, int64_t k) {
  if (k > points.size(0))
    throw std::invalid_argument("nearest_neighbours: k = " + std::to_string(k) + " but only " +
                                std::to_string(points.size(0)) + " points");
}

}  // namespace

torch::Tensor nearest_neighbours(const torch::Tensor& queries, const torch::Tensor& points, int64_t k) {
  check_k(points, k);
  torch::NoGradGuard no_grad;
  const torch::Tensor q = queries.detach(), p = points.detach();
  // |q - p|^2 = |q|^2 - 2 q.p + |p|^2; |q|^2 is the same along a row and does not change the ranking.
  const torch::Tensor distance = torch::addmm(p.pow(2).sum(1).unsqueeze(0), q, p.t(), /*beta=*/1, /*alpha=*/-2);
  if (distance.scalar_type() == torch::kFloat32) return smallest_per_row<float>(distance, k);
  if (distance.scalar_type() == torch::kFloat64) return smallest_per_row<double>(distance, k);
  return std::get<1>(distance.topk(k, /*dim=*/1, /*largest=*/false, /*sorted=*/false));
}

torch::Tensor nearest_neighbours(const torch::Tensor& points, int64_t k) {
  check_k(points, k);
  torch::NoGradGuard no_grad;
  const torch::Tensor p = points.detach();
  if (p.scalar_type() == torch::kFloat32) return smallest_among_themselves<float>(p, k);
  if (p.scalar_type() == torch::kFloat64) return smallest_among_themselves<double>(p, k);
  return nearest_neighbours(p, p, k);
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
  for (int64_t i = 0; i < b; ++i) neighbours.push_back(nearest_neighbours(x[i], k) + i * n);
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

  // Each cloud's neighbours first (a batch's clouds concurrently, or one cloud's strips).
  std::vector<torch::Tensor> neighbours(static_cast<std::size_t>(b));
  for_each_item(b, [&](int64_t cloud) { neighbours[static_cast<std::size_t>(cloud)] = nearest_neighbours(x[cloud], k); });
  // Each cloud's part of the products as one output of one unbind: `part[cloud]`
  // would give each cloud a backward that fills a zero gradient of the whole
  // batch, and autograd would add those up.
  const std::vector<torch::Tensor> self_parts = self_part.unbind(0), neighbour_parts = neighbour_part.unbind(0);
  // Then blocks of points of one cloud.
  const int64_t blocks_per_cloud = std::max<int64_t>(1, (item_parallelism() + b - 1) / b);
  const int64_t step = (n + blocks_per_cloud - 1) / blocks_per_cloud;
  std::vector<torch::Tensor> outputs(static_cast<std::size_t>(b * blocks_per_cloud));
  for_each_item(b * blocks_per_cloud, [&](int64_t item) {
    const int64_t cloud = item / blocks_per_cloud;
    const int64_t begin = (item % blocks_per_cloud) * step;
    const int64_t rows = std::min(n, begin + step) - begin;
    if (rows <= 0) return;
    const torch::Tensor index = neighbours[static_cast<std::size_t>(cloud)].narrow(0, begin, rows).reshape({-1});
    torch::Tensor pre = neighbour_parts[static_cast<std::size_t>(cloud)].index_select(0, index).reshape({rows, k, -1});
    pre.add_(self_parts[static_cast<std::size_t>(cloud)].narrow(0, begin, rows).unsqueeze(1));
    // amax, not max: no indices to write (a tenth of the time here); the same gradient where the maximum is unique.
    outputs[static_cast<std::size_t>(item)] = message_->forward_after_first(std::move(pre)).amax(1);
  });
  std::vector<torch::Tensor> filled;
  for (auto& o : outputs)
    if (o.defined()) filled.push_back(o);
  return torch::cat(filled, 0).reshape({b, n, -1});
}

}  // namespace nt::nn
