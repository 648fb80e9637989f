// SPDX-License-Identifier: BSD-3-Clause
#include "synth/body_fit.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <vector>

namespace nt::synth {
namespace {

// Mean cost and inside share of `points` shifted by `shift`.
BodyFit evaluate(const Eigen::MatrixX3d& points, const DistanceField& field, const Eigen::Vector3d& shift,
                 const BodyFitSettings& s) {
  double sum = 0;
  Eigen::Index inside = 0;
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const double d = field.distance(points.row(i).transpose() + shift);
    sum += d >= 0 ? std::min(d, s.gap_cap_cm) : -d * s.inside_weight;
    inside += d < -1;
  }
  const double n = static_cast<double>(points.rows());
  return {shift, sum / n, static_cast<double>(inside) / n};
}

Eigen::MatrixX3d checked(const Eigen::MatrixX3f& points) {
  if (points.rows() == 0) throw std::invalid_argument("fit on the body: no points");
  if (!points.allFinite()) throw std::invalid_argument("fit on the body: a point is not finite");
  return points.cast<double>();
}

// At most `count` of `points`, evenly: every k-th.
Eigen::MatrixX3d thinned(const Eigen::MatrixX3d& points, int count) {
  const Eigen::Index n = std::max(1, count);
  if (points.rows() <= n) return points;
  const Eigen::Index k = (points.rows() + n - 1) / n;
  Eigen::MatrixX3d every((points.rows() + k - 1) / k, 3);
  for (Eigen::Index i = 0; i < every.rows(); ++i) every.row(i) = points.row(i * k);
  return every;
}

struct Cell {
  Eigen::Vector3d shift;
  double cost;
};

}  // namespace

BodyFit body_fit_at(const Eigen::MatrixX3f& points, const DistanceField& field, const Eigen::Vector3d& shift,
                    const BodyFitSettings& settings) {
  return evaluate(thinned(checked(points), settings.fit_points), field, shift, settings);
}

BodyFit fit_on_body(const Eigen::MatrixX3f& points, const DistanceField& field, const BodyFitSettings& settings) {
  const Eigen::MatrixX3d all = thinned(checked(points), settings.fit_points);
  const Eigen::RowVector3d centroid = all.colwise().mean();
  const Eigen::MatrixX3d coarse = thinned(all, settings.coarse_points);

  // Shifts that put the centroid anywhere within the body's height, and near
  // its middle across and front to back.
  const Eigen::Matrix<double, 2, 3>& bounds = field.mesh_bounds();
  const Eigen::RowVector3d middle = 0.5 * (bounds.row(0) + bounds.row(1));
  const double g = settings.grid_cm;
  std::vector<Cell> cells;
  for (double y = bounds(0, 1); y <= bounds(1, 1); y += g)
    for (double x = middle.x() - settings.side_range_cm; x <= middle.x() + settings.side_range_cm + 1e-9; x += g)
      for (double z = middle.z() - settings.side_range_cm; z <= middle.z() + settings.side_range_cm + 1e-9; z += g) {
        const Eigen::Vector3d shift = Eigen::Vector3d(x, y, z) - centroid.transpose();
        cells.push_back({shift, evaluate(coarse, field, shift, settings).cost});
      }
  std::sort(cells.begin(), cells.end(), [](const Cell& a, const Cell& b) { return a.cost < b.cost; });

  // The best cells at least two steps apart, each refined on the larger subsample.
  std::vector<Cell> starts;
  for (const Cell& c : cells) {
    if (static_cast<int>(starts.size()) >= settings.starts) break;
    const bool near = std::any_of(starts.begin(), starts.end(), [&](const Cell& s) {
      return (s.shift - c.shift).cwiseAbs().maxCoeff() < 2 * g - 1e-9;
    });
    if (!near) starts.push_back(c);
  }
  Cell best{Eigen::Vector3d::Zero(), std::numeric_limits<double>::infinity()};
  for (Cell c : starts) {
    c.cost = evaluate(all, field, c.shift, settings).cost;
    for (double s = g / 2; s >= settings.tolerance_cm; s /= 2) {
      bool moved = true;
      while (moved) {
        moved = false;
        for (int axis = 0; axis < 3; ++axis)
          for (double sign : {-1.0, 1.0}) {
            Eigen::Vector3d trial = c.shift;
            trial[axis] += sign * s;
            const double cost = evaluate(all, field, trial, settings).cost;
            if (cost < c.cost - 1e-12) {
              c = {trial, cost};
              moved = true;
            }
          }
      }
    }
    if (c.cost < best.cost) best = c;
  }
  return evaluate(all, field, best.shift, settings);
}

}  // namespace nt::synth
