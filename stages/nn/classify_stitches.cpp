// SPDX-License-Identifier: BSD-3-Clause
#include "garment/validate.hpp"
#include "nn/stitch_model.hpp"
#include "pipeline/registry.hpp"
#include "stages/nn/model_option.hpp"

namespace nt {

class ClassifyStitches : public Stage {
  ModelOption model_;
  double threshold_ = -1;
  bool split_edges_ = true;

  void declare(Params& p) override {
    model_.declare(p);
    p.add("threshold", &threshold_, -1.0,
          "Edge pairs more probable than this are stitched; -1: the model's own, tuned on validation")
        .range(-1, 1);
    p.add("split_edges", &split_edges_, true,
          "Split an edge in two where a panel has one edge too few for the seams its classes make (a tee's hem "
          "sewn to trousers' two waist halves), or merge two into one where it has one too many (a bodice's waist read "
          "in "
          "two halves beside a waistband); the split or merge whose stitches are most probable is kept");
  }
  void prepare() override {
    if (!model_.get().stitch) throw StageError(model_.folder.string() + ": no stitch model (stitch/) in the folder");
  }
  Needs needs() const override { return Data::Panels; }
  Data provides() const override { return Data::Stitches; }

  void run(Packet& packet) const override {
    const LoadedModels& m = model_.get();
    const double threshold = threshold_ < 0 ? m.stitch_info.threshold : threshold_;
    std::vector<EdgeRef> splits, merges;
    packet.pattern->stitches = without_torch_trace([&] {
      return split_edges_
                 ? nn::predict_stitches_splitting(m.stitch, m.stitch_info, *packet.pattern, threshold, &splits, &merges)
                 : nn::predict_stitches(m.stitch, m.stitch_info, *packet.pattern, threshold);
    });
    for (const EdgeRef& e : splits)
      packet.warnings.push_back({name(), "panel " + e.panel + ": edge " + std::to_string(e.edge) +
                                             " split in two, to be sewn as its classes are"});
    for (const EdgeRef& e : merges)
      packet.warnings.push_back({name(), "panel " + e.panel + ": edge " + std::to_string(e.edge) +
                                             " and the next merged into one, to be sewn as its classes are"});
    validate(*packet.pattern, "the predicted pattern");
  }
};

NT_REGISTER_STAGE(ClassifyStitches, "nn.classify_stitches",
                  "Stitches between the predicted panels' edges (stitch MLP)");

}  // namespace nt
