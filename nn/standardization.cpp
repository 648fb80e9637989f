// SPDX-License-Identifier: BSD-3-Clause
#include "nn/standardization.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>

namespace nt::nn {
namespace {

template <std::size_t N>
torch::Tensor as_tensor(const std::array<double, N>& values, const torch::Tensor& like) {
  return torch::tensor(std::vector<double>(values.begin(), values.end()), torch::kFloat64).to(like.options());
}

template <std::size_t N>
torch::Tensor apply(const torch::Tensor& x, const std::array<double, N>& shift, const std::array<double, N>& scale,
                    bool forward) {
  const torch::Tensor part = x.narrow(-1, 0, static_cast<int64_t>(N));
  const torch::Tensor s = as_tensor(shift, x), k = as_tensor(scale, x);
  const torch::Tensor mapped = forward ? (part - s) / k : part * k + s;
  if (x.size(-1) == static_cast<int64_t>(N)) return mapped;
  return torch::cat({mapped, x.narrow(-1, static_cast<int64_t>(N), x.size(-1) - static_cast<int64_t>(N))}, -1);
}

double spread_or_one(double spread) { return spread > 1e-12 && std::isfinite(spread) ? spread : 1.0; }

template <std::size_t N>
void read_array(const nlohmann::json& object, const char* key, std::array<double, N>& out, const std::string& source,
                bool positive = false) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_array() || it->size() != N)
    throw std::runtime_error(source + ": standardization." + key + ": expected a list of " + std::to_string(N) +
                             " numbers");
  for (std::size_t i = 0; i < N; ++i) {
    const double x = (*it)[i].is_number() ? (*it)[i].get<double>() : std::nan("");
    if (!std::isfinite(x) || (positive && !(x > 0)))
      throw std::runtime_error(source + ": standardization." + key + "[" + std::to_string(i) + "]: expected a " +
                               (positive ? "positive" : "finite") + " number, got " + (*it)[i].dump());
    out[i] = x;
  }
}

}  // namespace

torch::Tensor Standardization::standardize_points(const torch::Tensor& p) const {
  return apply(p, point_mean, point_std, true);
}
torch::Tensor Standardization::unstandardize_points(const torch::Tensor& p) const {
  return apply(p, point_mean, point_std, false);
}
torch::Tensor Standardization::standardize_edges(const torch::Tensor& e) const {
  return apply(e, edge_mean, edge_std, true);
}
torch::Tensor Standardization::unstandardize_edges(const torch::Tensor& e) const {
  return apply(e, edge_mean, edge_std, false);
}
torch::Tensor Standardization::standardize_placement(const torch::Tensor& p) const {
  return apply(p, placement_min, placement_range, true);
}
torch::Tensor Standardization::unstandardize_placement(const torch::Tensor& p) const {
  return apply(p, placement_min, placement_range, false);
}
torch::Tensor Standardization::canonical_placement(const torch::Tensor& placement) const {
  const int64_t p = placement.size(-2);
  if (rotation_reference.empty()) return placement;
  if (static_cast<int64_t>(rotation_reference.size()) != p)
    throw std::invalid_argument("canonical_placement: " + std::to_string(p) + " slots but " +
                                std::to_string(rotation_reference.size()) + " rotation references");
  std::vector<double> flat;
  for (const auto& r : rotation_reference) flat.insert(flat.end(), r.begin(), r.end());
  const torch::Tensor reference = torch::tensor(flat, torch::kFloat64).reshape({p, 4}).to(placement.options());
  const torch::Tensor q = placement.narrow(-1, 0, 4);
  const torch::Tensor sign = torch::where((q * reference).sum(-1, true) < 0, -torch::ones_like(q.narrow(-1, 0, 1)),
                                          torch::ones_like(q.narrow(-1, 0, 1)));
  return torch::cat({q * sign, placement.narrow(-1, 4, placement.size(-1) - 4)}, -1);
}

bool Standardization::operator==(const Standardization& o) const {
  return point_mean == o.point_mean && point_std == o.point_std && edge_mean == o.edge_mean && edge_std == o.edge_std &&
         placement_min == o.placement_min && placement_range == o.placement_range &&
         rotation_reference == o.rotation_reference;
}

namespace {

// Per slot, the unit quaternion q maximising the sum of (q . q_i)^2 over the
// slot's training rotations: the principal eigenvector of their scatter matrix,
// which does not depend on the signs the q_i come with. Its own sign: w >= 0 where
// w is not nearly 0, else the largest component positive.
std::vector<std::array<double, 4>> fit_rotation_references(const std::vector<PatternTensors>& patterns) {
  if (patterns.empty()) return {};
  const int64_t p = patterns.front().placement.size(0);
  std::vector<torch::Tensor> scatter(static_cast<std::size_t>(p), torch::zeros({4, 4}, torch::kFloat64));
  for (const PatternTensors& t : patterns) {
    const torch::Tensor q = t.placement.to(torch::kFloat64).narrow(-1, 0, 4);
    const auto counts = t.edge_counts.accessor<int64_t, 1>();
    for (int64_t s = 0; s < p; ++s)
      if (counts[s] > 0) scatter[static_cast<std::size_t>(s)] += torch::outer(q[s], q[s]);
  }
  std::vector<std::array<double, 4>> out;
  for (const torch::Tensor& m : scatter) {
    std::array<double, 4> r{0, 0, 0, 1};
    if (m.abs().sum().item<double>() > 0) {
      const torch::Tensor v = std::get<1>(torch::linalg::eigh(m, "L")).select(1, 3);  // ascending eigenvalues
      const auto a = v.accessor<double, 1>();
      int largest = 0;
      for (int j = 1; j < 4; ++j)
        if (std::abs(a[j]) > std::abs(a[largest])) largest = j;
      const double sign = std::abs(a[3]) > 1e-3 ? (a[3] < 0 ? -1 : 1) : (a[largest] < 0 ? -1 : 1);
      for (int j = 0; j < 4; ++j) r[static_cast<std::size_t>(j)] = sign * a[j];
    }
    out.push_back(r);
  }
  return out;
}

}  // namespace

Standardization fit_standardization(const std::vector<PatternTensors>& patterns,
                                    const std::vector<torch::Tensor>& clouds) {
  Standardization s;
  s.rotation_reference = fit_rotation_references(patterns);
  std::vector<torch::Tensor> rows, placements;
  for (const PatternTensors& t : patterns) {
    const int64_t e = t.edges.size(1);
    const torch::Tensor real = torch::arange(e).unsqueeze(0) < t.edge_counts.unsqueeze(1);  // [P, E]
    rows.push_back(t.edges.to(torch::kFloat64).index({real}));
    placements.push_back(s.canonical_placement(t.placement.to(torch::kFloat64)).index({t.edge_counts > 0}));
  }
  if (!rows.empty()) {
    const torch::Tensor all = torch::cat(rows, 0);
    if (all.size(0) > 0) {
      const torch::Tensor mean = all.mean(0), std = all.std(0, /*unbiased=*/false);
      for (int j = 0; j < 4; ++j) {
        s.edge_mean[j] = j < 2 ? 0.0 : mean[j].item<double>();  // the edge vector keeps its origin
        s.edge_std[j] = spread_or_one(std[j].item<double>());
      }
    }
    const torch::Tensor place = torch::cat(placements, 0);
    if (place.size(0) > 0) {
      const torch::Tensor low = std::get<0>(place.min(0)), high = std::get<0>(place.max(0));
      for (int j = 0; j < 7; ++j) {
        s.placement_min[j] = low[j].item<double>();
        s.placement_range[j] = spread_or_one(high[j].item<double>() - s.placement_min[j]);
      }
    }
  }
  if (!clouds.empty()) {
    std::vector<torch::Tensor> flat;
    for (const torch::Tensor& c : clouds) flat.push_back(c.reshape({-1, 3}).to(torch::kFloat64));
    const torch::Tensor all = torch::cat(flat, 0);
    const torch::Tensor mean = all.mean(0), std = all.std(0, false);
    for (int j = 0; j < 3; ++j) {
      s.point_mean[j] = mean[j].item<double>();
      s.point_std[j] = spread_or_one(std[j].item<double>());
    }
  }
  return s;
}

std::string format_standardization(const Standardization& s) {
  nlohmann::ordered_json j;
  j["point_mean"] = s.point_mean;
  j["point_std"] = s.point_std;
  j["edge_mean"] = s.edge_mean;
  j["edge_std"] = s.edge_std;
  j["placement_min"] = s.placement_min;
  j["placement_range"] = s.placement_range;
  j["rotation_reference"] = s.rotation_reference;
  return j.dump(2);
}

Standardization parse_standardization(const std::string& json_text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(source + ": standardization is not valid JSON: " + e.what());
  }
  if (!j.is_object()) throw std::runtime_error(source + ": standardization: expected an object");
  Standardization s;
  read_array(j, "point_mean", s.point_mean, source);
  read_array(j, "point_std", s.point_std, source, /*positive=*/true);
  read_array(j, "edge_mean", s.edge_mean, source);
  read_array(j, "edge_std", s.edge_std, source, /*positive=*/true);
  read_array(j, "placement_min", s.placement_min, source);
  read_array(j, "placement_range", s.placement_range, source, /*positive=*/true);
  if (j.contains("rotation_reference")) {
    const auto& refs = j["rotation_reference"];
    if (!refs.is_array()) throw std::runtime_error(source + ": standardization.rotation_reference: expected a list");
    for (std::size_t i = 0; i < refs.size(); ++i) {
      std::array<double, 4> r{};
      read_array(nlohmann::json{{"r", refs[i]}}, "r", r, source + ": rotation_reference[" + std::to_string(i) + "]");
      s.rotation_reference.push_back(r);
    }
  }
  return s;
}

}  // namespace nt::nn
