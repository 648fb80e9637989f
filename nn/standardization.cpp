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
void read_array(const nlohmann::json& object, const char* key, std::array<double, N>& out, const std::string& source) {
  const auto it = object.find(key);
  if (it == object.end() || !it->is_array() || it->size() != N)
    throw std::runtime_error(source + ": standardization." + key + ": expected a list of " + std::to_string(N) +
                             " numbers");
  for (std::size_t i = 0; i < N; ++i) {
    if (!(*it)[i].is_number())
      throw std::runtime_error(source + ": standardization." + key + "[" + std::to_string(i) + "]: expected a number");
    out[i] = (*it)[i].get<double>();
  }
}

}  // namespace

torch::Tensor Standardization::standardize_points(const torch::Tensor& p) const { return apply(p, point_mean, point_std, true); }
torch::Tensor Standardization::unstandardize_points(const torch::Tensor& p) const { return apply(p, point_mean, point_std, false); }
torch::Tensor Standardization::standardize_edges(const torch::Tensor& e) const { return apply(e, edge_mean, edge_std, true); }
torch::Tensor Standardization::unstandardize_edges(const torch::Tensor& e) const { return apply(e, edge_mean, edge_std, false); }
torch::Tensor Standardization::standardize_placement(const torch::Tensor& p) const {
  return apply(p, placement_min, placement_range, true);
}
torch::Tensor Standardization::unstandardize_placement(const torch::Tensor& p) const {
  return apply(p, placement_min, placement_range, false);
}
torch::Tensor Standardization::edge_padding() const {
  return standardize_edges(torch::zeros({4}, torch::kFloat64));
}

bool Standardization::operator==(const Standardization& o) const {
  return point_mean == o.point_mean && point_std == o.point_std && edge_mean == o.edge_mean && edge_std == o.edge_std &&
         placement_min == o.placement_min && placement_range == o.placement_range;
}

Standardization fit_standardization(const std::vector<PatternTensors>& patterns, const std::vector<torch::Tensor>& clouds) {
  Standardization s;
  std::vector<torch::Tensor> rows, placements;
  for (const PatternTensors& t : patterns) {
    const int64_t e = t.edges.size(1);
    const torch::Tensor real = torch::arange(e).unsqueeze(0) < t.edge_counts.unsqueeze(1);  // [P, E]
    rows.push_back(t.edges.to(torch::kFloat64).index({real}));
    placements.push_back(t.placement.to(torch::kFloat64).index({t.edge_counts > 0}));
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
  read_array(j, "point_std", s.point_std, source);
  read_array(j, "edge_mean", s.edge_mean, source);
  read_array(j, "edge_std", s.edge_std, source);
  read_array(j, "placement_min", s.placement_min, source);
  read_array(j, "placement_range", s.placement_range, source);
  return s;
}

}  // namespace nt::nn
