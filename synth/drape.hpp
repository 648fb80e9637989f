// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Draping cloth on a collider: extended position-based dynamics (XPBD) with
// small substeps (Gauss-Seidel, multipliers restarted every substep), on one
// core, deterministic (same input and settings -> bit-identical output).
//
//   nt::synth::DistanceField sdf = nt::synth::DistanceField::build(body.vertices, body.faces);
//   nt::synth::DrapeResult r = nt::synth::drape(cloth, sdf);
//   if (!r.passed) std::cerr << r.failure << "\n";
//
// First the seams are sewn, without gravity and friction: each stitch pulls
// its pair no farther apart than a shrinking fraction of the start distance
// (the stitch ramp), the panels slide around the body until every gap is
// below sewn_gap_cm; then gravity fades in and friction is on.
// Per substep: gravity and damping, then stretch (mesh edges, nearly
// inextensible; a forward and a backward pass) with the stitches (compliance
// 0), bending (distance across each interior edge, soft), collision with the
// field's surface pushed out by the cloth thickness, with Coulomb friction,
// and the stitches once more, so that the body cannot hold a seam open where
// it pinches it (armpits, crotch). No self-collision: panels may pass through
// each other.
// Timing (one core, CPU time; bench/drape_table.cpp, bench/results_drape.md):
// 0.38 s per garment on average over the 19 garment types, 0.18 to 0.58 s,
// with the AVX-512 link projections (synth/drape_links.hpp; 0.44 s without),
// on the CPU of 2026-12-17; 0.47 to 0.53 s on an AMD EPYC host (0.69 without).
// Stops when, after sewing and the gravity ramp, (nearly) no vertex moved
// faster than rest_speed over the last two frames (a vertex flipping between
// two places frame by frame is at rest) and every seam is within the stitch
// gate; or at max_frames.

#include "synth/cloth.hpp"
#include "synth/collision.hpp"

#include <string>

namespace nt::synth {

// Substeps for sewing patterns that were predicted rather than designed
// (post.refit, configs/drape_patterns.yaml): where the two edges of a seam
// differ in length the cloth's tension holds the seam open, and smaller steps
// close it within the gate more often: of the 190 predictions for the fresh
// test set 163 drape at 30 substeps, 142 at 15.
constexpr int kSewingCheckSubsteps = 30;

struct DrapeSettings {
  double frame_s = 1.0 / 60;  // rest is checked once per frame
  // Small steps converge the stiff stretch better than more passes per step.
  // 15 drape every garment type as 30 did (the same gates passed, the mean
  // edge strain within 0.7 points; bench/results_drape.md) in half the time.
  // Predicted patterns are sewn with kSewingCheckSubsteps.
  int substeps = 15;
  // Stretch passes per substep, alternately forward and backward: an even
  // count is symmetric; one forward pass alone leaves a drift that flutters.
  int stretch_iterations = 2;
  int max_frames = 400;
  int min_frames = 10;         // after sewing and the gravity ramp
  double stitch_ramp_s = 0.4;  // seams close over this time
  // Sewing: no gravity, no friction, until every stitch gap is below
  // sewn_gap_cm or sew_max_s has passed.
  double sew_max_s = 1.5;
  double sewn_gap_cm = 0.25;
  double gravity_ramp_s = 0.2;  // gravity fades in after sewing, so that a garment does not hit the body at speed
  double gravity_cm_s2 = 981;
  double density_g_per_cm2 = 0.015;  // about a T-shirt jersey (150 g/m2)
  double stretch_compliance = 1e-8;  // XPBD compliance, cm / (g cm / s^2): ~inextensible
  double bend_compliance = 2e-4;     // soft
  double damping_per_s = 6.0;        // velocity decays by exp(-damping t)
  double thickness_cm = 0.4;
  double friction = 0.6;  // jersey on skin
  // At rest: no more than rest_moving_fraction of the vertices faster than
  // rest_speed over a frame, and none faster than rest_max_speed. A few
  // vertices creeping where a tight garment rubs the body (a fold at the
  // neckline, the hem over the thighs) do not change the drape.
  double rest_speed_cm_s = 2.0;
  double rest_moving_fraction = 0.002;
  double rest_max_speed_cm_s = 10.0;
  double max_speed_cm_s = 150;  // velocities are clamped to this (free fall from 11 cm)
  // Before the dynamics: passes of stretch, bending and collision on positions
  // only, so that strain or overlap in the initial placement does not turn
  // into velocity.
  int relax_iterations = 20;
  // Project the stretch and bending links eight at a time with AVX-512 where
  // the CPU has it; the positions are bit-identical to the scalar loop's.
  bool simd = true;

  // Quality gates (FACTS.md / dataset generation)
  double max_stitch_gap_cm = 0.5;
  double penetration_depth_cm = 0.3;
  double max_penetrating_fraction = 0.01;
  double max_sink_cm = 25;      // the garment's median vertex may not drop more than this
  double bounds_slack_cm = 50;  // nor leave the body's bounding box by more than this
};

struct DrapeResult {
  Vertices positions;
  double max_stitch_gap_cm = 0;
  int widest_stitch = -1;           // index into cloth.stitches of the pair with the largest gap
  double penetrating_fraction = 0;  // vertices deeper than penetration_depth_cm inside
  double top_sink_cm = 0;           // how far the highest vertex went down
  double median_sink_cm = 0;        // how far the median vertex went down from where it was placed
  double max_speed_cm_s = 0;        // at the end: largest displacement over the last two frames / their time
  int fastest_vertex = -1;          // the vertex that moved most over the last two frames
  double mean_strain = 0;           // mean |edge length / rest length - 1| at the end
  double max_stretch = 0;           // largest edge length / rest length - 1 at the end
  double lowest_y_cm = 0;           // of the finite vertices
  bool fell = false;                // reached the floor the collider stands on
  bool left_bounds = false;         // left the body's bounding box by more than bounds_slack_cm
  bool finite = true;
  bool at_rest = false;
  bool on_body = true;
  bool passed = false;
  std::string failure;  // empty when passed: which gates failed and by how much
  int frames = 0;
  int sewing_frames = 0;  // frames before gravity came on: how long the seams took to close
  int substeps = 0;
  double seconds = 0;  // wall time of the simulation
};

DrapeResult drape(const ClothMesh& cloth, const DistanceField& collider, const DrapeSettings& settings = {});

// The quality gates on a measured drape: sets on_body, failure (each gate that
// failed and by how much, "; "-separated; `stitch_labels` name the widest
// stitch) and passed.
void apply_gates(DrapeResult& result, const DrapeSettings& settings,
                 const std::vector<std::string>& stitch_labels = {});

}  // namespace nt::synth
