// SPDX-License-Identifier: BSD-3-Clause
// post.fallback: a second opinion where the fit check failed. After post.refit,
// a pattern that could not be sewn is predicted again by other pipelines (each
// a config file whose stages start from the aligned, resampled cloud: the nn
// stages of another model, post.symmetry, post.refit), one after the other; the
// first whose pattern sews replaces it. A pattern that sews is kept as it is,
// so the cost is paid only where the first prediction failed. When no
// alternative sews either, the first prediction stays, with its warning.
// With `choose: closest` every alternative runs, and of the patterns that sew
// the one whose drape lies closest to the input is kept. With `choose:
// disagreement` the first alternative predicts every input too (its networks
// only, its fit check where it matters): where its panel classes differ from
// the first prediction's, the two models disagree about what garment this is,
// and its pattern is kept if it sews. The default pipeline uses this to let
// the model trained on parts and outfits answer for garments unlike the first
// model's training types, and the first model everywhere else.
//
//   - stage: post.refit
//   - stage: post.fallback
//     with: {pipelines: [fallback/neuraltailor_parts_outfits.yaml]}
#include "pipeline/config.hpp"
#include "pipeline/pipeline.hpp"
#include "pipeline/registry.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace nt {
namespace {

// The panel classes of a prediction, sorted (nn.decode_panels names each panel by its class).
std::vector<std::string> panel_classes(const Packet& packet) {
  std::vector<std::string> classes;
  if (packet.pattern)
    for (const Panel& panel : packet.pattern->panels)
      classes.push_back(panel.panel_class.empty() ? panel.name : panel.panel_class);
  std::sort(classes.begin(), classes.end());
  return classes;
}

// What `b` has that `a` has not, as "+x +y", then what it lacks, as "-z" (sorted lists).
std::string class_difference(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  std::vector<std::string> added, missing;
  std::set_difference(b.begin(), b.end(), a.begin(), a.end(), std::back_inserter(added));
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(missing));
  std::string text;
  for (const auto& c : added) text += (text.empty() ? "+" : " +") + c;
  for (const auto& c : missing) text += (text.empty() ? "-" : " -") + c;
  return text;
}

bool sewn(const Packet& packet) {
  const auto m = packet.metrics.find("refit.sewn");
  return m != packet.metrics.end() && m->second == 1;
}

// How far the sewn pattern's drape lies from the input (post.refit's Chamfer distance).
double chamfer_cm(const Packet& packet) {
  const auto m = packet.metrics.find("refit.chamfer_cm");
  return m == packet.metrics.end() ? std::numeric_limits<double>::infinity() : m->second;
}

// The fit check's results of the pattern being replaced.
template <class Map>
void erase_refit(Map& map) {
  for (auto it = map.begin(); it != map.end();)
    it = it->first.rfind("refit.", 0) == 0 || it->first == "note.refit" ? map.erase(it) : std::next(it);
}

}  // namespace

class Fallback : public Stage {
  std::vector<std::filesystem::path> files_;
  std::string choose_;
  std::vector<Pipeline> pipelines_;
  // The stages each alternative runs (the nn stages, post.symmetry,
  // post.refit): what they said of the first prediction goes with it.
  std::vector<std::set<std::string>> prediction_stages_;

  void declare(Params& p) override {
    p.add("pipelines", &files_, {},
          "Config files (relative to this file) of the alternatives, in order; each runs from the aligned cloud "
          "and must end with post.refit")
        .must_exist();
    p.add_choice("choose", &choose_, "first_sewn", {"first_sewn", "closest", "disagreement"},
                 "first_sewn: only where the pattern cannot be sewn, the first alternative whose pattern sews; "
                 "closest: every alternative runs, and of the patterns that sew (the first one included) the one "
                 "whose drape lies closest to the input (Chamfer) is kept; disagreement: the first alternative "
                 "predicts every input, and where its panel classes differ from the first prediction's its pattern "
                 "is kept if it sews (otherwise as first_sewn)");
  }

  void prepare() override {
    if (files_.empty()) throw StageError("'pipelines' lists no config file to fall back on");
    pipelines_.clear();
    prediction_stages_.clear();
    // The fallback files being loaded on this thread, outermost first: one that
    // leads back to itself through post.fallback would load forever.
    thread_local std::vector<std::filesystem::path> loading;
    for (const auto& file : files_) {
      const std::filesystem::path canonical = std::filesystem::weakly_canonical(file);
      if (std::find(loading.begin(), loading.end(), canonical) != loading.end())
        throw StageError(file.string() + ": a fallback pipeline leads back to itself (through post.fallback)");
      loading.push_back(canonical);
      struct Pop {
        std::vector<std::filesystem::path>& v;
        ~Pop() { v.pop_back(); }
      } pop{loading};
      Pipeline p = Pipeline::from_config(read_yaml(file), {}, Data::Geometry | Data::Cloud | Data::Alignment);
      const auto& stages = p.stages();
      if (stages.empty() || stages.back().stage->name() != "post.refit")
        throw StageError(file.string() + ": a fallback pipeline must end with post.refit (its fit check decides)");
      prediction_stages_.emplace_back();
      for (const auto& slot : stages) prediction_stages_.back().insert(slot.stage->name());
      pipelines_.push_back(std::move(p));
    }
  }

  Needs needs() const override { return Data::Stitches; }

  // The packet as it was before the prediction, predicted again by pipeline i
  // up to its fit check (its last stage), which check_fit then runs.
  Packet predict_again(const Packet& packet, size_t i) const {
    Packet again = packet;
    again.codes.resize(0, 0);
    again.attention.resize(0, 0);
    again.pattern.reset();
    again.open_loops.clear();
    again.warnings.clear();
    erase_refit(again.metrics);
    erase_refit(again.metadata);
    pipelines_[i].run(again, 0, pipelines_[i].stages().size() - 1);
    return again;
  }
  void check_fit(Packet& again, size_t i) const {
    const size_t last = pipelines_[i].stages().size() - 1;
    pipelines_[i].run(again, last, last + 1);
  }

  // `chosen` replaces `packet`, keeping the warnings that were not about the prediction.
  void adopt(Packet& packet, Packet chosen, size_t i, const std::string& note) const {
    std::vector<Warning> warnings;
    for (const Warning& w : packet.warnings)
      if (!prediction_stages_[i].count(w.stage)) warnings.push_back(w);
    warnings.insert(warnings.end(), chosen.warnings.begin(), chosen.warnings.end());
    chosen.warnings = std::move(warnings);
    chosen.metadata["fallback"] = files_[i].string();
    chosen.metadata["note.fallback"] = "fallback: " + note;
    packet = std::move(chosen);
  }

  // choose: disagreement. The first alternative predicts; where it reads other
  // panel classes its pattern is fit-checked and, if it sews, replaces the
  // first one (true). Where it reads the same classes its prediction is left
  // in `pending`, for the fallbacks to reuse; otherwise what became of it is
  // added to `tried`.
  bool second_opinion(Packet& packet, std::optional<Packet>& pending, std::vector<std::string>& tried) const {
    const std::string file = files_[0].filename().string();
    try {
      Packet second = predict_again(packet, 0);
      const std::vector<std::string> first_classes = panel_classes(packet), second_classes = panel_classes(second);
      if (second_classes == first_classes) {
        pending = std::move(second);
        return false;
      }
      check_fit(second, 0);
      if (sewn(second)) {
        adopt(packet, std::move(second), 0,
              file + " reads other panel classes (" + class_difference(first_classes, second_classes) + ")" +
                  (sewn(packet) ? "" : ", the first pattern cannot be sewn") + ", and its pattern sews");
        return true;
      }
      tried.push_back(file + " reads other panel classes, but its pattern cannot be sewn");
    } catch (const std::exception& e) {
      tried.push_back(file + " failed: " + error_text(e));
      // A second opinion that fails on every input would otherwise go unnoticed where the first pattern sews.
      if (sewn(packet)) packet.warnings.push_back({name(), "fallback: the second opinion, " + tried.back()});
    }
    return false;
  }

  void run(Packet& packet) const override {
    if (!packet.metrics.count("refit.sewn"))
      throw StageError("no fit check to act on: put post.refit before post.fallback");
    const bool closest = choose_ == "closest";
    std::vector<std::string> tried;
    std::optional<Packet> pending;  // disagreement: the first alternative's prediction, where it agreed
    if (choose_ == "disagreement") {
      if (second_opinion(packet, pending, tried)) return;
      if (sewn(packet)) {
        packet.metadata["fallback"] =
            pending ? "not needed: " + files_[0].filename().string() + " reads the same panel classes"
                    : "kept: " + tried.back();
        return;
      }
    }
    if (!closest && sewn(packet)) {
      packet.metadata["fallback"] = "not needed";
      return;
    }
    std::optional<Packet> best;
    size_t best_index = 0;
    double best_cm = sewn(packet) ? chamfer_cm(packet) : std::numeric_limits<double>::infinity();
    // An alternative the second opinion already heard out is not asked again.
    for (size_t i = tried.empty() ? 0 : 1; i < pipelines_.size(); ++i) {
      const std::string name = files_[i].filename().string();
      std::optional<Packet> again;
      try {
        again.emplace(i == 0 && pending ? std::move(*pending) : predict_again(packet, i));
        check_fit(*again, i);
      } catch (const std::exception& e) {
        tried.push_back(name + " failed: " + error_text(e));
        continue;
      }
      if (!sewn(*again)) {
        tried.push_back(name + " cannot be sewn either");
        continue;
      }
      if (!closest) {
        adopt(packet, std::move(*again), i, "the first pattern could not be sewn; " + name + "'s sews");
        return;
      }
      if (chamfer_cm(*again) < best_cm) {
        best_cm = chamfer_cm(*again);
        best = std::move(again);
        best_index = i;
      }
    }
    if (best) {
      char note[160];
      std::snprintf(note, sizeof note, "%s's pattern drapes closest to the input (%.1f cm)",
                    files_[best_index].filename().c_str(), best_cm);
      adopt(packet, std::move(*best), best_index, note);
      return;
    }
    if (sewn(packet)) {
      packet.metadata["fallback"] = "kept: the first pattern drapes closest to the input";
      return;
    }
    std::string why;
    for (const auto& t : tried) why += (why.empty() ? "" : "; ") + t;
    packet.metadata["fallback"] = "none sews: " + why;
    packet.warnings.push_back({name(), "fallback: no alternative pattern sews (" + why + "); the first prediction is kept"});
  }
};

NT_REGISTER_STAGE(Fallback, "post.fallback",
                  "Where post.refit found the pattern cannot be sewn (or another model reads other panel classes), "
                  "predict again with other pipelines and keep the first that sews");

}  // namespace nt
