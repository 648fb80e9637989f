// SPDX-License-Identifier: BSD-3-Clause
#include "nn/model_file.hpp"

#include "garment/atomic_file.hpp"
#include "garment/errors.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace nt::nn {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

constexpr const char* kWeights = "weights.pt";
constexpr const char* kDescription = "model.json";

Json encoder_json(const PointEncoderOptions& o) {
  return {{"hidden", o.hidden}, {"features", o.features}, {"k", o.k}, {"xyz_skip", o.xyz_skip}};
}
Json decoder_json(const PanelDecoderOptions& o) {
  return {{"code", o.code},
          {"hidden", o.hidden},
          {"layers", o.layers},
          {"max_edges", o.max_edges},
          {"edge_features", o.edge_features},
          {"placement", o.placement}};
}

// Reads model.json's keys with errors that name the file and the key.
class Reader {
 public:
  Reader(const Json& j, std::string where) : j_(j), where_(std::move(where)) {}
  Reader at(const std::string& key) const {
    if (!j_.is_object() || !j_.contains(key)) fail(key, "missing");
    return Reader(j_.at(key), where_ + "." + key);
  }
  template <typename T>
  T get(const std::string& key) const {
    const Reader r = at(key);
    try {
      return r.j_.get<T>();
    } catch (const nlohmann::json::exception&) {
      fail(key, "has the wrong type");
    }
  }
  const Json& json() const { return j_; }

 private:
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw std::runtime_error(where_ + "." + key + ": " + what);
  }
  const Json& j_;
  std::string where_;
};

PointEncoderOptions read_encoder(const Reader& r) {
  PointEncoderOptions o;
  o.hidden = r.get<std::vector<int64_t>>("hidden");
  o.features = r.get<int64_t>("features");
  o.k = r.get<int64_t>("k");
  o.xyz_skip = r.get<bool>("xyz_skip");
  return o;
}
PanelDecoderOptions read_decoder(const Reader& r) {
  PanelDecoderOptions o;
  o.code = r.get<int64_t>("code");
  o.hidden = r.get<int64_t>("hidden");
  o.layers = r.get<int64_t>("layers");
  o.max_edges = r.get<int64_t>("max_edges");
  o.edge_features = r.get<int64_t>("edge_features");
  o.placement = r.get<int64_t>("placement");
  return o;
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FileError(file.string() + ": cannot open for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

Json read_description(const fs::path& folder) {
  const fs::path file = folder / kDescription;
  try {
    return Json::parse(read_text(file));
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(file.string() + ": not valid JSON: " + e.what());
  }
}

Json shape_info_json(const ShapeModelInfo& info) {
  return {{"representation", kShapeRepresentation},
          {"panel_classes", Json::parse(info.classes.format())},
          {"standardization", Json::parse(format_standardization(info.stats))},
          {"presence_groups", info.presence_groups.groups},
          {"training", Json::parse(info.training_json)}};
}

ShapeModelInfo read_shape_info(const Json& j, const fs::path& file) {
  const Reader r(j, file.string() + ":");
  if (!j.contains("representation") || !j["representation"].is_number_integer() ||
      j["representation"].get<int>() != kShapeRepresentation)
    throw std::runtime_error(file.string() + ": the model was made for representation " +
                             (j.contains("representation") ? j["representation"].dump() : std::string("1")) +
                             " of the patterns; this neuraltailor reads " + std::to_string(kShapeRepresentation) +
                             " (straight edges as (0.5, 0), presence and row logits, centred frame): train it again");
  ShapeModelInfo info;
  info.classes = PanelClasses::parse(r.at("panel_classes").json().dump(), file.string() + ": panel_classes");
  info.stats = parse_standardization(r.at("standardization").json().dump(), file.string());
  info.presence_groups.groups = r.get<std::vector<std::vector<int>>>("presence_groups");
  for (const auto& group : info.presence_groups.groups)
    for (int slot : group)
      if (slot < 0 || slot >= info.classes.size())
        throw std::runtime_error(file.string() + ": presence_groups: slot " + std::to_string(slot) +
                                 " is not one of the " + std::to_string(info.classes.size()) + " panel classes");
  info.training_json = r.at("training").json().dump();
  return info;
}

void write_folder(const fs::path& folder, torch::nn::Module& module, const Json& description) {
  std::error_code error;
  fs::create_directories(folder, error);
  if (error) throw FileError(folder.string() + ": cannot create the model folder: " + error.message());
  torch::serialize::OutputArchive archive;
  module.save(archive);
  std::ostringstream weights;
  archive.save_to(weights);
  write_file_atomic(folder / kWeights, weights.str());
  write_file_atomic(folder / kDescription, description.dump(2) + "\n");
}

std::string shape_text(const std::vector<int64_t>& sizes) {
  std::string text = "[";
  for (std::size_t i = 0; i < sizes.size(); ++i) text += (i ? ", " : "") + std::to_string(sizes[i]);
  return text + "]";
}

void read_weights(const fs::path& folder, torch::nn::Module& module) {
  const fs::path file = folder / kWeights;
  if (!fs::exists(file)) throw FileError(file.string() + ": missing (the model's weights)");
  // Loading replaces tensors whatever their sizes: compare against the architecture's own.
  std::vector<std::pair<std::string, std::vector<int64_t>>> expected;
  for (const auto& p : module.named_parameters()) expected.emplace_back(p.key(), p.value().sizes().vec());
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(file.string());
    module.load(archive);
  } catch (const c10::Error& e) {
    throw std::runtime_error(file.string() + ": weights do not fit the architecture in " + kDescription + ": " +
                             e.what_without_backtrace());
  }
  const auto loaded = module.named_parameters();
  for (const auto& [name, sizes] : expected) {
    const std::vector<int64_t> found = loaded[name].sizes().vec();
    if (found != sizes)
      throw std::runtime_error(file.string() + ": parameter '" + name + "' has shape " + shape_text(found) +
                               " but the architecture in " + kDescription + " needs " + shape_text(sizes));
  }
}

Json expect_architecture(const fs::path& folder, const std::string& wanted) {
  Json j = read_description(folder);
  const std::string found = Reader(j, (folder / kDescription).string() + ":").get<std::string>("architecture");
  if (found != wanted)
    throw std::runtime_error((folder / kDescription).string() + ": architecture is '" + found + "', expected '" +
                             wanted + "'");
  return j;
}

void check_classes(int64_t model_classes, const PanelClasses& classes) {
  if (model_classes != classes.size())
    throw std::invalid_argument("save_model: the model predicts " + std::to_string(model_classes) +
                                " panel classes but the class list has " + std::to_string(classes.size()));
}

}  // namespace

void save_model(const fs::path& folder, NeuralTailor& model, const ShapeModelInfo& info) {
  const NeuralTailorOptions& o = model->options();
  check_classes(o.panel_classes, info.classes);
  Json d = {{"architecture", "neuraltailor"},
            {"sizes",
             {{"encoder", encoder_json(o.encoder)},
              {"attention_hidden", o.attention_hidden},
              {"panel_classes", o.panel_classes},
              {"decoder", decoder_json(o.decoder)}}}};
  d.update(shape_info_json(info));
  write_folder(folder, *model, d);
}

void save_model(const fs::path& folder, LstmBaseline& model, const ShapeModelInfo& info) {
  const LstmBaselineOptions& o = model->options();
  check_classes(o.panel_classes, info.classes);
  Json d = {{"architecture", "lstm_baseline"},
            {"sizes",
             {{"encoder", encoder_json(o.encoder)},
              {"panel_classes", o.panel_classes},
              {"pattern_lstm_layers", o.pattern_lstm_layers},
              {"stitch_tags", o.stitch_tags},
              {"decoder", decoder_json(o.decoder)}}}};
  d.update(shape_info_json(info));
  write_folder(folder, *model, d);
}

void save_model(const fs::path& folder, StitchMlp& model, const StitchModelInfo& info) {
  const StitchMlpOptions& o = model->options();
  if (static_cast<int64_t>(info.feature_min.size()) != o.in || static_cast<int64_t>(info.feature_range.size()) != o.in)
    throw std::invalid_argument("save_model: the stitch model takes " + std::to_string(o.in) +
                                " features; the statistics must have as many");
  Json d = {{"architecture", "stitch_mlp"},    {"sizes", {{"in", o.in}, {"hidden", o.hidden}}},
            {"feature_min", info.feature_min}, {"feature_range", info.feature_range},
            {"threshold", info.threshold},     {"training", Json::parse(info.training_json)}};
  if (!info.seams.empty()) {
    d["seams"] = Json::array();
    for (const SeamKind& k : info.seams)
      d["seams"].push_back({k.class_a, k.edge_a, k.edges_a, k.class_b, k.edge_b, k.edges_b});
  }
  write_folder(folder, *model, d);
}

std::string model_architecture(const fs::path& folder) {
  return Reader(read_description(folder), (folder / kDescription).string() + ":").get<std::string>("architecture");
}

LoadedNeuralTailor load_neuraltailor(const fs::path& folder) {
  const Json j = expect_architecture(folder, "neuraltailor");
  const fs::path file = folder / kDescription;
  const Reader sizes = Reader(j, file.string() + ":").at("sizes");
  NeuralTailorOptions o;
  o.encoder = read_encoder(sizes.at("encoder"));
  o.attention_hidden = sizes.get<std::vector<int64_t>>("attention_hidden");
  o.panel_classes = sizes.get<int64_t>("panel_classes");
  o.decoder = read_decoder(sizes.at("decoder"));
  LoadedNeuralTailor out{NeuralTailor(o), read_shape_info(j, file)};
  read_weights(folder, *out.model);
  return out;
}

LoadedLstmBaseline load_lstm_baseline(const fs::path& folder) {
  const Json j = expect_architecture(folder, "lstm_baseline");
  const fs::path file = folder / kDescription;
  const Reader sizes = Reader(j, file.string() + ":").at("sizes");
  LstmBaselineOptions o;
  o.encoder = read_encoder(sizes.at("encoder"));
  o.panel_classes = sizes.get<int64_t>("panel_classes");
  o.pattern_lstm_layers = sizes.get<int64_t>("pattern_lstm_layers");
  o.stitch_tags = sizes.get<bool>("stitch_tags");
  o.decoder = read_decoder(sizes.at("decoder"));
  LoadedLstmBaseline out{LstmBaseline(o), read_shape_info(j, file)};
  read_weights(folder, *out.model);
  return out;
}

LoadedStitchMlp load_stitch_mlp(const fs::path& folder) {
  const Json j = expect_architecture(folder, "stitch_mlp");
  const Reader r(j, (folder / kDescription).string() + ":");
  StitchMlpOptions o;
  o.in = r.at("sizes").get<int64_t>("in");
  o.hidden = r.at("sizes").get<std::vector<int64_t>>("hidden");
  StitchModelInfo info;
  info.feature_min = r.get<std::vector<double>>("feature_min");
  info.feature_range = r.get<std::vector<double>>("feature_range");
  info.threshold = j.contains("threshold") ? r.get<double>("threshold") : 0.5;
  info.training_json = r.at("training").json().dump();
  if (j.contains("seams")) {
    const std::string where = (folder / kDescription).string() + ": seams";
    if (!j["seams"].is_array()) throw std::runtime_error(where + ": expected a list");
    for (std::size_t i = 0; i < j["seams"].size(); ++i) {
      const Json& e = j["seams"][i];
      const bool ok = e.is_array() && e.size() == 6 && e[0].is_string() && e[3].is_string() &&
                      e[1].is_number_integer() && e[2].is_number_integer() && e[4].is_number_integer() &&
                      e[5].is_number_integer();
      if (!ok)
        throw std::runtime_error(where + "[" + std::to_string(i) +
                                 "]: expected [class, edge, edges, class, edge, edges], got " + e.dump());
      info.seams.insert({e[0].get<std::string>(), e[1].get<int>(), e[2].get<int>(), e[3].get<std::string>(),
                         e[4].get<int>(), e[5].get<int>()});
    }
  }
  LoadedStitchMlp out{StitchMlp(o), info};
  read_weights(folder, *out.model);
  return out;
}

}  // namespace nt::nn
