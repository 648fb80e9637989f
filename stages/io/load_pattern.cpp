// SPDX-License-Identifier: BSD-3-Clause
#include "garment/panel_classes.hpp"
#include "garment/specification.hpp"
#include "pipeline/registry.hpp"

namespace nt {

class LoadPattern : public Stage {
  std::filesystem::path classes_file_;
  PanelClasses classes_ = PanelClasses::defaults();

  void declare(Params& p) override {
    p.add("panel_classes", &classes_file_, std::filesystem::path(),
          "Panel class list (JSON) for naming panels without a class; default: the 23 classes")
        .must_exist();
  }
  void prepare() override {
    if (!classes_file_.empty()) classes_ = PanelClasses::load(classes_file_);
  }
  Data provides() const override { return Data::Truth; }

  void run(Packet& packet) const override {
    packet.truth = read_specification(packet.source);
    assign_panel_classes(*packet.truth, classes_);
  }
};

NT_REGISTER_STAGE(LoadPattern, "io.load_pattern", "Read a sewing pattern (specification.json) as the packet's pattern");

}  // namespace nt
