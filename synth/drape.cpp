#include "synth/drape.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace nt::synth {
namespace {

using Vec = Eigen::Vector3d;

// A distance constraint with its XPBD weights folded in: one pass per
// substep with the multiplier starting at zero moves a by -ka * C * n and b by
// +kb * C * n, ka = wa / (wa + wb + alpha / dt^2).
struct Link {
  int a, b;
  double rest, ka, kb, inverse_rest2;
};

std::vector<Link> links(const std::vector<ClothConstraints::Pair>& pairs, const std::vector<double>& w,
                        double alpha_tilde) {
  std::vector<Link> out;
  out.reserve(pairs.size());
  for (const auto& p : pairs) {
    const double denominator = w[p.a] + w[p.b] + alpha_tilde;
    if (denominator <= 0) continue;
    out.push_back({p.a, p.b, p.rest, w[p.a] / denominator, w[p.b] / denominator, p.rest > 0 ? 1 / (p.rest * p.rest) : 0});
  }
  return out;
}

// Orders the links in groups that share no vertex (greedy colouring, each
// group in mesh order): consecutive projections then do not wait on each
// other's stores, which is most of the solver's time in plain mesh order.
std::vector<Link> independent_groups(const std::vector<Link>& ls, std::size_t vertex_count) {
  std::vector<int> group_of(ls.size());
  std::vector<std::vector<bool>> used;  // used[g][v]: group g touches vertex v
  for (std::size_t i = 0; i < ls.size(); ++i) {
    std::size_t g = 0;
    while (g < used.size() && (used[g][ls[i].a] || used[g][ls[i].b])) ++g;
    if (g == used.size()) used.emplace_back(vertex_count, false);
    used[g][ls[i].a] = used[g][ls[i].b] = true;
    group_of[i] = static_cast<int>(g);
  }
  std::vector<Link> out;
  out.reserve(ls.size());
  for (std::size_t g = 0; g < used.size(); ++g)
    for (std::size_t i = 0; i < ls.size(); ++i)
      if (group_of[i] == static_cast<int>(g)) out.push_back(ls[i]);
  return out;
}

inline void project(std::vector<Vec>& x, const Link& l, double rest, bool pull_only) {
  Vec d = x[l.a] - x[l.b];
  const double length2 = d.squaredNorm();
  if (length2 < 1e-24) return;
  const double length = std::sqrt(length2);
  const double c = length - rest;
  if (pull_only && c <= 0) return;
  d *= c / length;
  x[l.a] -= l.ka * d;
  x[l.b] += l.kb * d;
}

// Near the rest length (within 20 %) C / length is replaced by its first-order
// form (length^2 / rest^2 - 1) / 2, which has the same zero and needs no
// square root or division: the solver's inner loop is bound by their latency.
inline void project_near_rest(std::vector<Vec>& x, const Link& l) {
  Vec d = x[l.a] - x[l.b];
  const double t = d.squaredNorm() * l.inverse_rest2;
  if (t < 0.64 || t > 1.44) return project(x, l, l.rest, false);
  d *= 0.5 * (t - 1);
  x[l.a] -= l.ka * d;
  x[l.b] += l.kb * d;
}

void project_all(std::vector<Vec>& x, const std::vector<Link>& ls, bool backward) {
  if (backward)
    for (auto l = ls.rbegin(); l != ls.rend(); ++l) project_near_rest(x, *l);
  else
    for (const Link& l : ls) project_near_rest(x, l);
}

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

}  // namespace

DrapeResult drape(const ClothMesh& cloth, const DistanceField& collider, const DrapeSettings& settings) {
  check_settings(settings);
  const auto start = std::chrono::steady_clock::now();
  const ClothConstraints constraints = build_constraints(cloth, settings.density_g_per_cm2);
  const std::size_t n = static_cast<std::size_t>(cloth.positions.rows());
  std::vector<Vec> x(n), previous(n), v(n, Vec::Zero());
  std::vector<double> w(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = cloth.positions.row(static_cast<Eigen::Index>(i)).transpose();
    w[i] = constraints.mass[i] > 0 ? 1 / constraints.mass[i] : 0;
  }
  const double h = settings.frame_s / settings.substeps;
  const std::vector<Link> stretch =
      independent_groups(links(constraints.stretch, w, settings.stretch_compliance / (h * h)), n);
  const std::vector<Link> bend = independent_groups(links(constraints.bend, w, settings.bend_compliance / (h * h)), n);
  std::vector<ClothConstraints::Pair> stitch_pairs;
  for (const auto& [a, b] : cloth.stitches) stitch_pairs.push_back({a, b, (x[a] - x[b]).norm()});
  const std::vector<Link> stitches = links(stitch_pairs, w, 0);
  double initial_top = -1e30;
  for (const Vec& p : x) initial_top = std::max(initial_top, p.y());

  // Collision: out to the thickness along the field's normal; friction
  // removes the tangential motion since `from` (static while it is within
  // friction x push, kinetic beyond). The interpolated field changes by at
  // most the L1 length of a step (its gradient's components are at most 1),
  // so a vertex whose last distance exceeds the thickness by more than it has
  // moved since cannot touch and is skipped.
  std::vector<double> clearance(n, -1);
  auto collide = [&](const std::vector<Vec>& from, double friction) {
    for (std::size_t i = 0; i < n; ++i) {
      clearance[i] -= (x[i] - from[i]).cwiseAbs().sum();
      if (clearance[i] > 0) continue;
      Vec normal;
      const double d = collider.distance(x[i], normal);
      clearance[i] = d - settings.thickness_cm;
      if (d >= settings.thickness_cm) continue;
      const double push = settings.thickness_cm - d;
      x[i] += push * normal;
      const Vec moved = x[i] - from[i];
      const Vec tangential = moved - moved.dot(normal) * normal;
      const double slide = tangential.norm();
      const double limit = friction * push;
      x[i] -= slide <= limit ? tangential : Vec(tangential * (limit / slide));
      clearance[i] = 0;
    }
  };
  const std::vector<Link> rigid_stretch = independent_groups(links(constraints.stretch, w, 0), n);
  for (int k = 0; k < settings.relax_iterations; ++k) {
    previous = x;
    project_all(x, rigid_stretch, k % 2 == 1);
    project_all(x, bend, false);
    collide(previous, settings.friction);
  }

  DrapeResult result;
  const double max_speed2 = settings.max_speed_cm_s * settings.max_speed_cm_s;
  const double decay = std::exp(-settings.damping_per_s * h);
  auto largest_gap = [&] {
    double gap2 = 0;
    for (const auto& [a, b] : cloth.stitches) gap2 = std::max(gap2, (x[a] - x[b]).squaredNorm());
    return std::sqrt(gap2);
  };
  // Sewing first, without gravity and friction: the panels wrap around the
  // body as the seams pull them together, instead of hanging from the first
  // seam that closes and dragging the others open, or sticking to the body
  // halfway. Gravity fades in once every seam is closed (or sew_max_s is up).
  const int sew_max_frames = static_cast<int>(std::ceil(settings.sew_max_s / settings.frame_s));
  int sewn_frame = cloth.stitches.empty() ? 0 : -1;  // the first frame with gravity
  double time = 0, gravity_time = 0;
  long step = 0;
  std::vector<Vec> frame_start(n);
  for (int frame = 0; frame < settings.max_frames; ++frame) {
    frame_start = x;
    if (sewn_frame < 0 && frame > 0 && (frame >= sew_max_frames || largest_gap() < settings.sewn_gap_cm)) sewn_frame = frame;
    const bool sewing = sewn_frame < 0;
    const double friction = sewing ? 0.0 : settings.friction;
    for (int sub = 0; sub < settings.substeps; ++sub, ++step) {
      time += h;
      if (!sewing) gravity_time += h;
      const double g = settings.gravity_cm_s2 * std::min(1.0, gravity_time / std::max(settings.gravity_ramp_s, 1e-9));
      const Vec gravity_step(0, -g * h, 0);
      for (std::size_t i = 0; i < n; ++i) {
        v[i] = (v[i] + gravity_step) * decay;
        previous[i] = x[i];
        x[i] += h * v[i];
      }
      // Seams: each stitch pulls its pair no farther apart than a shrinking
      // fraction of the start distance; solved with the stretch, pass by pass.
      const double closing = std::max(0.0, 1 - time / std::max(settings.stitch_ramp_s, 1e-9));
      for (int k = 0; k < settings.stretch_iterations; ++k) {
        project_all(x, stretch, k % 2 == 1);  // the same order every substep: alternating it between substeps resonates
        for (const Link& s : stitches) project(x, s, closing * s.rest, true);
      }
      project_all(x, bend, false);
      collide(previous, friction);
      // The seams have the last word: where the body pinches them (armpits,
      // crotch) collision alone would hold a pair apart by twice the thickness.
      for (const Link& s : stitches) project(x, s, closing * s.rest, true);
      const double inverse_h = 1 / h;
      for (std::size_t i = 0; i < n; ++i) {
        v[i] = (x[i] - previous[i]) * inverse_h;
        const double speed2 = v[i].squaredNorm();
        if (speed2 > max_speed2) v[i] *= std::sqrt(max_speed2 / speed2);
      }
    }
    // Speed over the whole frame: a vertex jittering between a stitch and the
    // body in place is at rest.
    double frame_speed2 = 0;
    const double rest_move2 = std::pow(settings.rest_speed_cm_s * settings.frame_s, 2);
    std::size_t moving = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double moved2 = (x[i] - frame_start[i]).squaredNorm();
      if (moved2 > frame_speed2) frame_speed2 = moved2, result.fastest_vertex = static_cast<int>(i);
      moving += moved2 >= rest_move2;
    }
    frame_speed2 /= settings.frame_s * settings.frame_s;
    result.frames = frame + 1;
    result.max_speed_cm_s = std::sqrt(frame_speed2);
    if (!std::isfinite(frame_speed2)) break;
    // At rest only with gravity fully on and the seams closed: a garment
    // held still by a seam stuck open is not done.
    const int gravity_frames = static_cast<int>(std::ceil(settings.gravity_ramp_s / settings.frame_s));
    if (sewn_frame >= 0 && frame >= sewn_frame + gravity_frames + settings.min_frames &&
        double(moving) <= settings.rest_moving_fraction * double(n) &&
        result.max_speed_cm_s < settings.rest_max_speed_cm_s && largest_gap() <= settings.max_stitch_gap_cm) {
      result.at_rest = true;
      break;
    }
  }
  result.substeps = result.frames * settings.substeps;
  result.sewing_frames = sewn_frame < 0 ? result.frames : sewn_frame;

  // Gates.
  result.positions.resize(static_cast<Eigen::Index>(n), 3);
  Vec lo = Vec::Constant(1e30), hi = Vec::Constant(-1e30);
  int deep = 0;
  for (std::size_t i = 0; i < n; ++i) {
    result.positions.row(static_cast<Eigen::Index>(i)) = x[i].transpose();
    result.finite &= x[i].allFinite();
    if (!x[i].allFinite()) continue;
    lo = lo.cwiseMin(x[i]), hi = hi.cwiseMax(x[i]);
    if (collider.distance(x[i]) < -settings.penetration_depth_cm) ++deep;
  }
  result.penetrating_fraction = double(deep) / double(n);
  for (std::size_t k = 0; k < cloth.stitches.size(); ++k) {
    const double gap = (x[cloth.stitches[k][0]] - x[cloth.stitches[k][1]]).norm();
    if (gap > result.max_stitch_gap_cm) result.max_stitch_gap_cm = gap, result.widest_stitch = static_cast<int>(k);
  }
  for (const auto& e : constraints.stretch) {
    const double strain = (x[e.a] - x[e.b]).norm() / e.rest - 1;
    result.max_stretch = std::max(result.max_stretch, strain);
    result.mean_strain += std::abs(strain) / static_cast<double>(constraints.stretch.size());
  }
  result.top_sink_cm = initial_top - hi.y();
  const auto& body = collider.mesh_bounds();
  const double slack = 50;
  const bool fell = lo.y() < body(0, 1) + 1;  // reached the floor the collider stands on
  const bool flew = (lo.array() < body.row(0).transpose().array() - slack).any() ||
                    (hi.array() > body.row(1).transpose().array() + slack).any();
  result.on_body = result.finite && !fell && !flew && result.top_sink_cm <= settings.max_sink_cm;

  std::ostringstream why;
  if (!result.finite) why << "positions are not finite; ";
  if (result.max_stitch_gap_cm > settings.max_stitch_gap_cm) {
    why << "stitch gap " << result.max_stitch_gap_cm << " cm > " << settings.max_stitch_gap_cm << " cm";
    if (result.widest_stitch >= 0 && static_cast<std::size_t>(result.widest_stitch) < cloth.stitch_labels.size())
      why << " (widest at " << cloth.stitch_labels[static_cast<std::size_t>(result.widest_stitch)] << ")";
    why << "; ";
  }
  if (result.penetrating_fraction > settings.max_penetrating_fraction)
    why << 100 * result.penetrating_fraction << " % of vertices more than " << settings.penetration_depth_cm
        << " cm inside the body > " << 100 * settings.max_penetrating_fraction << " %; ";
  if (result.finite && fell) why << "the garment fell to the floor (lowest y " << lo.y() << " cm); ";
  if (result.finite && flew) why << "the garment left the body's bounding box by more than " << slack << " cm; ";
  if (result.finite && result.top_sink_cm > settings.max_sink_cm)
    why << "the garment slid down " << result.top_sink_cm << " cm > " << settings.max_sink_cm << " cm; ";
  result.failure = why.str();
  if (!result.failure.empty()) result.failure.resize(result.failure.size() - 2);
  result.passed = result.failure.empty();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace nt::synth
