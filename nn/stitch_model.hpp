// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Stitches from the stitch MLP: every pair of edges of different panels is
// scored; pairs above the threshold are taken most probable first, each edge
// joining at most one stitch, and (when the model lists the kinds of seam of
// its training garments) only where those garments would have a seam; a
// stitch that blocks two others the model is sure of gives way to them; then
// panels left apart are joined, so that the garment is one piece.

#include "garment/pattern.hpp"
#include "nn/model_file.hpp"
#include "nn/modules.hpp"

#include <Eigen/Core>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace nt::nn {

using EdgeFeature = Eigen::Matrix<double, 8, 1>;  // 3D start, 3D end (world cm), relative curvature (cx, cy)

EdgeFeature edge_feature(const Panel& panel, int edge);
// The same edge walked the other way: endpoints swapped, (cx, cy) -> (1 - cx, -cy).
EdgeFeature flipped(const EdgeFeature& f);

struct EdgePair {
  EdgeRef a, b;
};
// All pairs of edges of different panels, in a fixed order.
std::vector<EdgePair> cross_panel_pairs(const Pattern& pattern);

// The stitch model's inputs per pair (nn/options.hpp): kEdgeInputs (the two
// edges' EdgeFeature) or kGeometryInputs (those, then each edge's length along
// its curve, how much the two lengths differ relative to the longer, and
// edge_distance: sewn edges are equally long and, placed, near each other).

// How far apart two edges lie in 3D: the endpoint distances summed, in the
// better of the two directions (cm).
double edge_distance(const EdgeFeature& a, const EdgeFeature& b);

// The `inputs` (kEdgeInputs or kGeometryInputs) values of one pair, before
// normalisation, into `out`; la and lb are the edges' lengths.
void raw_pair_inputs(const EdgeFeature& a, double la, const EdgeFeature& b, double lb, int inputs, double* out);

// Pair features [pairs, inputs], min-max normalised with the model's
// statistics (their count is the model's input count).
torch::Tensor pair_features(const Pattern& pattern, const std::vector<EdgePair>& pairs, const StitchModelInfo& info);

struct ScoredPair {
  EdgePair pair;
  double probability = 0;
};

// The kind of seam the two edges would make (panel classes: Panel::panel_class,
// or the name where it is empty).
SeamKind seam_kind(const Pattern& pattern, const EdgeRef& a, const EdgeRef& b);
// Every kind of seam the patterns' stitches make.
std::set<SeamKind> seam_kinds(const std::vector<Pattern>& patterns);
// The panel classes of a pattern (Panel::panel_class, or the name where it is
// empty), sorted, each once.
std::vector<std::string> class_set(const Pattern& pattern);
// Per class set of the patterns (StitchModelInfo::garment_seams), the kinds
// of seam the patterns with that set make.
std::map<std::vector<std::string>, std::set<SeamKind>> garment_seam_kinds(const std::vector<Pattern>& patterns);

// The kinds of seam for a pattern whose panel classes no training garment has
// (info unchanged where one has them): two classes that training garments made
// of the pattern's classes only sew together are sewn as those garments sew
// them, the other kinds of seam between those two classes dropped (a
// jumpsuit's sleeves sewn to its back as a tee's are, not as a jacket's, whose
// back has as many edges and its armhole at another); other pairs of classes
// keep all their kinds (a waistband jumpsuit's bodice and waistband, which
// only a dress sews together).
StitchModelInfo seams_of_parts(const StitchModelInfo& info, const Pattern& pattern);

// The stitches of `pattern` by the model; `scores` (optional) receives every
// pair's probability. Where info.seams (of seams_of_parts) lists how two panel
// shapes (class and edge count) are sewn together, those two are sewn in no
// other way (where info.garment_seams has the pattern's class set, that list
// instead); two panels of classes it never sews together are not sewn; and
// two of classes it sews together, in shapes it never shows together, are
// left to the model.
// A garment is one piece: panels the pairs above the threshold leave apart
// are joined by the most probable free pairs below it (allowed ones first).
// The model is only read (put it in eval mode first), so threads may share it.
std::vector<Stitch> predict_stitches(const StitchMlp& model, const StitchModelInfo& info, const Pattern& pattern,
                                     double threshold = 0.5, std::vector<ScoredPair>* scores = nullptr);

// predict_stitches, where a panel may have one edge too few to be sewn. In a
// pattern whose panel classes no training garment has, a panel of class c
// with n edges is in question where training garments sew c with n + 1 edges
// to other classes of the pattern ("partners"): those its n-edge shape is
// never sewn to (a tee's front, one hem edge, beside trousers, which training
// garments sew to a top whose waist is in two halves), or, where there are
// none, those it is sewn to both ways (a tee's back has the 8 edges of a
// sleeveless jumpsuit's back, whose edges 0 and 1 are its waist). Each edge
// of it is split in two at its middle in turn (split_edge); a split counts
// where both halves are then sewn to partners as training garments sew them,
// and, for the second case, more probably than the panel was sewn to those
// panels before. The most probable split is kept. Beyond the classes its
// halves are sewn to, the split panel is sewn as its n-edge shape is (those
// seams carried over, the edges after the split numbered one higher, in place
// of other garments' seams of the n + 1 shape, whose extra edge lies
// elsewhere). One panel of a shape is split at most. `pattern` is changed
// where an edge is split and gets the stitches returned; `splits` (optional)
// receives the edges split, numbered as before. A panel read with the n + 1
// edges of its split shape beside classes that training garments sew only
// to its n-edge shape (a jumpsuit's back, its waist already in two halves,
// beside sleeves, which a tee's back has) is not split again: it is sewn as
// if its halves were split there, the halves chosen in the same way. Seams
// that only garments with the partner classes make are not the n-edge
// shape's to carry over (their n-edge shape is split already: a sleeveless
// jumpsuit's back). The kinds of seam are those of seams_of_parts for the
// pattern before any split.
// The reverse, after the splits: a panel of class c with n edges beside
// classes that training garments sew to c with n - 1 edges, never with n (a
// waistband jumpsuit's bodice read with its waist in two halves, as a
// sleeveless jumpsuit's, beside the waistband, which a dress sews to a
// bodice whose waist is one edge; the partners in any shape), has each two
// neighbouring edges that continue each other (one line in two pieces, not
// a corner) merged in turn (merge_edges). A merge counts where the joined
// edge is then sewn, more probably than not, to a panel of those classes at
// an edge training garments sew to that class, and the panel to none of the
// classes that they sew to c with n edges only (trousers, which want a
// jumpsuit's waist in halves); the most probable is kept. A panel split is
// not merged. `merges` (optional) receives the first edge of each pair
// merged, numbered as before.
std::vector<Stitch> predict_stitches_splitting(const StitchMlp& model, const StitchModelInfo& info, Pattern& pattern,
                                               double threshold, std::vector<EdgeRef>* splits = nullptr,
                                               std::vector<EdgeRef>* merges = nullptr);

// The read-out of predict_stitches from scored pairs: those above the
// threshold most probable first, each edge in one stitch, within the kinds
// of seam; a stitch gives way to two sure ones that its edges would
// otherwise block; then panels left apart are joined.
std::vector<Stitch> select_stitches(const Pattern& pattern, const StitchModelInfo& info, std::vector<ScoredPair> scored,
                                    double threshold);

}  // namespace nt::nn
