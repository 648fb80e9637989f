// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Where on the body a garment hangs, from its surface alone: the shift that
// brings its points as close to the body as they can come without entering
// it. For a scan in a frame of its own (a scanner's origin), so that a
// predicted pattern can still be sewn and draped on the project's body where
// the garment was worn. A translation only: the scan must be turned Y up,
// facing +Z, and in cm (pcl.align), and made for a body of this size.
//
//   nt::synth::BodyFit fit = nt::synth::fit_on_body(points_cm, body_model().field);
//   // points_cm + fit.shift lies on the body; fit.cost is its mean cost per point
//
// The cost of a point at signed distance d from the body: d where it is
// outside (capped, so that a skirt's flared hem or a hood does not pull the
// garment into the body), and `inside_weight` * |d| where it is inside. A
// garment touches the body where it is held (a waist, shoulders, a crotch),
// and shifted any way from there it either stands off or goes in, so the
// minimum is where it was worn. A coarse grid over the body's bounds on a
// subsample of the points, then a pattern search from the best few on a
// larger one.

#include "synth/collision.hpp"

#include <Eigen/Core>

namespace nt::synth {

struct BodyFitSettings {
  double gap_cap_cm = 6;       // a point farther out than this costs no more
  double inside_weight = 10;   // cost per cm inside the body, against 1 per cm outside
  double grid_cm = 3;          // coarse grid step
  double side_range_cm = 15;   // how far the centroid may lie off the body's centre in X and Z
  double tolerance_cm = 0.1;   // pattern search stops at this step
  int coarse_points = 256;     // subsample for the grid (at most this many, every k-th point)
  int fit_points = 2000;       // subsample for the pattern search: a cloud of 100,000 points fits no better
  int starts = 6;              // best grid cells refined
};

struct BodyFit {
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();  // add to the points
  double cost = 0;                                  // mean cost per point at `shift`
  double inside_share = 0;                          // share of points more than 1 cm inside the body
};

// Throws std::invalid_argument for no points, or a point that is not finite.
BodyFit fit_on_body(const Eigen::MatrixX3f& points, const DistanceField& field, const BodyFitSettings& settings = {});

// The fit's cost and inside share of `points` shifted by `shift`, as fit_on_body measures them.
BodyFit body_fit_at(const Eigen::MatrixX3f& points, const DistanceField& field, const Eigen::Vector3d& shift,
                    const BodyFitSettings& settings = {});

}  // namespace nt::synth
