// SPDX-License-Identifier: BSD-3-Clause
#include "synth/cloth_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace nt::synth {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A grid panel: columns i = 0..nu-1 along s, rows j = 0..nv-1 along t; the
// triangles whose rest centroid `keep` rejects are left out, and so are the
// vertices no kept triangle uses.
struct Grid {
  int nu = 0, nv = 0;
  std::vector<int> vertex;  // (j * nu + i) -> index in the cloth, or -1
  int at(int i, int j) const { return vertex[static_cast<std::size_t>(j) * nu + i]; }
};

// `shape` maps (u, v) in [0, 1]^2 to the rest point (s, t); by default a width x height rectangle.
Grid add_grid(ClothMesh& cloth, double width, double height, double spacing,
              const std::function<bool(double s, double t)>& keep,
              const std::function<Eigen::Vector3d(double s, double t)>& place,
              const std::function<Eigen::Vector2d(double u, double v)>& shape = {}) {
  if (!(spacing > 0) || width < spacing || height < spacing)
    throw std::invalid_argument("cloth shape: size must be at least one spacing (" + std::to_string(spacing) + " cm)");
  Grid g;
  g.nu = static_cast<int>(std::round(width / spacing)) + 1;
  g.nv = static_cast<int>(std::round(height / spacing)) + 1;
  auto rest = [&](int i, int j) {
    const double u = double(i) / (g.nu - 1), v = double(j) / (g.nv - 1);
    return shape ? shape(u, v) : Eigen::Vector2d(-0.5 * width + u * width, v * height);
  };
  std::vector<Eigen::Vector3i> local;
  for (int j = 0; j + 1 < g.nv; ++j)
    for (int i = 0; i + 1 < g.nu; ++i) {
      const int a = j * g.nu + i, b = a + 1, c = a + g.nu, d = c + 1;
      // Alternate the diagonal so the sheet has no preferred shear direction.
      const bool flip = (i + j) % 2 == 1;
      const Eigen::Vector3i t0 = flip ? Eigen::Vector3i(a, b, c) : Eigen::Vector3i(a, b, d);
      const Eigen::Vector3i t1 = flip ? Eigen::Vector3i(b, d, c) : Eigen::Vector3i(a, d, c);
      for (const auto& t : {t0, t1}) {
        Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
        for (int k = 0; k < 3; ++k) centroid += rest(t[k] % g.nu, t[k] / g.nu) / 3;
        if (!keep || keep(centroid.x(), centroid.y())) local.push_back(t);
      }
    }
  g.vertex.assign(static_cast<std::size_t>(g.nu) * g.nv, -1);
  for (const auto& t : local)
    for (int k = 0; k < 3; ++k) g.vertex[t[k]] = 0;
  const Eigen::Index base = cloth.positions.rows();
  Eigen::Index count = base;
  for (auto& v : g.vertex)
    if (v == 0) v = static_cast<int>(count++);
  cloth.positions.conservativeResize(count, 3);
  cloth.rest_positions.conservativeResize(count, 3);
  for (int j = 0; j < g.nv; ++j)
    for (int i = 0; i < g.nu; ++i) {
      const int v = g.at(i, j);
      if (v < 0) continue;
      const Eigen::Vector2d r = rest(i, j);
      cloth.rest_positions.row(v) << r.x(), r.y(), 0;
      cloth.positions.row(v) = place(r.x(), r.y()).transpose();
    }
  const Eigen::Index first_face = cloth.faces.rows();
  cloth.faces.conservativeResize(first_face + static_cast<Eigen::Index>(local.size()), 3);
  for (std::size_t f = 0; f < local.size(); ++f)
    for (int k = 0; k < 3; ++k) cloth.faces(first_face + static_cast<Eigen::Index>(f), k) = g.vertex[local[f][k]];
  return g;
}

// Semi-axes with the given perimeter and ratio a / b.
Eigen::Vector2d ellipse_with_perimeter(double perimeter, double aspect) {
  const double b = perimeter / ellipse_perimeter(aspect, 1.0);
  return {aspect * b, b};
}

// The angle theta of the point (a sin theta, b cos theta) at the given fraction
// of the perimeter from theta = 0, so that cloth placed on the ellipse is not
// stretched where the ellipse is flat.
double ellipse_angle_at(double a, double b, double fraction) {
  constexpr int kSteps = 256;
  std::vector<double> arc(kSteps + 1, 0.0);
  for (int k = 1; k <= kSteps; ++k) {
    const double t = 2 * kPi * (k - 0.5) / kSteps;
    arc[k] = arc[k - 1] + std::hypot(a * std::cos(t), b * std::sin(t)) * 2 * kPi / kSteps;
  }
  const double goal = fraction * arc[kSteps];
  const int k = static_cast<int>(std::upper_bound(arc.begin(), arc.end(), goal) - arc.begin());
  if (k <= 0) return 0;
  if (k > kSteps) return 2 * kPi;
  const double f = (goal - arc[k - 1]) / (arc[k] - arc[k - 1]);
  return 2 * kPi * (k - 1 + f) / kSteps;
}

}  // namespace

double ellipse_perimeter(double a, double b) { return kPi * (3 * (a + b) - std::sqrt((3 * a + b) * (a + 3 * b))); }

ClothMesh sheet(double width_cm, double height_cm, double spacing_cm,
                const std::function<Eigen::Vector3d(const Eigen::Vector3d&)>& place) {
  ClothMesh cloth;
  add_grid(cloth, width_cm, height_cm, spacing_cm, {}, [&](double s, double t) {
    const Eigen::Vector3d r(s, t - 0.5 * height_cm, 0);
    return place ? place(r) : r;
  });
  for (Eigen::Index v = 0; v < cloth.rest_positions.rows(); ++v) cloth.rest_positions(v, 1) -= 0.5 * height_cm;
  return cloth;
}

ClothMesh tube_skirt(const Landmarks& body, double length_cm, double spacing_cm, double gap_cm) {
  const double waist = ellipse_perimeter(body.waist_width / 2, body.waist_depth / 2);
  const double hip = ellipse_perimeter(body.hip_width / 2, body.hip_depth / 2);
  const double top = 0.45 * waist + 0.55 * hip;  // held by the hips, loose at the waist
  const double drop = std::max(body.waist_height - body.hip_height, 1.0);
  const double flare = std::max(0.0, (1.12 * hip + 4 - top) / drop);  // clears the hips by ~2 cm
  const double bottom = top + flare * length_cm;
  const double aspect = body.hip_width / body.hip_depth;
  // Rest: the cone's development, an annular sector (a rectangle without
  // flare), so that the panel lies on the cone without strain.
  const double sector = (bottom - top) / length_cm;       // sector angle
  const double inner = sector > 1e-6 ? top / sector : 0;  // radius of the waist arc
  ClothMesh cloth;
  const Grid g = add_grid(
      cloth, bottom, length_cm, spacing_cm, {},
      [&](double s, double t) {
        // Back from the rest point to (fraction around, distance below the top).
        double u, down;
        if (sector > 1e-6) {
          const double r = std::hypot(s, inner + length_cm - t);
          u = 0.5 + std::atan2(s, inner + length_cm - t) / sector;
          down = r - inner;
        } else {
          u = 0.5 + s / top, down = length_cm - t;
        }
        const double perimeter = top + flare * down;
        // The seam is at the back (angle 0 = -Z); the open gap spreads the panel.
        const Eigen::Vector2d axes = ellipse_with_perimeter(perimeter + gap_cm, aspect);
        const double angle =
            ellipse_angle_at(axes.x(), axes.y(), (0.5 * gap_cm + u * perimeter) / (perimeter + gap_cm));
        const double centre_z =
            body.waist_center_z + (body.hip_center_z - body.waist_center_z) * std::min(1.0, down / drop);
        return Eigen::Vector3d(-axes.x() * std::sin(angle), body.waist_height - down,
                               centre_z - axes.y() * std::cos(angle));
      },
      [&](double u, double v) {
        const double down = (1 - v) * length_cm;
        if (sector <= 1e-6) return Eigen::Vector2d((u - 0.5) * top, length_cm - down);
        const double r = inner + down, phi = (u - 0.5) * sector;
        return Eigen::Vector2d(r * std::sin(phi), inner + length_cm - r * std::cos(phi));
      });
  for (int j = 0; j < g.nv; ++j) cloth.stitches.push_back({g.at(0, j), g.at(g.nu - 1, j)});
  return cloth;
}

ClothMesh two_panel_top(const Landmarks& body, double spacing_cm) {
  // Wrapped on an elliptic cylinder around the bust, 2-3 cm off the body.
  const double a = body.bust_width / 2 + 2, b = body.bust_depth / 2 + 3;
  const double half_round = 0.5 * ellipse_perimeter(a, b);
  const double hem = body.hip_height - 4, top = body.neck_base.y() + 1.5;
  const double height = top - hem;
  const double armhole_y = body.armpit_left.y() - 6 - hem;  // in panel t, below the arm's root
  const double neck_half = 0.25 * body.head_width + 3;
  const double strap_end = std::min(body.shoulder_left.x() - 4, body.armpit_left.x() - 2);
  auto angle_at = [&](double s) { return (s < 0 ? -1 : 1) * ellipse_angle_at(a, b, 0.5 * std::abs(s) / half_round); };
  ClothMesh cloth;
  auto keep = [&](double s, double t) {
    const double x = a * std::sin(std::abs(angle_at(s)));
    if (t > armhole_y && x > strap_end) return false;                                        // armhole
    if (t > height - 8 && std::abs(s) < neck_half + 0.5 * (t - (height - 8))) return false;  // neck scoop
    return true;
  };
  Grid grids[2];
  for (int side = 0; side < 2; ++side) {  // 0 front, 1 back
    const double sign = side == 0 ? 1 : -1;
    grids[side] = add_grid(cloth, half_round, height, spacing_cm, keep, [&](double s, double t) {
      const double angle = angle_at(s);  // -pi/2 .. pi/2 across the panel
      return Eigen::Vector3d(a * std::sin(angle), hem + t, body.bust_center_z + sign * b * std::cos(angle));
    });
  }
  const Grid& f = grids[0];
  const Grid& k = grids[1];
  for (int j = 0; j < f.nv; ++j) {
    // Sides: the outermost columns, up to the armholes.
    for (int i : {0, f.nu - 1})
      if (f.at(i, j) >= 0 && k.at(i, j) >= 0) cloth.stitches.push_back({f.at(i, j), k.at(i, j)});
  }
  // Shoulders: the top row's straps.
  const int top_row = f.nv - 1;
  for (int i = 0; i < f.nu; ++i)
    if (f.at(i, top_row) >= 0 && k.at(i, top_row) >= 0) cloth.stitches.push_back({f.at(i, top_row), k.at(i, top_row)});
  return cloth;
}

}  // namespace nt::synth
