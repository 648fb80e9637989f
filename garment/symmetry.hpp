// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Left-right symmetry of a sewing pattern: the post-processing of predicted
// patterns. Garments are (nearly) symmetric about the body's mid-plane x = 0,
// and a network predicts each side on its own; averaging the two sides removes
// half of the independent error.
//
//   nt::SymmetryReport r = nt::symmetrize(pattern, nt::SymmetryOptions{});

#include "garment/pattern.hpp"

#include <optional>
#include <string>
#include <vector>

namespace nt {

struct SymmetryOptions {
  bool pairs = true;             // mirror-average left-right pairs of panels
  bool placements = true;        // ... and where they sit in 3D (rotation and centre)
  bool self = true;              // make panels that are their own mirror image symmetric
  bool stitches = true;          // add the mirror image of a stitch where both its edges are free
  bool stitch_lengths = true;    // make the two edges of every stitch equally long (not where
                                 // a panel's outline would then cross itself)
  double pair_distance_cm = 15;  // a pair's 3D centres must mirror each other within this
  double self_distance_cm = 3;   // a panel is "nearly symmetric" within this mean vertex distance
};

struct SymmetryReport {
  std::vector<std::pair<std::string, std::string>> pairs;  // panels averaged as mirror images
  std::vector<std::string> self;                           // panels made symmetric
  std::vector<Stitch> stitches_added;                      // mirror images of stitches, appended to the pattern's
  int stitches_equalized = 0;
};

// The class of a panel's mirror image: sleeve_lf <-> sleeve_rf, *_left <-> *_right,
// top_front_left <-> top_front; empty for a class that is its own mirror image.
std::string mirror_class(const std::string& panel_class);

// The panel mirrored in the body's mid-plane (x -> -x in 3D and in panel space),
// its loop normalized again (counter-clockwise, starting at the low-left vertex).
// `edge_map` (optional) receives, for each edge of `panel`, its index in the result.
Panel mirrored(const Panel& panel, std::vector<int>* edge_map = nullptr);

// The edge that is the mirror image of `edge`: on the panel's mirror image
// (its left-right partner, or the panel itself when it is its own mirror
// image and nearly symmetric), at the same place of the loop mirrored; none
// when there is no such panel or the loops do not correspond.
std::optional<EdgeRef> mirror_edge(const Pattern& pattern, const EdgeRef& edge, const SymmetryOptions& options = {});

// A garment's front is one panel (a tee's top_front) or two halves (a
// jacket's top_front and its mirror image top_front_left), and a network
// decides the presence of top_front_left apart from the shape it gives
// top_front: on garment types it was not trained on, it keeps a front half
// without its other half, or two halves each as wide as the back. Settled
// by the width of top_front (its panel-space x extent) over that of
// top_back: below `split_ratio` the front is a half, and a missing
// top_front_left is added as its mirror image (placed mirrored in x = 0,
// right after it); at `split_ratio` or above it is whole, and a
// top_front_left is dropped. Without a usable top_front and top_back, or
// with split_ratio <= 0, nothing changes. For patterns as a read-out makes
// them, of the panel classes above: call it before the stitches are found
// (a dropped panel's stitches stay); `panel_order`, where set, follows.
struct FrontHalves {
  enum class Change { none, added, dropped };
  Change change = Change::none;
  double ratio = 0;  // top_front's width over top_back's (0: not measured)
  // "top_front_left added (the front 0.52 of the back's width)", or "" where nothing changed.
  std::string describe() const;
};
FrontHalves settle_front_halves(Pattern& pattern, double split_ratio);

// Panel classes are read from Panel::panel_class (the name when it is empty).
// Panels and existing stitches keep their names, order and indices; vertex
// positions and curvatures change, and mirror images of stitches may be
// appended (`stitches`): a garment is sewn the same on both sides, and a
// network that finds a seam on one side may miss it on the other. The two
// panels of a pair are also placed as mirror images (`placements`); otherwise
// rotations and the first vertex of each loop (so each panel's place in 3D)
// are kept.
SymmetryReport symmetrize(Pattern& pattern, const SymmetryOptions& options);

}  // namespace nt
