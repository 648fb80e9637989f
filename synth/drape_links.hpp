// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The distance constraints of the cloth solver (synth/drape.cpp) and their
// projection, the solver's inner loop.
//
// Links are ordered in groups that share no vertex, so the projections of one
// group commute exactly: they may run in any order, or eight at a time. Where
// the CPU has AVX-512 the groups are projected eight links per instruction
// (gathers and scatters); the arithmetic is the scalar loop's, operation for
// operation and without fused multiply-adds (this file is built with
// -ffp-contract=off), so both paths give bit-identical positions.

#include "synth/cloth.hpp"

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <vector>

namespace nt::synth::detail {

using Vec = Eigen::Vector3d;

// A distance constraint with its XPBD weights folded in: one pass per
// substep with the multiplier starting at zero moves a by -ka * C * n and b by
// +kb * C * n, ka = wa / (wa + wb + alpha / dt^2).
struct Link {
  int a, b;
  double rest, ka, kb, inverse_rest2;
};

// Links for `pairs` with inverse masses `w` and compliance over dt^2
// `alpha_tilde`; pairs whose both ends are pinned (zero weight) are dropped.
std::vector<Link> links(const std::vector<ClothConstraints::Pair>& pairs, const std::vector<double>& w, double alpha_tilde);

// Summed in this order in both paths.
inline double squared_length(const Vec& d) { return (d.x() * d.x() + d.y() * d.y()) + d.z() * d.z(); }

// Moves the ends of `l` to `rest` apart (only closer, if pull_only).
inline void project(std::vector<Vec>& x, const Link& l, double rest, bool pull_only) {
  Vec d = x[l.a] - x[l.b];
  const double length2 = squared_length(d);
  if (length2 < 1e-24) return;
  if (rest == 0) {  // a seam after its ramp: C / length = length / length = 1 exactly, no square root needed
    x[l.a] -= l.ka * d;
    x[l.b] += l.kb * d;
    return;
  }
  const double length = std::sqrt(length2);
  const double c = length - rest;
  if (pull_only && c <= 0) return;
  d *= c / length;
  x[l.a] -= l.ka * d;
  x[l.b] += l.kb * d;
}

// Near the rest length (within 20 %) C / length is replaced by its first-order
// form (length^2 / rest^2 - 1) / 2, which has the same zero and needs no
// square root or division: the scalar loop is bound by their latency.
constexpr double kNearLow = 0.64, kNearHigh = 1.44;

inline void project_near_rest(std::vector<Vec>& x, const Link& l) {
  Vec d = x[l.a] - x[l.b];
  const double t = squared_length(d) * l.inverse_rest2;
  if (t < kNearLow || t > kNearHigh) return project(x, l, l.rest, false);
  d *= 0.5 * (t - 1);
  x[l.a] -= l.ka * d;
  x[l.b] += l.kb * d;
}

// Links in groups that share no vertex (greedy colouring, each group in mesh
// order): consecutive projections do not wait on each other's stores, and a
// group can be projected eight at a time. Also kept as columns for that.
class LinkGroups {
 public:
  LinkGroups() = default;
  LinkGroups(const std::vector<Link>& links, std::size_t vertex_count);

  // One pass over every link, each near its rest length, the groups in order
  // or in reverse; `simd` uses AVX-512 where the CPU has it (same result).
  void project_all(std::vector<Vec>& x, bool backward, bool simd) const;

  std::size_t size() const { return links_.size(); }

 private:
  void project_group_scalar(std::vector<Vec>& x, std::size_t begin, std::size_t end) const;
  void project_group_avx512(double* x, std::size_t begin, std::size_t end) const;

  std::vector<Link> links_;             // group after group
  std::vector<std::size_t> group_end_;  // one past each group's last link
  // Columns of links_, padded by 8 so that a group's last block of 8 can be
  // loaded whole; a3 and b3 are the ends' offsets in the coordinate array.
  std::vector<int> a3_, b3_;
  std::vector<double> rest_, ka_, kb_, inverse_rest2_;
};

// Whether this CPU runs the AVX-512 projections.
bool simd_projections_available();

}  // namespace nt::synth::detail
