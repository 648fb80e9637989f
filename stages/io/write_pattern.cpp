#include "garment/specification.hpp"
#include "garment/svg.hpp"
#include "garment/validate.hpp"
#include "pipeline/registry.hpp"
#include "stages/io/output_file.hpp"

namespace nt {

class WritePattern : public Stage {
  std::vector<std::string> formats_;
  std::string source_;
  bool required_ = true;

  void declare(Params& p) override {
    p.add("formats", &formats_, {"json", "svg"}, "What to write: json (specification.json), svg (pattern.svg)")
        .choices({"json", "svg"});
    p.add_choice("source", &source_, "auto", {"auto", "prediction", "truth"},
                 "Which pattern: the prediction, the ground truth, or auto (the prediction when there is one)");
    p.add("required", &required_, true,
          "An input without such a pattern is an error; false: write nothing for it and add a warning");
  }
  Needs needs() const override { return Needs::one_of(Data::Panels | Data::Truth); }

  void run(Packet& packet) override {
    const Pattern* pattern = nullptr;
    if (source_ != "truth" && packet.pattern) pattern = &*packet.pattern;
    else if (source_ != "prediction" && packet.truth) pattern = &*packet.truth;
    if (!pattern) {
      const std::string why = packet.source.string() + ": no " +
                              (source_ == "auto" ? std::string("predicted or ground-truth") : source_) +
                              " pattern to write (no prediction stage, and no specification.json beside the input)";
      if (required_) throw StageError(why);
      packet.warnings.push_back(why);
      return;
    }
    validate(*pattern, packet.source.string());
    for (const auto& f : formats_) {
      if (f == "json") write_specification(*pattern, output_file(packet, "specification.json"));
      if (f == "svg") write_svg(*pattern, output_file(packet, "pattern.svg"));
    }
  }
};

NT_REGISTER_STAGE(WritePattern, "io.write_pattern", "Write the pattern as specification.json and an SVG drawing");

}  // namespace nt
