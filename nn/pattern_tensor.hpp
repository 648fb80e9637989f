// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Sewing patterns as the networks see them (FACTS.md "Network-side
// representation"): one slot per panel class; a panel is up to max_edges rows
// (ex, ey, cx, cy) = edge vector + the relative position of the Bezier control
// point, (0.5, 0) for a straight edge (its midpoint), so that the target is
// continuous between straight and slightly curved edges; the loop starts at the
// panel origin, padding rows are zero; its placement is the quaternion
// (x, y, z, w) and the universal translation. Units: cm, not standardized.
//
//   nt::nn::PatternTensors t = nt::nn::pattern_to_tensors(pattern, nt::PanelClasses::defaults());
//   nt::Pattern same = nt::nn::pattern_from_tensors(t, classes);     // exact inverse
//   // from a network output (standardized):
//   nt::nn::PredictedPattern p = nt::nn::pattern_from_prediction(nt::nn::garment_output(prediction, 0), stats,
//                                                                 classes, groups);

#include "garment/panel_classes.hpp"
#include "garment/pattern.hpp"

#include <torch/torch.h>

#include <string>
#include <vector>

namespace nt::nn {

struct Standardization;

struct PatternTensors {
  torch::Tensor edges;        // [P, max_edges, 4] float64
  torch::Tensor placement;    // [P, 7] float64; an absent class is all zero
  torch::Tensor edge_counts;  // [P] int64; 0 = the class is absent
  torch::Tensor stitches;     // [S, 4] int64: (slot_a, edge_a, slot_b, edge_b)
};

// Each panel goes to its class's slot (Panel::panel_class, else its name looked up
// in `classes`). Edges keep the panel's loop order (bring loops to the dataset's
// convention first: garment/edge_loops.hpp). Throws nt::PatternError for a panel
// without class, two panels of one class, more than max_edges edges, or a loop
// that is not closed.
PatternTensors pattern_to_tensors(const Pattern& pattern, const PanelClasses& classes, int64_t max_edges = 14);

// The exact inverse for tensors from pattern_to_tensors: panels named after their
// class, vertices 0..n-1 along the loop from the origin (cumulative edge vectors),
// curved where (cx, cy) != (0.5, 0), translation from the universal one, rotation
// from the quaternion; stitches restored. World positions equal the original's.
Pattern pattern_from_tensors(const PatternTensors& tensors, const PanelClasses& classes);

// Panel classes whose presence is decided together (the sleeve pieces, the two
// halves of a hood, the panels of a pair of trousers): every group holds the
// slots that were present or absent together in every training pattern, so a
// prediction never has one sleeve piece of four or a left panel without its right.
// A slot in no group is decided alone.
struct PresenceGroups {
  std::vector<std::vector<int>> groups;
};
// The groups of a training set: slots whose presence is equal in every pattern
// (slots present in no pattern stay alone).
PresenceGroups fit_presence_groups(const std::vector<PatternTensors>& patterns);

// One garment's network output, standardized: edges [P, E, >= 4], row logits
// [P, E] (the row is a real edge), presence logits [P], placement [P, 7].
struct GarmentOutput {
  torch::Tensor edges, rows, presence, placement;
};

// How a network output becomes panels.
struct PredictionReading {
  double presence_threshold = 0.5;    // mean presence probability of a slot's group above this: the panels exist
  double row_threshold = 0.5;         // the edges are the rows before the first with probability below this
  int min_edges = 3;                  // a present panel has at least this many edges
  double closure_tolerance_cm = 3.0;  // a loop ending farther from its start gets a closing edge
  double straight_tolerance = 0.02;   // |cy| below this: a straight edge (the control point is on the line)
  // A front narrower than this share of the back's width is a half, one as
  // wide or wider is whole (settle_front_halves, garment/symmetry.hpp); 0: off.
  // The midpoint between a half (0.5) and a whole front (1).
  double front_split_ratio = 0.75;
};

struct PredictedPattern {
  Pattern pattern;
  // Panels whose loop did not close (a straight edge was added to close it);
  // the paper counts their edge count as wrong.
  std::vector<std::string> open_loops;
  // What settle_front_halves did (FrontHalves::describe; "" where nothing).
  std::string front_halves;
};

// Which of one garment's slots hold a panel: a group's slots where the mean
// presence probability of the group is above `threshold`, a slot alone where
// its own is. presence_logits [P].
std::vector<bool> present_slots(const torch::Tensor& presence_logits, const PresenceGroups& groups, double threshold);

// Panels from one garment's output: a panel exists where its group's presence
// says so; its edges are the rows up to the first padding row (at least
// min_edges); a loop that ends within the closure tolerance has its last edge
// end at the start vertex. Then the front halves are settled by
// `reading.front_split_ratio` (settle_front_halves, garment/symmetry.hpp).
// Training reads its predictions the same way (the stitch model's inputs).
PredictedPattern pattern_from_prediction(const GarmentOutput& output, const Standardization& stats,
                                         const PanelClasses& classes, const PresenceGroups& groups,
                                         const PredictionReading& reading = {});

}  // namespace nt::nn
