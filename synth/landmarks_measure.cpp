// SPDX-License-Identifier: BSD-3-Clause
// Landmarks from horizontal slices of the body mesh (see body_slices.hpp).
// Definitions, scanning the slices from the floor up:
//   crotch: lowest slice whose cut crosses the midline above the legs;
//   armpit: lowest slice above the hands where the arms join the torso;
//   waist: smallest torso circumference between crotch and armpit;
//   hip: the most backward point of the buttocks between crotch and waist;
//   bust: the most forward point of the chest between waist and armpit;
//   neck base: where the torso, narrowing above the armpits, is 1.25x the
//   narrowest neck width; shoulder: the corner of the frontal outline between
//   neck and arm; elbow: the bend of the arm's centre line; wrist: the thinnest
//   forearm section above the fingers; ankle and knee: the thinnest leg
//   sections near the foot and between calf and thigh.
#include "synth/body.hpp"
#include "synth/body_slices.hpp"

#include "garment/errors.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

namespace nt::synth {
namespace {

constexpr double kStep = 0.5;  // cm between slices

struct Slice {
  double y;
  std::vector<SliceLoop> loops;
  const SliceLoop* torso() const {
    for (const auto& loop : loops)
      if (loop.spans_midline()) return &loop;  // largest first
    return nullptr;
  }
};

[[noreturn]] void fail(const Body& body, const std::string& what) {
  throw FileError("body " + body.source.string() + ": cannot measure landmarks: " + what);
}

// The polyline point farthest from the chord between its ends (a corner).
std::size_t corner(const std::vector<Eigen::Vector3d>& line) {
  const Eigen::Vector3d a = line.front(), d = (line.back() - line.front()).normalized();
  std::size_t best = 0;
  double best_distance = -1;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const Eigen::Vector3d r = line[i] - a;
    const double distance = (r - r.dot(d) * d).norm();
    if (distance > best_distance) best_distance = distance, best = i;
  }
  return best;
}

// Among the slices in [lo, hi], the one minimizing `score` (skipping slices it rejects with nullopt).
const Slice* best_slice(const std::vector<Slice>& slices, double lo, double hi,
                        const std::function<std::optional<double>(const Slice&)>& score) {
  const Slice* best = nullptr;
  double best_score = 0;
  for (const auto& slice : slices) {
    if (slice.y < lo || slice.y > hi) continue;
    const auto s = score(slice);
    if (s && (!best || *s < best_score)) best = &slice, best_score = *s;
  }
  return best;
}

// The left limb's section (centroid x > 0, not crossing the midline), if exactly one.
const SliceLoop* left_limb(const Slice& slice, double min_perimeter) {
  const SliceLoop* found = nullptr;
  int count = 0;
  for (const auto& loop : slice.loops)
    if (!loop.spans_midline() && loop.centroid.x() > 0 && loop.perimeter > min_perimeter) found = &loop, ++count;
  return count == 1 ? found : nullptr;
}

}  // namespace

Landmarks measure_landmarks(const Body& body) {
  const auto box = bounds(body.vertices);
  const double floor_y = box(0, 1), top = box(1, 1), height = top - floor_y;
  std::vector<Slice> slices;
  for (double y = floor_y + kStep; y < top; y += kStep) slices.push_back({y, slice_loops(body, y)});

  Landmarks lm;
  lm.head_top = top;

  // Crotch: scanning up from mid-thigh, the first cut crossing the midline.
  const Slice* crotch = nullptr;
  for (const auto& s : slices)
    if (s.y > floor_y + 0.3 * height && s.torso()) {
      crotch = &s;
      break;
    }
  if (!crotch) fail(body, "no slice crosses the midline above the legs");
  lm.crotch_height = crotch->y - 0.5 * kStep;

  // Armpit: above the crotch + 15 cm, the first slice without a separate left arm
  // after one with it (the fingers below are too thin to count as an arm).
  const Slice* armpit = nullptr;
  bool seen_arm = false;
  for (const auto& s : slices) {
    if (s.y < lm.crotch_height + 15 || !s.torso()) continue;
    bool arm = false;
    for (const auto& loop : s.loops)
      if (!loop.spans_midline() && loop.centroid.x() > s.torso()->max_x && loop.perimeter > 10) arm = true;
    seen_arm |= arm;
    if (seen_arm && !arm) {
      armpit = &s;
      break;
    }
  }
  if (!armpit || armpit == &slices.front()) fail(body, "the arms never join the torso");
  const Slice& below_armpit = *(armpit - 1);
  lm.armpit_left = {below_armpit.torso()->max_x, below_armpit.y, below_armpit.torso()->centroid.y()};
  const double armpit_y = lm.armpit_left.y();

  auto torso_score = [](const std::function<double(const SliceLoop&)>& f) {
    return [f](const Slice& s) -> std::optional<double> {
      if (!s.torso()) return std::nullopt;
      return f(*s.torso());
    };
  };
  const Slice* waist = best_slice(slices, lm.crotch_height + 10, armpit_y - 10,
                                  torso_score([](const SliceLoop& l) { return l.perimeter; }));
  if (!waist) fail(body, "no torso between crotch and armpit");
  lm.waist_height = waist->y, lm.waist_width = waist->torso()->width(), lm.waist_depth = waist->torso()->depth();
  lm.waist_center_z = 0.5 * (waist->torso()->min_z + waist->torso()->max_z);
  const Slice* hip = best_slice(slices, lm.crotch_height + 2, lm.waist_height - 2,
                                torso_score([](const SliceLoop& l) { return l.min_z; }));
  const Slice* bust =
      best_slice(slices, lm.waist_height + 2, armpit_y - 1, torso_score([](const SliceLoop& l) { return -l.max_z; }));
  if (!hip || !bust) fail(body, "no torso sections for hip or bust");
  lm.hip_height = hip->y, lm.hip_width = hip->torso()->width(), lm.hip_depth = hip->torso()->depth();
  lm.bust_height = bust->y, lm.bust_width = bust->torso()->width(), lm.bust_depth = bust->torso()->depth();
  lm.hip_center_z = 0.5 * (hip->torso()->min_z + hip->torso()->max_z);
  lm.bust_center_z = 0.5 * (bust->torso()->min_z + bust->torso()->max_z);

  // Neck: narrowest section between the armpits and the lower head.
  const Slice* neck =
      best_slice(slices, armpit_y, top - 0.1 * height, torso_score([](const SliceLoop& l) { return l.width(); }));
  if (!neck) fail(body, "no neck section");
  const double neck_width = neck->torso()->width();
  const Slice* neck_base = nullptr;
  for (const auto& s : slices)
    if (s.y > armpit_y && s.y <= neck->y && s.torso() && s.torso()->width() < 1.25 * neck_width) {
      neck_base = &s;
      break;
    }
  lm.neck_base = {0, neck_base->y, neck_base->torso()->centroid.y()};

  // Head: widest and deepest sections above the neck.
  lm.head_width = lm.head_depth = 0;
  for (const auto& s : slices)
    if (s.y > neck->y + 2 && s.torso()) {
      lm.head_width = std::max(lm.head_width, s.torso()->width());
      lm.head_depth = std::max(lm.head_depth, s.torso()->depth());
    }

  // Shoulder: frontal outline (highest vertex within 1 cm of each x, every
  // 0.5 cm, head excluded) from the side of the neck to 15 cm outside the
  // armpit; the point farthest above the chord is the corner.
  const double x0 = 0.5 * neck_width + 1, x1 = lm.armpit_left.x() + 15;
  const int columns = static_cast<int>((x1 - x0) / kStep) + 1;
  std::vector<double> column_top(columns, -1e30);
  for (Eigen::Index v = 0; v < body.vertices.rows(); ++v) {
    const double x = body.vertices(v, 0), y = body.vertices(v, 1);
    if (y > neck_base->y + 2 || y < armpit_y - 20) continue;
    for (int c = std::max(0, static_cast<int>(std::ceil((x - 1 - x0) / kStep))); c < columns && x0 + c * kStep <= x + 1;
         ++c)
      column_top[c] = std::max(column_top[c], y);
  }
  std::vector<Eigen::Vector2d> outline;
  for (int c = 0; c < columns; ++c)
    if (column_top[c] > -1e29) outline.emplace_back(x0 + c * kStep, column_top[c]);
  if (outline.size() < 5) fail(body, "no shoulder outline");
  const Eigen::Vector2d chord = (outline.back() - outline.front()).normalized(), up(-chord.y(), chord.x());
  Eigen::Vector2d shoulder_top = outline.front();
  for (const auto& p : outline)
    if ((p - outline.front()).dot(up) > (shoulder_top - outline.front()).dot(up)) shoulder_top = p;
  // Its depth: the middle of the body's front and back at that column, just below the top.
  double z_lo = 1e30, z_hi = -1e30;
  for (Eigen::Index v = 0; v < body.vertices.rows(); ++v)
    if (std::abs(body.vertices(v, 0) - shoulder_top.x()) < 1 && body.vertices(v, 1) > shoulder_top.y() - 3)
      z_lo = std::min(z_lo, body.vertices(v, 2)), z_hi = std::max(z_hi, body.vertices(v, 2));
  lm.shoulder_left = {shoulder_top.x(), shoulder_top.y(), 0.5 * (z_lo + z_hi)};

  // Arm: the left arm's section centres from the armpit down to where the fingers part.
  std::vector<Eigen::Vector3d> arm_line;
  std::vector<double> arm_perimeter;
  for (std::ptrdiff_t i = armpit - slices.data() - 1; i >= 0; --i) {
    const SliceLoop* limb = left_limb(slices[i], 3);
    if (!limb) break;
    arm_line.emplace_back(limb->centroid.x(), slices[i].y, limb->centroid.y());
    arm_perimeter.push_back(limb->perimeter);
  }
  if (arm_line.size() < 10) fail(body, "the left arm's sections are too few");
  const std::size_t wrist_begin = arm_line.size() * 6 / 10;
  const std::size_t wrist = wrist_begin + (std::min_element(arm_perimeter.begin() + wrist_begin, arm_perimeter.end()) -
                                           arm_perimeter.begin() - static_cast<std::ptrdiff_t>(wrist_begin));
  lm.wrist_left = arm_line[wrist];
  std::vector<Eigen::Vector3d> upper(arm_line.begin(), arm_line.begin() + wrist + 1);
  upper.insert(upper.begin(), lm.shoulder_left);
  lm.elbow_left = upper[corner(upper)];
  lm.arm_direction_left = (lm.wrist_left - lm.shoulder_left).normalized();

  // Leg: the left leg's sections below the crotch.
  const Slice* ankle = best_slice(slices, floor_y + 3, floor_y + 0.2 * lm.crotch_height, [](const Slice& s) {
    const SliceLoop* l = left_limb(s, 5);
    return l ? std::optional<double>(l->perimeter) : std::nullopt;
  });
  if (!ankle) fail(body, "no ankle section");
  const double leg = lm.crotch_height - ankle->y;
  const Slice* knee = best_slice(slices, ankle->y + 0.4 * leg, ankle->y + 0.7 * leg, [](const Slice& s) {
    const SliceLoop* l = left_limb(s, 5);
    return l ? std::optional<double>(l->perimeter) : std::nullopt;
  });
  if (!knee) fail(body, "no knee section");
  const SliceLoop* a = left_limb(*ankle, 5);
  const SliceLoop* k = left_limb(*knee, 5);
  lm.ankle_height = ankle->y, lm.ankle_left = {a->centroid.x(), ankle->y, a->centroid.y()};
  lm.knee_height = knee->y, lm.knee_left = {k->centroid.x(), knee->y, k->centroid.y()};
  return lm;
}

}  // namespace nt::synth
