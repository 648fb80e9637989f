// SPDX-License-Identifier: BSD-3-Clause
#include "synth/collision.hpp"

#include "garment/atomic_file.hpp"
#include "garment/errors.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

namespace nt::synth {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using TriangleList = std::vector<Kernel::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleList::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

constexpr int kCoarse = 4;  // coarse grid spacing, in fine cells
constexpr char kMagic[8] = {'N', 'T', 'S', 'D', 'F', '0', '0', '1'};

// Winding-number votes: for each grid line along `axis`, the signed crossings
// of the mesh; a node is inside on that axis when the crossings beyond it sum
// to a positive number (outward faces count +1 when the line leaves through them).
void vote_inside(const Vertices& v, const Triangles& f, const Eigen::Vector3d& origin, double h,
                 const Eigen::Vector3i& n, int axis, std::vector<std::uint8_t>& votes) {
  const int b = (axis + 1) % 3, c = (axis + 2) % 3;
  // Lines sit a tiny, irrational fraction off the nodes' grid so that no line
  // runs exactly through a mesh vertex or edge.
  const double eb = 1.3e-6 * std::sqrt(2.0) * h, ec = 0.7e-6 * std::sqrt(3.0) * h;
  std::vector<std::vector<std::pair<double, int>>> lines(static_cast<std::size_t>(n[b]) * n[c]);
  for (Eigen::Index t = 0; t < f.rows(); ++t) {
    const Eigen::Vector3d p0 = v.row(f(t, 0)), p1 = v.row(f(t, 1)), p2 = v.row(f(t, 2));
    const double normal_a = (p1 - p0).cross(p2 - p0)[axis];
    if (normal_a == 0) continue;
    const int sign = normal_a > 0 ? 1 : -1;
    const double lo_b = std::min({p0[b], p1[b], p2[b]}), hi_b = std::max({p0[b], p1[b], p2[b]});
    const double lo_c = std::min({p0[c], p1[c], p2[c]}), hi_c = std::max({p0[c], p1[c], p2[c]});
    const int jb0 = std::max(0, static_cast<int>(std::ceil((lo_b - origin[b] - eb) / h)));
    const int jb1 = std::min(n[b] - 1, static_cast<int>(std::floor((hi_b - origin[b] - eb) / h)));
    const int jc0 = std::max(0, static_cast<int>(std::ceil((lo_c - origin[c] - ec) / h)));
    const int jc1 = std::min(n[c] - 1, static_cast<int>(std::floor((hi_c - origin[c] - ec) / h)));
    for (int jc = jc0; jc <= jc1; ++jc)
      for (int jb = jb0; jb <= jb1; ++jb) {
        const double qb = origin[b] + jb * h + eb, qc = origin[c] + jc * h + ec;
        // 2D barycentric coordinates of the line in the triangle's projection.
        const double d = (p1[b] - p0[b]) * (p2[c] - p0[c]) - (p2[b] - p0[b]) * (p1[c] - p0[c]);
        const double w1 = ((qb - p0[b]) * (p2[c] - p0[c]) - (p2[b] - p0[b]) * (qc - p0[c])) / d;
        const double w2 = ((p1[b] - p0[b]) * (qc - p0[c]) - (qb - p0[b]) * (p1[c] - p0[c])) / d;
        if (w1 < 0 || w2 < 0 || w1 + w2 > 1) continue;
        const double at = p0[axis] + w1 * (p1[axis] - p0[axis]) + w2 * (p2[axis] - p0[axis]);
        lines[static_cast<std::size_t>(jc) * n[b] + jb].emplace_back(at, sign);
      }
  }
  for (int jc = 0; jc < n[c]; ++jc)
    for (int jb = 0; jb < n[b]; ++jb) {
      auto& crossings = lines[static_cast<std::size_t>(jc) * n[b] + jb];
      std::sort(crossings.begin(), crossings.end());
      int winding = 0;
      std::size_t next = crossings.size();
      for (int i = n[axis] - 1; i >= 0; --i) {
        const double x = origin[axis] + i * h;
        while (next > 0 && crossings[next - 1].first > x) winding += crossings[--next].second;
        if (winding > 0) {
          Eigen::Vector3i ijk;
          ijk[axis] = i, ijk[b] = jb, ijk[c] = jc;
          ++votes[(static_cast<std::size_t>(ijk.z()) * n.y() + ijk.y()) * n.x() + ijk.x()];
        }
      }
    }
}

std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t hash) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) hash = (hash ^ bytes[i]) * 1099511628211ULL;
  return hash;
}

}  // namespace

DistanceField DistanceField::build(const Vertices& vertices, const Triangles& faces,
                                   const DistanceFieldSettings& settings) {
  if (vertices.rows() < 4 || faces.rows() < 4) throw std::invalid_argument("DistanceField::build: the mesh is empty");
  if (!(settings.spacing_cm > 0) || settings.margin_cm < 0)
    throw std::invalid_argument("DistanceField::build: spacing_cm must be > 0 and margin_cm >= 0");
  const auto start = std::chrono::steady_clock::now();
  DistanceField field;
  field.mesh_bounds_ = bounds(vertices);
  field.h_ = settings.spacing_cm;
  field.origin_ = field.mesh_bounds_.row(0).transpose() - Eigen::Vector3d::Constant(settings.margin_cm);
  const Eigen::Vector3d extent = (field.mesh_bounds_.row(1) - field.mesh_bounds_.row(0)).transpose() +
                                 Eigen::Vector3d::Constant(2 * settings.margin_cm);
  // Whole coarse cells, so that the coarse grid covers the fine one exactly.
  for (int a = 0; a < 3; ++a) field.n_[a] = kCoarse * static_cast<int>(std::ceil(extent[a] / (kCoarse * field.h_))) + 1;
  const Eigen::Vector3i n = field.n_;
  const std::size_t total = static_cast<std::size_t>(n.x()) * n.y() * n.z();

  std::vector<std::uint8_t> votes(total, 0);
  for (int axis = 0; axis < 3; ++axis) vote_inside(vertices, faces, field.origin_, field.h_, n, axis, votes);

  TriangleList triangles;
  triangles.reserve(static_cast<std::size_t>(faces.rows()));
  auto point = [&](int v) { return Kernel::Point_3(vertices(v, 0), vertices(v, 1), vertices(v, 2)); };
  for (Eigen::Index t = 0; t < faces.rows(); ++t)
    triangles.emplace_back(point(faces(t, 0)), point(faces(t, 1)), point(faces(t, 2)));
  Tree tree(triangles.begin(), triangles.end());
  tree.accelerate_distance_queries();

  const Eigen::Vector3i nc = (n - Eigen::Vector3i::Ones()) / kCoarse + Eigen::Vector3i::Ones();
  std::vector<double> coarse(static_cast<std::size_t>(nc.x()) * nc.y() * nc.z());
  Kernel::Point_3 hint = triangles.front().vertex(0);
  const double hc = kCoarse * field.h_;
  for (int k = 0; k < nc.z(); ++k)
    for (int j = 0; j < nc.y(); ++j)
      for (int i = 0; i < nc.x(); ++i) {
        const Kernel::Point_3 q(field.origin_.x() + i * hc, field.origin_.y() + j * hc, field.origin_.z() + k * hc);
        hint = tree.closest_point(q, hint);
        coarse[(static_cast<std::size_t>(k) * nc.y() + j) * nc.x() + i] = std::sqrt(CGAL::squared_distance(q, hint));
      }

  field.values_.resize(total);
  for (int k = 0; k < n.z(); ++k)
    for (int j = 0; j < n.y(); ++j)
      for (int i = 0; i < n.x(); ++i) {
        // Coarse estimate by trilinear interpolation; exact where it is near the surface.
        const int ci = std::min(i / kCoarse, nc.x() - 2), cj = std::min(j / kCoarse, nc.y() - 2),
                  ck = std::min(k / kCoarse, nc.z() - 2);
        const double fx = double(i - ci * kCoarse) / kCoarse, fy = double(j - cj * kCoarse) / kCoarse,
                     fz = double(k - ck * kCoarse) / kCoarse;
        auto c = [&](int di, int dj, int dk) {
          return coarse[(static_cast<std::size_t>(ck + dk) * nc.y() + cj + dj) * nc.x() + ci + di];
        };
        double d = (1 - fz) * ((1 - fy) * ((1 - fx) * c(0, 0, 0) + fx * c(1, 0, 0)) +
                               fy * ((1 - fx) * c(0, 1, 0) + fx * c(1, 1, 0))) +
                   fz * ((1 - fy) * ((1 - fx) * c(0, 0, 1) + fx * c(1, 0, 1)) +
                         fy * ((1 - fx) * c(0, 1, 1) + fx * c(1, 1, 1)));
        if (d < settings.exact_band_cm) {
          const Kernel::Point_3 q(field.origin_.x() + i * field.h_, field.origin_.y() + j * field.h_,
                                  field.origin_.z() + k * field.h_);
          hint = tree.closest_point(q, hint);
          d = std::sqrt(CGAL::squared_distance(q, hint));
        }
        const std::size_t index = (static_cast<std::size_t>(k) * n.y() + j) * n.x() + i;
        field.values_[index] = static_cast<float>(votes[index] >= 2 ? -d : d);
      }
  field.build_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return field;
}

DistanceField DistanceField::build_cached(const Vertices& vertices, const Triangles& faces,
                                          const std::filesystem::path& cache_dir,
                                          const DistanceFieldSettings& settings) {
  std::uint64_t hash = 1469598103934665603ULL;
  hash = fnv1a(kMagic, sizeof kMagic, hash);
  hash = fnv1a(vertices.data(), sizeof(double) * static_cast<std::size_t>(vertices.size()), hash);
  hash = fnv1a(faces.data(), sizeof(int) * static_cast<std::size_t>(faces.size()), hash);
  const double keys[3] = {settings.spacing_cm, settings.margin_cm, settings.exact_band_cm};
  hash = fnv1a(keys, sizeof keys, hash);
  std::ostringstream name;
  name << "sdf_" << std::hex << hash << ".bin";
  const std::filesystem::path file = cache_dir / name.str();
  if (std::filesystem::exists(file)) return load(file);
  DistanceField field = build(vertices, faces, settings);
  std::filesystem::create_directories(cache_dir);
  field.save(file);
  return field;
}

double DistanceField::distance(const Eigen::Vector3d& p) const {
  return sample(p, nullptr, -std::numeric_limits<double>::infinity());
}

double DistanceField::distance(const Eigen::Vector3d& p, Eigen::Vector3d& gradient) const {
  return sample(p, &gradient, std::numeric_limits<double>::infinity());
}

double DistanceField::distance_within(const Eigen::Vector3d& p, double limit, Eigen::Vector3d& gradient) const {
  return sample(p, &gradient, limit);
}

double DistanceField::sample(const Eigen::Vector3d& p, Eigen::Vector3d* gradient, double gradient_below) const {
  // Outside the grid: the clamped point's value plus the distance to the grid.
  Eigen::Vector3d q = (p - origin_) / h_;
  Eigen::Vector3d clamped;
  int cell[3];
  double t[3];
  for (int a = 0; a < 3; ++a) {
    clamped[a] = std::clamp(q[a], 0.0, double(n_[a] - 1));
    cell[a] = std::min(static_cast<int>(clamped[a]), n_[a] - 2);
    t[a] = clamped[a] - cell[a];
  }
  const std::size_t sx = 1, sy = static_cast<std::size_t>(n_.x()), sz = sy * static_cast<std::size_t>(n_.y());
  const float* c = values_.data() + cell[2] * sz + cell[1] * sy + cell[0];
  const double c000 = c[0], c100 = c[sx], c010 = c[sy], c110 = c[sy + sx];
  const double c001 = c[sz], c101 = c[sz + sx], c011 = c[sz + sy], c111 = c[sz + sy + sx];
  const double x0 = c000 + t[0] * (c100 - c000), x1 = c010 + t[0] * (c110 - c010);
  const double x2 = c001 + t[0] * (c101 - c001), x3 = c011 + t[0] * (c111 - c011);
  const double y0 = x0 + t[1] * (x1 - x0), y1 = x2 + t[1] * (x3 - x2);
  double d = y0 + t[2] * (y1 - y0);
  // Inside the grid (nearly always) no square root: it is on the cloth
  // solver's critical path.
  const Eigen::Vector3d away = (q - clamped) * h_;
  const double outside2 = away.squaredNorm();
  if (outside2 > 0) d += std::sqrt(outside2);
  // The gradient only where it is asked for: the cloth solver needs it only
  // where a vertex touches.
  if (!gradient || d >= gradient_below) return d;
  Eigen::Vector3d& g = *gradient;
  if (outside2 > 0) {
    g = away;
  } else {
    const double dx0 = c100 - c000, dx1 = c110 - c010, dx2 = c101 - c001, dx3 = c111 - c011;
    g = Eigen::Vector3d((1 - t[2]) * (dx0 + t[1] * (dx1 - dx0)) + t[2] * (dx2 + t[1] * (dx3 - dx2)),
                        (1 - t[2]) * (x1 - x0) + t[2] * (x3 - x2), y1 - y0);
  }
  const double norm = g.norm();
  g = norm > 1e-12 ? Eigen::Vector3d(g / norm) : Eigen::Vector3d::UnitY();
  return d;
}

void DistanceField::save(const std::filesystem::path& file) const {
  std::string out(kMagic, sizeof kMagic);
  auto put = [&](const void* data, std::size_t size) { out.append(static_cast<const char*>(data), size); };
  put(origin_.data(), 3 * sizeof(double));
  put(&h_, sizeof h_);
  put(n_.data(), 3 * sizeof(int));
  put(mesh_bounds_.data(), 6 * sizeof(double));
  put(values_.data(), values_.size() * sizeof(float));
  write_file_atomic(file, out);
}

DistanceField DistanceField::load(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FileError(file.string() + ": cannot open distance field");
  char magic[sizeof kMagic];
  DistanceField field;
  auto get = [&](void* data, std::size_t size) {
    in.read(static_cast<char*>(data), static_cast<std::streamsize>(size));
  };
  get(magic, sizeof magic);
  if (!in || std::memcmp(magic, kMagic, sizeof kMagic) != 0)
    throw FileError(file.string() + ": not a distance field file of this version");
  get(field.origin_.data(), 3 * sizeof(double));
  get(&field.h_, sizeof field.h_);
  get(field.n_.data(), 3 * sizeof(int));
  get(field.mesh_bounds_.data(), 6 * sizeof(double));
  if (!in || field.n_.minCoeff() < 2 || field.n_.cast<double>().prod() > 1e9)
    throw FileError(file.string() + ": distance field header is damaged");
  field.values_.resize(static_cast<std::size_t>(field.n_.x()) * field.n_.y() * field.n_.z());
  get(field.values_.data(), field.values_.size() * sizeof(float));
  if (!in) throw FileError(file.string() + ": distance field is truncated");
  return field;
}

}  // namespace nt::synth
