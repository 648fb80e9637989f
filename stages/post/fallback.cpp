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
// model's training types, and the first model everywhere else. With
// `second_opinions: N`, where the first alternative reads other classes but
// its pattern cannot be sewn, alternatives 2 to N (in the default, the same
// model on the cloud with a little noise: its predictions vary from one
// sample of the surface to the next) predict in turn, and the first that also
// reads other classes than the first prediction and sews is kept; where the
// first pattern cannot be sewn, those come last, after the alternatives
// listed after them. Classes the read-out settles from the panels' shapes
// (`settled_classes`: a front in two halves or one) do not count as
// disagreement.
//
//   - stage: post.refit
//   - stage: post.fallback
//     with: {pipelines: [fallback/neuraltailor_parts_outfits.yaml]}
#include "pipeline/config.hpp"
#include "pipeline/pipeline.hpp"
#include "pipeline/registry.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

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

// The sorted `classes` less those in `dropped`.
std::vector<std::string> without(std::vector<std::string> classes, const std::vector<std::string>& dropped) {
  classes.erase(std::remove_if(classes.begin(), classes.end(),
                               [&](const std::string& c) {
                                 return std::find(dropped.begin(), dropped.end(), c) != dropped.end();
                               }),
                classes.end());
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

// What each alternative tried said, as one sentence.
std::string joined(const std::vector<std::string>& tried) {
  std::string text;
  for (const auto& t : tried) text += (text.empty() ? "" : "; ") + t;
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
  int second_opinions_ = 1;
  std::vector<std::string> settled_;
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
                 "predicts every input, and where its panel classes differ from the first prediction's "
                 "(settled_classes aside) its pattern is kept if it sews (otherwise as first_sewn)");
    p.add("second_opinions", &second_opinions_, 1,
          "disagreement: how many of the first pipelines give the second opinion. Where the first of them reads "
          "other panel classes but its pattern cannot be sewn, the next ones (the same model on a jittered cloud, "
          "say) predict in turn, and the first that also reads other classes than the first prediction and sews "
          "is kept. Where the pattern cannot be sewn they are asked last, after the pipelines listed after them")
        .min(1);
    p.add("settled_classes", &settled_, {},
          "disagreement: panel classes whose presence the read-out settles from the panels' shapes (top_front_left, "
          "by nn.decode_panels front_split_ratio, in every model asked): a second opinion that differs from the "
          "first prediction only in these reads the same classes, so the first prediction stands where it sews, "
          "and where it cannot be sewn that second opinion is the first fallback, as with first_sewn");
  }

  // How a second opinion that reads the same classes (settled_classes aside) is described.
  static std::string same_classes_note(const Packet& first, const Packet& second) {
    const std::string difference = class_difference(panel_classes(first), panel_classes(second));
    return difference.empty() ? "reads the same panel classes"
                              : "reads the same panel classes but for " + difference + ", which the read-out settles";
  }

  void prepare() override {
    if (files_.empty()) throw StageError("'pipelines' lists no config file to fall back on");
    if (second_opinions_ > 1 && choose_ != "disagreement")
      throw StageError("second_opinions is for choose: disagreement (choose is " + choose_ + ")");
    if (!settled_.empty() && choose_ != "disagreement")
      throw StageError("settled_classes is for choose: disagreement (choose is " + choose_ + ")");
    if (size_t(second_opinions_) > files_.size())
      throw StageError("second_opinions is " + std::to_string(second_opinions_) + " but 'pipelines' lists " +
                       std::to_string(files_.size()));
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
    // An alternative that reads the cloud with noise (noise.gaussian) is
    // fit-checked, and written, with the input's cloud, the one measured.
    if (again.cloud && packet.cloud && again.cloud != packet.cloud && again.cloud->size() == packet.cloud->size())
      again.cloud = packet.cloud;
    return again;
  }
  void check_fit(Packet& again, size_t i) const {
    const size_t last = pipelines_[i].stages().size() - 1;
    pipelines_[i].run(again, last, last + 1);
  }

  // The order the alternatives are asked in where the pattern cannot be sewn:
  // the first, those after the second opinions, then the other second
  // opinions (the same model again, in the default: a last resort, after
  // another model).
  std::vector<size_t> fallback_order() const {
    std::vector<size_t> order{0};
    for (size_t i = size_t(second_opinions_); i < pipelines_.size(); ++i) order.push_back(i);
    for (size_t i = 1; i < size_t(second_opinions_); ++i) order.push_back(i);
    return order;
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

  // choose: disagreement. Here "the same classes" are those of the first
  // prediction, settled_classes aside. The first alternative predicts; where
  // it reads other panel classes its pattern is fit-checked and, if it sews,
  // replaces the first one (true). Where it cannot be sewn, the other second
  // opinions predict in turn, and the first of them that reads other classes
  // than the first prediction and sews replaces it. Where the first
  // alternative reads the same classes its prediction is left in `pending`,
  // for the fallbacks to reuse (as are the other second opinions' that read
  // the same classes). Each alternative asked is marked in `asked`, and what
  // became of it that did not replace the prediction is added to `tried`.
  bool second_opinion(Packet& packet, std::vector<std::optional<Packet>>& pending, std::vector<bool>& asked,
                      std::vector<std::string>& tried) const {
    const std::vector<std::string> first_classes = panel_classes(packet);
    const std::vector<std::string> first_garment = without(first_classes, settled_);
    for (size_t i = 0; i < size_t(second_opinions_); ++i) {
      const std::string file = files_[i].filename().string();
      asked[i] = true;
      try {
        Packet second = predict_again(packet, i);
        const std::vector<std::string> second_classes = panel_classes(second);
        if (without(second_classes, settled_) == first_garment) {
          pending[i] = std::move(second);
          if (i == 0) return false;
          tried.push_back(file + " " + same_classes_note(packet, *pending[i]));
          continue;
        }
        check_fit(second, i);
        if (sewn(second)) {
          adopt(packet, std::move(second), i,
                file + " reads other panel classes (" + class_difference(first_classes, second_classes) + ")" +
                    (sewn(packet) ? "" : ", the first pattern cannot be sewn") + ", and its pattern sews" +
                    (tried.empty() ? "" : " (before it: " + joined(tried) + ")"));
          return true;
        }
        tried.push_back(file + " reads other panel classes, but its pattern cannot be sewn");
      } catch (const std::exception& e) {
        tried.push_back(file + " failed: " + error_text(e));
        // A second opinion that fails on every input would otherwise go unnoticed where the first pattern sews.
        if (sewn(packet)) packet.warnings.push_back({name(), "fallback: the second opinion, " + tried.back()});
        if (i == 0) return false;  // the other second opinions are asked only where the first read other classes
      }
    }
    return false;
  }

  void run(Packet& packet) const override {
    if (!packet.metrics.count("refit.sewn"))
      throw StageError("no fit check to act on: put post.refit before post.fallback");
    const bool closest = choose_ == "closest";
    std::vector<std::string> tried;
    // disagreement: the second opinions' predictions that read the same classes (settled_classes aside), and
    // which were asked
    std::vector<std::optional<Packet>> pending(pipelines_.size());
    std::vector<bool> asked(pipelines_.size(), false);
    if (choose_ == "disagreement") {
      if (second_opinion(packet, pending, asked, tried)) return;
      if (sewn(packet)) {
        packet.metadata["fallback"] =
            pending[0] ? "not needed: " + files_[0].filename().string() + " " + same_classes_note(packet, *pending[0])
                       : "kept: " + joined(tried);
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
    // An alternative the second opinion already heard out is not asked again
    // (one that read the same classes answers from `pending`).
    for (const size_t i : fallback_order()) {
      if (asked[i] && !pending[i]) continue;
      const std::string name = files_[i].filename().string();
      std::optional<Packet> again;
      try {
        again.emplace(pending[i] ? std::move(*pending[i]) : predict_again(packet, i));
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
    const std::string why = joined(tried);
    packet.metadata["fallback"] = "none sews: " + why;
    packet.warnings.push_back(
        {name(), "fallback: no alternative pattern sews (" + why + "); the first prediction is kept"});
  }
};

NT_REGISTER_STAGE(Fallback, "post.fallback",
                  "Where post.refit found the pattern cannot be sewn (or another model reads other panel classes), "
                  "predict again with other pipelines and keep the first that sews");

}  // namespace nt
