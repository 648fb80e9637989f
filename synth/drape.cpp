// SPDX-License-Identifier: BSD-3-Clause
#include "synth/drape.hpp"

#include "synth/drape_links.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace nt::synth {
namespace {

using detail::Link;
using detail::LinkGroups;
using detail::project;
using detail::Vec;

void check_settings(const DrapeSettings& s) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("drape settings: ") + what);
  };
  require(s.frame_s > 0 && s.substeps >= 1 && s.max_frames >= 1, "frame_s > 0, substeps >= 1, max_frames >= 1");
  require(s.stretch_iterations >= 1, "stretch_iterations >= 1");
  require(s.sew_max_s >= 0 && s.sewn_gap_cm > 0, "sew_max_s >= 0, sewn_gap_cm > 0");
  require(s.density_g_per_cm2 > 0, "density_g_per_cm2 > 0");
  require(s.stretch_compliance >= 0 && s.bend_compliance >= 0, "compliances >= 0");
  require(s.thickness_cm >= 0 && s.friction >= 0 && s.damping_per_s >= 0, "thickness, friction, damping >= 0");
}

// The cloth's state while it drapes: positions, velocities, the constraints
// with their weights, and the collider.
class Simulation {
 public:
  Simulation(const ClothMesh& cloth, const DistanceField& collider, const DrapeSettings& settings)
      : cloth_(cloth),
        collider_(collider),
        s_(settings),
        constraints_(build_constraints(cloth, settings.density_g_per_cm2)),
        n_(static_cast<std::size_t>(cloth.positions.rows())),
        x_(n_),
        previous_(n_),
        v_(n_, Vec::Zero()),
        w_(n_),
        clearance_(n_, -1),
        h_(settings.frame_s / settings.substeps) {
    for (std::size_t i = 0; i < n_; ++i) {
      x_[i] = cloth.positions.row(static_cast<Eigen::Index>(i)).transpose();
      w_[i] = constraints_.mass[i] > 0 ? 1 / constraints_.mass[i] : 0;
    }
    stretch_ = LinkGroups(detail::links(constraints_.stretch, w_, s_.stretch_compliance / (h_ * h_)), n_);
    bend_ = LinkGroups(detail::links(constraints_.bend, w_, s_.bend_compliance / (h_ * h_)), n_);
    std::vector<ClothConstraints::Pair> stitch_pairs;
    for (const auto& [a, b] : cloth.stitches) stitch_pairs.push_back({a, b, (x_[a] - x_[b]).norm()});
    stitches_ = detail::links(stitch_pairs, w_, 0);
    for (const Vec& p : x_) initial_top_ = std::max(initial_top_, p.y()), initial_y_.push_back(p.y());
  }

  // Before the dynamics: rigid stretch, bending and collision on positions
  // only, so that strain or overlap in the placement does not become velocity.
  void relax() {
    const LinkGroups rigid_stretch(detail::links(constraints_.stretch, w_, 0), n_);
    for (int k = 0; k < s_.relax_iterations; ++k) {
      previous_ = x_;
      rigid_stretch.project_all(x_, k % 2 == 1, s_.simd);
      bend_.project_all(x_, false, s_.simd);
      collide(previous_, s_.friction);
    }
  }

  // Sewing first, without gravity and friction: the panels wrap around the
  // body as the seams pull them together, instead of hanging from the first
  // seam that closes and dragging the others open, or sticking to the body
  // halfway. Gravity fades in once every seam is closed (or sew_max_s is up).
  // Frames until the cloth is at rest or max_frames.
  void run(DrapeResult& result) {
    const int sew_max_frames = static_cast<int>(std::ceil(s_.sew_max_s / s_.frame_s));
    int sewn_frame = cloth_.stitches.empty() ? 0 : -1;  // the first frame with gravity
    // Motion is measured over the last two frames: a vertex that flips
    // between two places from frame to frame (held between a seam and the
    // body, as at a jumpsuit's crotch) is at rest. Measured frame by frame it
    // kept about one jumpsuit in three draping until max_frames.
    std::vector<Vec> frame_start = x_, previous_frame_start = x_;
    for (int frame = 0; frame < s_.max_frames; ++frame) {
      std::swap(previous_frame_start, frame_start);
      frame_start = x_;
      if (sewn_frame < 0 && frame > 0 && (frame >= sew_max_frames || largest_gap() < s_.sewn_gap_cm))
        sewn_frame = frame;
      const bool sewing = sewn_frame < 0;
      for (int sub = 0; sub < s_.substeps; ++sub) substep(sewing);
      result.frames = frame + 1;
      const std::size_t moving =
          frame_motion(frame == 0 ? frame_start : previous_frame_start, frame == 0 ? 1 : 2, result);
      if (!std::isfinite(result.max_speed_cm_s)) break;
      // At rest only with gravity fully on and the seams closed: a garment
      // held still by a seam stuck open is not done.
      const int gravity_frames = static_cast<int>(std::ceil(s_.gravity_ramp_s / s_.frame_s));
      if (sewn_frame >= 0 && frame >= sewn_frame + gravity_frames + s_.min_frames &&
          double(moving) <= s_.rest_moving_fraction * double(n_) && result.max_speed_cm_s < s_.rest_max_speed_cm_s &&
          largest_gap() <= s_.max_stitch_gap_cm) {
        result.at_rest = true;
        break;
      }
    }
    result.substeps = result.frames * s_.substeps;
    result.sewing_frames = sewn_frame < 0 ? result.frames : sewn_frame;
  }

  // What the gates look at, measured on the final positions.
  void measure(DrapeResult& result) const {
    result.positions.resize(static_cast<Eigen::Index>(n_), 3);
    Vec lo = Vec::Constant(1e30), hi = Vec::Constant(-1e30);
    int deep = 0;
    for (std::size_t i = 0; i < n_; ++i) {
      result.positions.row(static_cast<Eigen::Index>(i)) = x_[i].transpose();
      result.finite &= x_[i].allFinite();
      if (!x_[i].allFinite()) continue;
      lo = lo.cwiseMin(x_[i]), hi = hi.cwiseMax(x_[i]);
      if (collider_.distance(x_[i]) < -s_.penetration_depth_cm) ++deep;
    }
    result.penetrating_fraction = double(deep) / double(n_);
    for (std::size_t k = 0; k < cloth_.stitches.size(); ++k) {
      const double gap = (x_[cloth_.stitches[k][0]] - x_[cloth_.stitches[k][1]]).norm();
      if (gap > result.max_stitch_gap_cm) result.max_stitch_gap_cm = gap, result.widest_stitch = static_cast<int>(k);
    }
    for (const auto& e : constraints_.stretch) {
      const double strain = (x_[e.a] - x_[e.b]).norm() / e.rest - 1;
      result.max_stretch = std::max(result.max_stretch, strain);
      result.mean_strain += std::abs(strain) / static_cast<double>(constraints_.stretch.size());
    }
    result.top_sink_cm = initial_top_ - hi.y();
    std::vector<double> sink(n_);
    for (std::size_t i = 0; i < n_; ++i) sink[i] = initial_y_[i] - x_[i].y();
    if (n_ > 0) {
      std::nth_element(sink.begin(), sink.begin() + std::ptrdiff_t(n_ / 2), sink.end());
      result.median_sink_cm = sink[n_ / 2];
    }
    result.lowest_y_cm = lo.y();
    const auto& body = collider_.mesh_bounds();
    result.fell = lo.y() < body(0, 1) + 1;
    result.left_bounds = (lo.array() < body.row(0).transpose().array() - s_.bounds_slack_cm).any() ||
                         (hi.array() > body.row(1).transpose().array() + s_.bounds_slack_cm).any();
  }

 private:
  // One substep: the last one's velocities from its positions, gravity
  // (ramped in after sewing), stretch with the seams pulling each pair no
  // farther apart than a shrinking fraction of its start distance, bending,
  // collision.
  void substep(bool sewing) {
    time_ += h_;
    if (!sewing) gravity_time_ += h_;
    const double g = s_.gravity_cm_s2 * std::min(1.0, gravity_time_ / std::max(s_.gravity_ramp_s, 1e-9));
    const Vec gravity_step(0, -g * h_, 0);
    const double decay = std::exp(-s_.damping_per_s * h_);
    // The velocities of the last substep are taken from its positions here,
    // in the same pass as this one's prediction: one pass over the vertices
    // instead of two.
    const double inverse_h = 1 / h_, max_speed2 = s_.max_speed_cm_s * s_.max_speed_cm_s;
    for (std::size_t i = 0; i < n_; ++i) {
      if (velocities_pending_) {
        v_[i] = (x_[i] - previous_[i]) * inverse_h;
        const double speed2 = v_[i].squaredNorm();
        if (speed2 > max_speed2) v_[i] *= std::sqrt(max_speed2 / speed2);
      }
      v_[i] = (v_[i] + gravity_step) * decay;
      previous_[i] = x_[i];
      x_[i] += h_ * v_[i];
    }
    velocities_pending_ = true;
    const double closing = std::max(0.0, 1 - time_ / std::max(s_.stitch_ramp_s, 1e-9));
    for (int k = 0; k < s_.stretch_iterations; ++k) {
      // The same order every substep: alternating it between substeps resonates.
      stretch_.project_all(x_, k % 2 == 1, s_.simd);
      for (const Link& st : stitches_) project(x_, st, closing * st.rest, true);
    }
    bend_.project_all(x_, false, s_.simd);
    collide(previous_, sewing ? 0.0 : s_.friction);
    // The seams have the last word: where the body pinches them (armpits,
    // crotch) collision alone would hold a pair apart by twice the thickness.
    for (const Link& st : stitches_) project(x_, st, closing * st.rest, true);
    // The velocities, (x - previous) / h clamped to max_speed, follow at the
    // start of the next substep.
  }

  // Speed over whole frames since `start`, `frames` ago (a vertex jittering
  // between a stitch and the body in place is at rest) into `result`; returns
  // how many vertices moved faster than the rest speed.
  std::size_t frame_motion(const std::vector<Vec>& start, int frames, DrapeResult& result) const {
    double frame_speed2 = 0;
    const double span_s = frames * s_.frame_s;
    const double rest_move2 = std::pow(s_.rest_speed_cm_s * span_s, 2);
    std::size_t moving = 0;
    for (std::size_t i = 0; i < n_; ++i) {
      const double moved2 = (x_[i] - start[i]).squaredNorm();
      if (moved2 > frame_speed2) frame_speed2 = moved2, result.fastest_vertex = static_cast<int>(i);
      moving += moved2 >= rest_move2;
    }
    frame_speed2 /= span_s * span_s;
    result.max_speed_cm_s = std::sqrt(frame_speed2);
    return moving;
  }

  // Collision: out to the thickness along the field's normal; friction
  // removes the tangential motion since `from` (static while it is within
  // friction x push, kinetic beyond). The interpolated field changes by at
  // most the L1 length of a step (its gradient's components are at most 1),
  // so a vertex whose last distance exceeds the thickness by more than it has
  // moved since cannot touch and is skipped.
  void collide(const std::vector<Vec>& from, double friction) {
    for (std::size_t i = 0; i < n_; ++i) {
      clearance_[i] -= (x_[i] - from[i]).cwiseAbs().sum();
      if (clearance_[i] > 0) continue;
      Vec normal;
      const double d = collider_.distance_within(x_[i], s_.thickness_cm, normal);
      clearance_[i] = d - s_.thickness_cm;
      if (d >= s_.thickness_cm) continue;
      const double push = s_.thickness_cm - d;
      x_[i] += push * normal;
      const Vec moved = x_[i] - from[i];
      const Vec tangential = moved - moved.dot(normal) * normal;
      const double slide = tangential.norm();
      const double limit = friction * push;
      x_[i] -= slide <= limit ? tangential : Vec(tangential * (limit / slide));
      clearance_[i] = 0;
    }
  }

  double largest_gap() const {
    double gap2 = 0;
    for (const auto& [a, b] : cloth_.stitches) gap2 = std::max(gap2, (x_[a] - x_[b]).squaredNorm());
    return std::sqrt(gap2);
  }

  const ClothMesh& cloth_;
  const DistanceField& collider_;
  const DrapeSettings& s_;
  const ClothConstraints constraints_;
  const std::size_t n_;
  std::vector<Vec> x_, previous_, v_;
  std::vector<double> w_, clearance_;
  const double h_;  // substep, s
  LinkGroups stretch_, bend_;
  std::vector<Link> stitches_;
  std::vector<double> initial_y_;  // as placed
  double initial_top_ = -1e30, time_ = 0, gravity_time_ = 0;
  bool velocities_pending_ = false;  // the last substep's velocities are still to be taken from its positions
};

}  // namespace

void apply_gates(DrapeResult& result, const DrapeSettings& settings, const std::vector<std::string>& stitch_labels) {
  // Slid down: the garment as a whole (its median vertex), not a part that
  // folds over (a hood falling onto the back drops its top 30 to 40 cm).
  result.on_body =
      result.finite && !result.fell && !result.left_bounds && result.median_sink_cm <= settings.max_sink_cm;
  std::ostringstream why;
  if (!result.finite) why << "positions are not finite; ";
  if (result.max_stitch_gap_cm > settings.max_stitch_gap_cm) {
    why << "stitch gap " << result.max_stitch_gap_cm << " cm > " << settings.max_stitch_gap_cm << " cm";
    if (result.widest_stitch >= 0 && static_cast<std::size_t>(result.widest_stitch) < stitch_labels.size())
      why << " (widest at " << stitch_labels[static_cast<std::size_t>(result.widest_stitch)] << ")";
    why << "; ";
  }
  if (result.penetrating_fraction > settings.max_penetrating_fraction)
    why << 100 * result.penetrating_fraction << " % of vertices more than " << settings.penetration_depth_cm
        << " cm inside the body > " << 100 * settings.max_penetrating_fraction << " %; ";
  if (result.finite && result.fell) why << "the garment fell to the floor (lowest y " << result.lowest_y_cm << " cm); ";
  if (result.finite && result.left_bounds)
    why << "the garment left the body's bounding box by more than " << settings.bounds_slack_cm << " cm; ";
  if (result.finite && result.median_sink_cm > settings.max_sink_cm)
    why << "the garment slid down " << result.median_sink_cm << " cm (its median vertex) > " << settings.max_sink_cm
        << " cm; ";
  result.failure = why.str();
  if (!result.failure.empty()) result.failure.resize(result.failure.size() - 2);
  result.passed = result.failure.empty();
}

DrapeResult drape(const ClothMesh& cloth, const DistanceField& collider, const DrapeSettings& settings) {
  check_settings(settings);
  const auto start = std::chrono::steady_clock::now();
  Simulation simulation(cloth, collider, settings);
  simulation.relax();
  DrapeResult result;
  simulation.run(result);
  simulation.measure(result);
  apply_gates(result, settings, cloth.stitch_labels);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace nt::synth
