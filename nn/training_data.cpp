// SPDX-License-Identifier: BSD-3-Clause
#include "nn/training_data.hpp"

#include "garment/errors.hpp"
#include "garment/geometry.hpp"
#include "garment/mesh_sampling.hpp"
#include "garment/specification.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <functional>
#include <optional>
#include <map>
#include <set>

namespace fs = std::filesystem;

namespace nt::nn {
namespace {

std::uint64_t id_seed(const std::string& id) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : id) h = (h ^ c) * 1099511628211ull;
  return h;
}

// Universal translations relative to `centroid` (absent classes stay zero).
void centre_translations(PatternTensors& tensors, const Eigen::Vector3d& centroid) {
  const torch::Tensor shift = torch::tensor({centroid.x(), centroid.y(), centroid.z()}, torch::kFloat64);
  const torch::Tensor present = (tensors.edge_counts > 0).to(torch::kFloat64).unsqueeze(-1);
  tensors.placement.narrow(-1, 4, 3).sub_(shift * present);
}

double pattern_area(const Pattern& pattern) {
  double area = 0;
  for (const Panel& p : pattern.panels) area += std::abs(signed_area(p));
  return area;
}

// Where each cached point of `s` lies, and the mesh's area per slot
// (DataOptions::point_slots): the same draw as the cache's, with its faces.
void label_points(TrainingSample& s, const DatasetSample& sample, int dense, std::uint64_t seed,
                  const PanelClasses& classes) {
  const TriangleMesh mesh = read_obj(sample.sim_mesh());
  const std::vector<std::string> labels = read_segmentation_labels(sample.sim_segmentation());
  if (labels.size() != size_t(mesh.vertices.rows()))
    throw FileError(sample.sim_segmentation().string() + ": " + std::to_string(labels.size()) +
                    " labels for the " + std::to_string(mesh.vertices.rows()) + " vertices of " +
                    sample.sim_mesh().filename().string());
  std::vector<int> vertex_slot(labels.size());
  for (size_t v = 0; v < labels.size(); ++v) {
    const std::optional<int> slot = classes.index_of(labels[v]);
    vertex_slot[v] = slot ? *slot : -1;
  }
  s.slot_area = torch::zeros({classes.size()}, torch::kFloat64);
  s.slot_moment = torch::zeros({classes.size(), 3}, torch::kFloat64);
  auto area = s.slot_area.accessor<double, 1>();
  auto moment = s.slot_moment.accessor<double, 2>();
  std::vector<int> face_slot(size_t(mesh.faces.rows()));
  s.area = 0;
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
    const int a = vertex_slot[size_t(mesh.faces(f, 0))], b = vertex_slot[size_t(mesh.faces(f, 1))],
              c = vertex_slot[size_t(mesh.faces(f, 2))];
    const int slot = (a == b || a == c) ? a : (b == c ? b : a);  // most corners' label
    face_slot[size_t(f)] = slot;
    const FaceArea face = face_area(mesh, f);
    s.area += face.area;
    if (slot < 0) continue;
    area[slot] += face.area;
    for (int k = 0; k < 3; ++k) moment[slot][k] += face.area * face.centre[k];
  }
  const SurfaceSample drawn = sample_surface(mesh, dense, seed);
  if (drawn.points.rows() != s.points.size(0) ||
      (drawn.points.row(0).cast<double>() - s.centroid.transpose() -
       Eigen::RowVector3d(s.points[0][0].item<double>(), s.points[0][1].item<double>(), s.points[0][2].item<double>()))
              .norm() > 1e-3)
    throw std::runtime_error(sample.sim_mesh().string() + ": the cached points are not this mesh's draw " +
                             "(remove the point cache and read the set again)");
  s.point_slots = torch::empty({dense}, torch::kInt64);
  auto point_slot = s.point_slots.accessor<int64_t, 1>();
  for (int i = 0; i < dense; ++i) point_slot[i] = face_slot[size_t(drawn.faces[size_t(i)])];
}

// Whether panels `names` of `pattern` are one piece by its seams.
bool one_piece(const Pattern& pattern, const std::set<std::string>& names) {
  if (names.empty()) return false;
  std::map<std::string, std::string> parent;
  for (const auto& n : names) parent[n] = n;
  std::function<std::string(const std::string&)> root = [&](const std::string& n) {
    return parent[n] == n ? n : parent[n] = root(parent[n]);
  };
  for (const Stitch& st : pattern.stitches)
    if (names.count(st.a.panel) && names.count(st.b.panel)) parent[root(st.a.panel)] = root(st.b.panel);
  std::set<std::string> roots;
  for (const auto& n : names) roots.insert(root(n));
  return roots.size() == 1;
}

}  // namespace

DatasetSplit read_dataset_split(const fs::path& root) {
  const fs::path file = root / "split.json";
  if (!fs::exists(file))
    throw FileError(root.string() + ": no split.json (a dataset made by `neuraltailor synth` has one)");
  return read_split(file);
}

std::vector<TrainingSample> load_samples(const DataOptions& options, const std::vector<std::string>& ids) {
  const fs::path cache = options.cache_dir.empty() ? options.root / ".point_cache" : options.cache_dir;
  std::vector<TrainingSample> out;
  out.reserve(ids.size());
  size_t done = 0;
  for (const auto& id : ids) {
    ++done;
    const fs::path folder = options.root / id;
    DatasetSample sample{garment_type_of_folder(fs::path(id).parent_path().string()), id, folder};
    const fs::path mesh = options.input == "scan_imitation" ? sample.scan_mesh() : sample.sim_mesh();
    if (!fs::exists(sample.specification()) || !fs::exists(mesh)) {
      std::fprintf(stderr, "warning: %s: missing %s, sample skipped\n", id.c_str(),
                   fs::exists(mesh) ? "specification.json" : mesh.filename().c_str());
      continue;
    }
    TrainingSample s;
    s.id = id;
    s.type = sample.type;
    s.truth = read_specification(sample.specification());
    try {
      s.tensors = pattern_to_tensors(s.truth, options.classes, options.max_edges);
    } catch (const std::exception& e) {
      throw PatternError(sample.specification().string() + ": " + e.what());
    }
    const int dense = options.dense_points > 0 ? options.dense_points : 8 * options.points;
    const CachedSurface surface = cached_surface_sample(mesh, dense, id_seed(id), cache);
    s.centroid = surface.centroid;
    s.mesh = mesh;
    Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor> row_major =
        surface.points.rowwise() - surface.centroid.transpose().cast<float>();
    s.points = torch::from_blob(row_major.data(), {row_major.rows(), 3}, torch::kFloat32).clone();
    centre_translations(s.tensors, surface.centroid);
    if (options.point_slots) {
      if (options.input != "sim") throw std::invalid_argument("point slots are read for the sim meshes only");
      label_points(s, sample, dense, id_seed(id), options.classes);
    }
    out.push_back(std::move(s));
    if (options.progress && (done % 500 == 0 || done == ids.size()))
      std::fprintf(stderr, "  read %zu/%zu samples\n", done, ids.size());
  }
  return out;
}

std::vector<TrainingSample> outfit_samples(const std::vector<TrainingSample>& samples, int count,
                                           const DataOptions& options, std::uint64_t seed, double above_cm) {
  struct TypeInfo {
    std::vector<int> members;
    std::vector<double> low, high;  // mesh extent in y (body frame) per member
    double median_low = 0, median_high = 0;
    std::set<int64_t> classes;  // slots present in any member
  };
  std::map<std::string, TypeInfo> types;
  for (size_t i = 0; i < samples.size(); ++i) {
    const TrainingSample& s = samples[i];
    if (s.type.rfind("outfit:", 0) == 0 || s.points.size(0) == 0) continue;
    TypeInfo& t = types[s.type];
    t.members.push_back(int(i));
    const torch::Tensor y = s.points.select(1, 1);
    t.low.push_back(y.min().item<double>() + s.centroid.y());
    t.high.push_back(y.max().item<double>() + s.centroid.y());
    const auto counts = s.tensors.edge_counts.accessor<int64_t, 1>();
    for (int64_t slot = 0; slot < counts.size(0); ++slot)
      if (counts[slot] > 0) t.classes.insert(slot);
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  for (auto& entry : types) {
    entry.second.median_low = median(entry.second.low);
    entry.second.median_high = median(entry.second.high);
  }
  std::vector<std::pair<const std::string*, const std::string*>> pairs;  // (upper, lower)
  for (const auto& [upper, u] : types)
    for (const auto& [lower, l] : types) {
      if (&upper == &lower) continue;
      const std::set<int64_t>& lower_classes = l.classes;  // (a lambda may not capture a structured binding)
      const bool disjoint = std::none_of(u.classes.begin(), u.classes.end(),
                                         [&](int64_t c) { return lower_classes.count(c) > 0; });
      if (disjoint && u.median_low >= l.median_low + above_cm && u.median_high >= l.median_high + above_cm)
        pairs.emplace_back(&upper, &lower);
    }
  std::vector<TrainingSample> out;
  if (pairs.empty()) return out;
  std::mt19937_64 rng(seed);
  auto pick = [&](const std::vector<int>& v) {
    return v[std::uniform_int_distribution<size_t>(0, v.size() - 1)(rng)];
  };
  for (int k = 0; k < count; ++k) {
    const auto& [upper, lower] = pairs[std::uniform_int_distribution<size_t>(0, pairs.size() - 1)(rng)];
    const TrainingSample& a = samples[size_t(pick(types.at(*upper).members))];
    const TrainingSample& b = samples[size_t(pick(types.at(*lower).members))];
    const double area_a = pattern_area(a.truth), area_b = pattern_area(b.truth);
    const double share_a = area_a / (area_a + area_b);
    TrainingSample o;
    o.type = "outfit:" + *upper + "+" + *lower;
    o.id = o.type + "/" + std::to_string(k) + ":" + a.id + "+" + b.id;
    o.truth = a.truth;
    o.truth.name = "outfit";
    o.truth.panel_order.clear();
    o.truth.panels.insert(o.truth.panels.end(), b.truth.panels.begin(), b.truth.panels.end());
    o.truth.stitches.insert(o.truth.stitches.end(), b.truth.stitches.begin(), b.truth.stitches.end());
    o.tensors = pattern_to_tensors(o.truth, options.classes, options.max_edges);
    o.centroid = share_a * a.centroid + (1 - share_a) * b.centroid;
    centre_translations(o.tensors, o.centroid);
    // Both clouds in the pair's frame, in proportion to their areas, shuffled.
    const int64_t dense = std::min(a.points.size(0), b.points.size(0));
    const int64_t from_a = std::clamp<int64_t>(std::llround(share_a * double(dense)), 1, dense - 1);
    auto moved = [&](const TrainingSample& s, int64_t n) {
      const Eigen::Vector3d d = s.centroid - o.centroid;
      return s.points.narrow(0, 0, n) + torch::tensor({float(d.x()), float(d.y()), float(d.z())});
    };
    const torch::Tensor both = torch::cat({moved(a, from_a), moved(b, dense - from_a)}, 0);
    std::vector<int64_t> order(static_cast<size_t>(dense));
    for (int64_t i = 0; i < dense; ++i) order[size_t(i)] = i;
    std::shuffle(order.begin(), order.end(), rng);
    const torch::Tensor shuffled = torch::tensor(order, torch::kInt64);
    o.points = both.index_select(0, shuffled).contiguous();
    if (a.point_slots.defined() && b.point_slots.defined()) {  // where each point lies, for the point segmenter
      o.point_slots =
          torch::cat({a.point_slots.narrow(0, 0, from_a), b.point_slots.narrow(0, 0, dense - from_a)}, 0)
              .index_select(0, shuffled)
              .contiguous();
      o.slot_area = a.slot_area + b.slot_area;
      o.slot_moment = a.slot_moment + b.slot_moment;
      o.area = a.area + b.area;
    }
    out.push_back(std::move(o));
  }
  return out;
}

PresenceGroups fit_presence_groups(const std::vector<TrainingSample>& samples) {
  std::vector<PatternTensors> tensors;
  tensors.reserve(samples.size());
  for (const auto& s : samples) tensors.push_back(s.tensors);
  return fit_presence_groups(tensors);
}

std::vector<TrainingSample> part_samples(const std::vector<TrainingSample>& samples, int count,
                                         const PresenceGroups& groups, const DataOptions& options,
                                         std::uint64_t seed, double min_kept) {
  auto slot_of = [&](const Panel& p) { return options.classes.index_of(p.name).value_or(-1); };
  // The panels a part of `s` keeps when group `g` goes, empty when it may not go.
  auto kept_panels = [&](const TrainingSample& s, const std::vector<int>& g) {
    std::set<std::string> kept;
    if (!s.point_slots.defined() || !(s.area > 0) || g.size() < 2) return kept;
    const auto counts = s.tensors.edge_counts.accessor<int64_t, 1>();
    double removed = 0;
    for (int slot : g) {
      if (counts[slot] == 0) return kept;
      removed += s.slot_area[slot].item<double>();
    }
    if (1 - removed / s.area < min_kept) return kept;
    for (const Panel& p : s.truth.panels)
      if (std::find(g.begin(), g.end(), slot_of(p)) == g.end()) kept.insert(p.name);
    const torch::Tensor going = torch::tensor(std::vector<int64_t>(g.begin(), g.end()), torch::kInt64);
    const int64_t points_left = (~torch::isin(s.point_slots, going)).sum().item<int64_t>();
    if (points_left < options.points || !one_piece(s.truth, kept)) kept.clear();
    return kept;
  };
  std::map<std::pair<std::string, size_t>, std::vector<int>> kinds;  // (type, group) -> samples
  for (size_t i = 0; i < samples.size(); ++i)
    for (size_t g = 0; g < groups.groups.size(); ++g)
      if (!kept_panels(samples[i], groups.groups[g]).empty()) kinds[{samples[i].type, g}].push_back(int(i));
  std::vector<TrainingSample> out;
  if (kinds.empty()) return out;
  std::vector<const std::pair<const std::pair<std::string, size_t>, std::vector<int>>*> kind_list;
  for (const auto& entry : kinds) kind_list.push_back(&entry);
  std::mt19937_64 rng(seed);
  for (int k = 0; k < count; ++k) {
    const auto& [kind, members] = *kind_list[std::uniform_int_distribution<size_t>(0, kind_list.size() - 1)(rng)];
    const TrainingSample& s = samples[size_t(members[std::uniform_int_distribution<size_t>(0, members.size() - 1)(rng)])];
    const std::vector<int>& g = groups.groups[kind.second];
    const std::set<std::string> kept = kept_panels(s, g);
    TrainingSample p;
    p.type = "part:" + s.type + "-" + options.classes.name(g.front());
    p.id = p.type + "/" + std::to_string(k) + ":" + s.id;
    p.truth = s.truth;
    p.truth.panel_order.clear();
    p.truth.panels.clear();
    for (const Panel& panel : s.truth.panels)
      if (kept.count(panel.name)) p.truth.panels.push_back(panel);
    p.truth.stitches.clear();
    for (const Stitch& st : s.truth.stitches)
      if (kept.count(st.a.panel) && kept.count(st.b.panel)) p.truth.stitches.push_back(st);
    p.tensors = pattern_to_tensors(p.truth, options.classes, options.max_edges);
    // The area centroid of the mesh left: the whole's moment less the component's.
    const torch::Tensor going = torch::tensor(std::vector<int64_t>(g.begin(), g.end()), torch::kInt64);
    const double removed_area = s.slot_area.index_select(0, going).sum().item<double>();
    const torch::Tensor removed_moment = s.slot_moment.index_select(0, going).sum(0);
    p.area = s.area - removed_area;
    for (int c = 0; c < 3; ++c)
      p.centroid[c] = (s.area * s.centroid[c] - removed_moment[c].item<double>()) / p.area;
    centre_translations(p.tensors, p.centroid);
    const torch::Tensor left = (~torch::isin(s.point_slots, going)).nonzero().squeeze(1);
    const Eigen::Vector3d d = s.centroid - p.centroid;
    p.points = (s.points.index_select(0, left) + torch::tensor({float(d.x()), float(d.y()), float(d.z())})).contiguous();
    p.point_slots = s.point_slots.index_select(0, left);
    p.slot_area = s.slot_area.index_fill(0, going, 0.0);
    p.slot_moment = s.slot_moment.index_fill(0, going, 0.0);
    out.push_back(std::move(p));
  }
  return out;
}

std::vector<std::vector<int>> balanced_batches(const std::vector<TrainingSample>& samples, int batch,
                                               std::mt19937_64& rng) {
  std::map<std::string, std::vector<int>> by_type;
  for (size_t i = 0; i < samples.size(); ++i) by_type[samples[i].type].push_back(int(i));
  std::vector<std::vector<int>> queues;
  for (auto& [type, idx] : by_type) {
    std::shuffle(idx.begin(), idx.end(), rng);
    queues.push_back(idx);
  }
  // Interleave the types, each at a pace proportional to its size, so that every
  // stretch of the order (and so every batch) holds them in proportion.
  std::vector<std::pair<double, int>> keyed;  // (position in its type / type size, sample)
  std::uniform_real_distribution<double> jitter(0.0, 1.0);
  for (const auto& q : queues)
    for (size_t k = 0; k < q.size(); ++k) keyed.emplace_back((double(k) + jitter(rng)) / double(q.size()), q[k]);
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::vector<int>> batches;
  for (size_t i = 0; i < keyed.size(); i += size_t(batch)) {
    std::vector<int> b;
    for (size_t j = i; j < std::min(keyed.size(), i + size_t(batch)); ++j) b.push_back(keyed[j].second);
    batches.push_back(b);
  }
  return batches;
}

torch::Tensor fixed_points(const TrainingSample& sample, int points) {
  if (sample.points.size(0) < points)
    throw std::invalid_argument(sample.id + ": the cloud has " + std::to_string(sample.points.size(0)) +
                                " points, fewer than the " + std::to_string(points) + " asked for");
  return sample.points.narrow(0, 0, points);
}

torch::Tensor batch_points(const std::vector<TrainingSample>& samples, const std::vector<int>& indices,
                           const Standardization& stats, const PointDraw& draw, torch::Tensor* slots) {
  std::vector<torch::Tensor> clouds, drawn_slots;
  for (int i : indices) {
    const TrainingSample& s = samples[size_t(i)];
    if (slots && !s.point_slots.defined())
      throw std::invalid_argument(s.id + ": no point classes (load the samples with DataOptions::point_slots)");
    if (!draw.rng) {
      clouds.push_back(fixed_points(s, draw.points));
      if (slots) drawn_slots.push_back(s.point_slots.narrow(0, 0, draw.points));
      continue;
    }
    const int64_t n = s.points.size(0);
    // A random subset of a uniform sample is a uniform sample: partial Fisher-Yates.
    std::vector<int64_t> order(static_cast<size_t>(n));
    for (int64_t k = 0; k < n; ++k) order[size_t(k)] = k;
    const int64_t take = std::min<int64_t>(n, draw.points);
    for (int64_t k = 0; k < take; ++k) {
      std::uniform_int_distribution<int64_t> pick(k, n - 1);
      std::swap(order[size_t(k)], order[size_t(pick(*draw.rng))]);
    }
    order.resize(size_t(take));
    const torch::Tensor chosen = torch::tensor(order, torch::kInt64);
    torch::Tensor cloud = s.points.index_select(0, chosen);
    if (slots) drawn_slots.push_back(s.point_slots.index_select(0, chosen));
    if (draw.jitter_cm > 0) {
      std::normal_distribution<float> noise(0.f, float(draw.jitter_cm));
      float* p = cloud.data_ptr<float>();
      for (int64_t k = 0; k < cloud.numel(); ++k) p[k] += noise(*draw.rng);
    }
    clouds.push_back(cloud);
  }
  if (slots) *slots = torch::stack(drawn_slots);
  return stats.standardize_points(torch::stack(clouds));
}

std::vector<PatternTensors> batch_tensors(const std::vector<TrainingSample>& samples, const std::vector<int>& indices) {
  std::vector<PatternTensors> out;
  for (int i : indices) out.push_back(samples[size_t(i)].tensors);
  return out;
}

}  // namespace nt::nn
