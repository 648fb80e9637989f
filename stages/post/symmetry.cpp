// SPDX-License-Identifier: BSD-3-Clause
// post.symmetry: the predicted pattern made left-right symmetric (garment/symmetry.hpp).
#include "garment/symmetry.hpp"
#include "pipeline/registry.hpp"

#include <sstream>

namespace nt {

class Symmetry : public Stage {
  SymmetryOptions o_;

  void declare(Params& p) override {
    p.add("pairs", &o_.pairs, true, "Mirror-average left-right pairs of panels (by class and mirrored 3D place)");
    p.add("placements", &o_.placements, true,
          "Place the two panels of a pair as mirror images in 3D (the mean rotation and centre of both)");
    p.add("self", &o_.self, true, "Make panels that nearly are their own mirror image (fronts, backs) symmetric");
    p.add("stitches", &o_.stitches, true,
          "Add the mirror image of a stitch (the same seam on the other side) where both its edges are free");
    p.add("stitch_lengths", &o_.stitch_lengths, true,
          "Make the two edges of every stitch equally long, but where a panel's outline would then cross itself");
    p.add("pair_distance_cm", &o_.pair_distance_cm, 15.0,
          "A pair's 3D centres must mirror each other within this distance")
        .min(0);
    p.add("self_distance_cm", &o_.self_distance_cm, 3.0,
          "A panel counts as nearly symmetric within this mean vertex distance from its mirror image")
        .min(0);
  }
  Needs needs() const override { return Data::Panels; }

  void run(Packet& packet) const override {
    const SymmetryReport r = symmetrize(*packet.pattern, o_);
    std::ostringstream pairs;
    for (const auto& [a, b] : r.pairs) pairs << (pairs.tellp() > 0 ? " " : "") << a << "+" << b;
    packet.metadata["symmetry.pairs"] = pairs.str();
    packet.metadata["symmetry.self"] = std::to_string(r.self.size());
    packet.metadata["symmetry.stitches"] = std::to_string(r.stitches_equalized);
    packet.metadata["symmetry.stitches_added"] = std::to_string(r.stitches_added.size());
  }
};

NT_REGISTER_STAGE(Symmetry, "post.symmetry",
                  "Make the predicted pattern left-right symmetric: mirror pairs, symmetric panels, equal stitches");

}  // namespace nt
