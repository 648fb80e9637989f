// SPDX-License-Identifier: BSD-3-Clause
#include "pipeline/registry.hpp"
#include "stages/synth/body_option.hpp"
#include "synth/garment_type.hpp"

#include <map>

namespace nt {

class SampleDesign : public Stage {
  std::filesystem::path types_dir_;
  BodyOption body_;
  std::map<std::string, synth::GarmentType> types_;

  void declare(Params& p) override {
    p.add("types", &types_dir_, std::filesystem::path(), "Folder of garment type files (<type>.yaml)").must_exist();
    body_.declare(p);
  }
  void prepare() override {
    if (types_dir_.empty()) throw StageError("option 'types' is required: the folder of garment type files");
    for (auto& t : synth::load_garment_types(types_dir_)) types_[t.name] = std::move(t);
    body_.model();
  }
  Needs needs() const override { return Data::Design; }
  Data provides() const override { return Data::Truth; }

  void run(Packet& packet) const override {
    const Design& design = *packet.design;
    const auto it = types_.find(design.type);
    if (it == types_.end()) throw StageError("no garment type \"" + design.type + "\" in " + types_dir_.string());
    Pattern pattern = synth::sample_pattern(it->second, design.seed, body_.model().landmarks);
    pattern.name = std::filesystem::path(packet.id).filename().string();
    packet.truth = std::move(pattern);
  }
};

NT_REGISTER_STAGE(SampleDesign, "synth.sample_design", "Sample a sewing pattern of a garment type (seeded)");

}  // namespace nt
