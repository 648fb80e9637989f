#pragma once
// Sewing patterns as the networks see them (FACTS.md "Network-side
// representation"): one slot per panel class; a panel is up to max_edges rows
// (ex, ey, cx, cy) = edge vector + relative curvature, its loop starting at the
// panel origin, padding rows zero; its placement is the quaternion (x, y, z, w)
// and the universal translation. Units: cm, not standardized.
//
//   nt::nn::PatternTensors t = nt::nn::pattern_to_tensors(pattern, nt::PanelClasses::defaults());
//   nt::Pattern same = nt::nn::pattern_from_tensors(t, classes);     // exact inverse
//   // from a network output (standardized):
//   nt::nn::PredictedPattern p = nt::nn::pattern_from_prediction(edges[0], placement[0], stats, classes);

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
// curved where (cx, cy) != 0, translation from the universal one, rotation from the
// quaternion; stitches restored. World positions equal the original's.
Pattern pattern_from_tensors(const PatternTensors& tensors, const PanelClasses& classes);

// How a network output becomes panels (FACTS.md "Empty panel / edge count at inference").
struct PredictionReading {
  // A row whose standardized features all lie within this of the standardized
  // padding row is padding.
  double padding_tolerance = 0.1;
  int min_edges = 3;                 // fewer real edges: no panel
  double closure_tolerance_cm = 3.0;  // a loop ending farther from its start gets a closing edge
  double straight_tolerance = 1e-3;  // |cx|, |cy| both below: a straight edge
};

struct PredictedPattern {
  Pattern pattern;
  // Panels whose loop did not close (a straight edge was added to close it);
  // the paper counts their edge count as wrong.
  std::vector<std::string> open_loops;
};

// edges [P, E, >= 4] and placement [P, 7], standardized (one garment of a
// ShapePrediction). Real rows are read in order; a loop that ends within the
// closure tolerance has its last edge end at the start vertex.
PredictedPattern pattern_from_prediction(const torch::Tensor& edges, const torch::Tensor& placement,
                                         const Standardization& stats, const PanelClasses& classes,
                                         const PredictionReading& reading = {});

}  // namespace nt::nn
