// SPDX-License-Identifier: BSD-3-Clause
#include "nn/model_file.hpp"

#include "garment/atomic_file.hpp"
#include "garment/errors.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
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

// Sizes a model file may ask for: far above any trained here (the paper's
// widest layer has 250 units), far below what would exhaust the memory.
constexpr int64_t kMaxWidth = 2048;
constexpr int64_t kMaxLayers = 16;
constexpr int64_t kMaxPanelClasses = 256;
constexpr int64_t kMaxEdges = 64;
constexpr int64_t kMaxNeighbours = 128;
constexpr double kMaxOffsetCm = 1000;  // a point segmenter's offset: a garment is smaller

[[noreturn]] void fail_at(const std::string& where, const std::string& what) {
  throw std::runtime_error(where + ": " + what);
}

// A whole number in [lo, hi] (a float, or one out of range, is refused before it sizes anything).
int64_t whole_number(const Json& v, const std::string& where, int64_t lo, int64_t hi) {
  bool whole = v.is_number_integer();
  int64_t x = 0;
  if (v.is_number_unsigned()) {
    whole = v.get<uint64_t>() <= uint64_t(std::numeric_limits<int64_t>::max());
    if (whole) x = int64_t(v.get<uint64_t>());
  } else if (whole) {
    x = v.get<int64_t>();
  }
  if (!whole || x < lo || x > hi)
    fail_at(where,
            "expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " + v.dump());
  return x;
}

// A list of at most `max_count` whole numbers in [lo, hi].
std::vector<int64_t> whole_numbers(const Json& list, const std::string& where, int64_t lo, int64_t hi,
                                   std::size_t max_count) {
  if (!list.is_array() || list.size() > max_count)
    fail_at(where, "expected a list of at most " + std::to_string(max_count) + " whole numbers");
  std::vector<int64_t> out;
  for (std::size_t i = 0; i < list.size(); ++i)
    out.push_back(whole_number(list[i], where + "[" + std::to_string(i) + "]", lo, hi));
  return out;
}

// Reads model.json's keys with errors that name the file and the key.
class Reader {
 public:
  Reader(const Json& j, std::string where) : j_(j), where_(std::move(where)) {}
  Reader at(const std::string& key) const {
    if (!j_.is_object() || !j_.contains(key)) fail_at(where_ + "." + key, "missing");
    return Reader(j_.at(key), where_ + "." + key);
  }
  template <typename T>
  T get(const std::string& key) const {
    const Reader r = at(key);
    try {
      return r.j_.get<T>();
    } catch (const nlohmann::json::exception&) {
      fail_at(r.where_, "has the wrong type");
    }
  }
  int64_t integer(const std::string& key, int64_t lo, int64_t hi) const {
    const Reader r = at(key);
    return whole_number(r.j_, r.where_, lo, hi);
  }
  std::vector<int64_t> integers(const std::string& key, int64_t lo, int64_t hi) const {
    const Reader r = at(key);
    return whole_numbers(r.j_, r.where_, lo, hi, kMaxLayers);
  }
  // Exactly `count` finite numbers.
  std::vector<double> numbers(const std::string& key, std::size_t count) const {
    const Reader r = at(key);
    if (!r.j_.is_array() || r.j_.size() != count)
      fail_at(r.where_, "expected a list of " + std::to_string(count) + " numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < count; ++i) {
      const Json& x = r.j_[i];
      if (!x.is_number() || !std::isfinite(x.get<double>()))
        fail_at(r.where_ + "[" + std::to_string(i) + "]", "expected a finite number, got " + x.dump());
      out.push_back(x.get<double>());
    }
    return out;
  }
  const Json& json() const { return j_; }
  const std::string& where() const { return where_; }

 private:
  const Json& j_;
  std::string where_;
};

PointEncoderOptions read_encoder(const Reader& r) {
  PointEncoderOptions o;
  o.hidden = r.integers("hidden", 1, kMaxWidth);
  o.features = r.integer("features", 1, kMaxWidth);
  o.k = r.integer("k", 1, kMaxNeighbours);
  o.xyz_skip = r.get<bool>("xyz_skip");
  return o;
}
PanelDecoderOptions read_decoder(const Reader& r) {
  PanelDecoderOptions o;
  o.code = r.integer("code", 1, kMaxWidth);
  o.hidden = r.integer("hidden", 1, kMaxWidth);
  o.layers = r.integer("layers", 1, kMaxLayers);
  o.max_edges = r.integer("max_edges", 3, kMaxEdges);
  o.edge_features = r.integer("edge_features", 4, 8);  // 4, or 8 with the baseline's stitch tags
  if (o.edge_features != 4 && o.edge_features != 8) fail_at(r.where() + ".edge_features", "expected 4 or 8");
  o.placement = r.integer("placement", 7, 7);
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
  const Reader groups = r.at("presence_groups");
  if (!groups.json().is_array()) fail_at(groups.where(), "expected a list of lists of panel slots");
  for (std::size_t g = 0; g < groups.json().size(); ++g) {
    const std::vector<int64_t> slots = whole_numbers(groups.json()[g], groups.where() + "[" + std::to_string(g) + "]",
                                                     0, info.classes.size() - 1, std::size_t(info.classes.size()));
    info.presence_groups.groups.emplace_back(slots.begin(), slots.end());
  }
  if (!info.stats.rotation_reference.empty() && int(info.stats.rotation_reference.size()) != info.classes.size())
    throw std::runtime_error(file.string() + ": standardization.rotation_reference: " +
                             std::to_string(info.stats.rotation_reference.size()) + " references for " +
                             std::to_string(info.classes.size()) + " panel classes");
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
  auto kinds = [](const std::set<SeamKind>& seams) {
    Json list = Json::array();
    for (const SeamKind& k : seams) list.push_back({k.class_a, k.edge_a, k.edges_a, k.class_b, k.edge_b, k.edges_b});
    return list;
  };
  if (!info.seams.empty()) d["seams"] = kinds(info.seams);
  if (!info.garment_seams.empty()) {
    d["garment_seams"] = Json::array();
    for (const auto& [classes, seams] : info.garment_seams)
      d["garment_seams"].push_back({{"classes", classes}, {"seams", kinds(seams)}});
  }
  write_folder(folder, *model, d);
}

void save_model(const fs::path& folder, PointSegmenter& model, const PointSegmenterInfo& info) {
  const PointSegmenterOptions& o = model->options();
  if (int64_t(info.classes.size()) != o.panel_classes)
    throw std::invalid_argument("save_model: the point segmenter has " + std::to_string(o.panel_classes) +
                                " panel classes but the class list has " + std::to_string(info.classes.size()));
  Json offsets = Json::object();
  for (const auto& [name, m] : info.offsets) {
    Json row = Json::array();
    for (int i = 0; i < int(m.rows()); ++i)
      for (int j = 0; j < int(m.cols()); ++j) row.push_back(m(i, j));
    offsets[name] = row;
  }
  Json d = {{"architecture", "point_segmenter"},
            {"sizes",
             {{"features", o.features},
              {"hidden", o.hidden},
              {"panel_classes", o.panel_classes},
              {"garment_context", o.garment_context}}},
            {"panel_classes", info.classes},
            {"offsets", offsets},
            {"training", Json::parse(info.training_json)}};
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
  o.attention_hidden = sizes.integers("attention_hidden", 1, kMaxWidth);
  o.panel_classes = sizes.integer("panel_classes", 1, kMaxPanelClasses);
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
  o.panel_classes = sizes.integer("panel_classes", 1, kMaxPanelClasses);
  o.pattern_lstm_layers = sizes.integer("pattern_lstm_layers", 1, kMaxLayers);
  o.stitch_tags = sizes.get<bool>("stitch_tags");
  o.decoder = read_decoder(sizes.at("decoder"));
  LoadedLstmBaseline out{LstmBaseline(o), read_shape_info(j, file)};
  read_weights(folder, *out.model);
  return out;
}

namespace {

std::set<SeamKind> read_seam_kinds(const Json& list, const std::string& where) {
  if (!list.is_array()) throw std::runtime_error(where + ": expected a list");
  std::set<SeamKind> out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Json& e = list[i];
    const bool ok = e.is_array() && e.size() == 6 && e[0].is_string() && e[3].is_string() && e[1].is_number_integer() &&
                    e[2].is_number_integer() && e[4].is_number_integer() && e[5].is_number_integer();
    if (!ok)
      throw std::runtime_error(where + "[" + std::to_string(i) +
                               "]: expected [class, edge, edges, class, edge, edges], got " + e.dump());
    out.insert({e[0].get<std::string>(), e[1].get<int>(), e[2].get<int>(), e[3].get<std::string>(), e[4].get<int>(),
                e[5].get<int>()});
  }
  return out;
}

}  // namespace

LoadedStitchMlp load_stitch_mlp(const fs::path& folder) {
  const Json j = expect_architecture(folder, "stitch_mlp");
  const Reader r(j, (folder / kDescription).string() + ":");
  StitchMlpOptions o;
  o.in = r.at("sizes").integer("in", kEdgeInputs, kGeometryInputs);
  if (o.in != kEdgeInputs && o.in != kGeometryInputs)
    fail_at(r.at("sizes").at("in").where(), "must be " + std::to_string(kEdgeInputs) + " (the edges) or " +
                                         std::to_string(kGeometryInputs) + " (and their lengths and distance)");
  o.hidden = r.at("sizes").integers("hidden", 1, kMaxWidth);
  StitchModelInfo info;
  info.feature_min = r.numbers("feature_min", std::size_t(o.in));
  info.feature_range = r.numbers("feature_range", std::size_t(o.in));
  for (std::size_t i = 0; i < info.feature_range.size(); ++i)
    if (!(info.feature_range[i] > 0)) fail_at(r.where() + ".feature_range[" + std::to_string(i) + "]", "must be > 0");
  info.threshold = j.contains("threshold") ? r.get<double>("threshold") : 0.5;
  if (!(info.threshold > 0 && info.threshold < 1)) fail_at(r.where() + ".threshold", "must lie between 0 and 1");
  info.training_json = r.at("training").json().dump();
  const std::string file = (folder / kDescription).string();
  if (j.contains("seams")) info.seams = read_seam_kinds(j["seams"], file + ": seams");
  if (j.contains("garment_seams")) {
    const std::string where = file + ": garment_seams";
    if (!j["garment_seams"].is_array()) throw std::runtime_error(where + ": expected a list");
    for (std::size_t i = 0; i < j["garment_seams"].size(); ++i) {
      const Json& g = j["garment_seams"][i];
      const std::string at = where + "[" + std::to_string(i) + "]";
      const bool ok = g.is_object() && g.contains("classes") && g["classes"].is_array() && g.contains("seams") &&
                      std::all_of(g["classes"].begin(), g["classes"].end(), [](const Json& c) { return c.is_string(); });
      if (!ok) throw std::runtime_error(at + ": expected {\"classes\": [names], \"seams\": [kinds]}, got " + g.dump());
      std::vector<std::string> classes = g["classes"].get<std::vector<std::string>>();
      std::sort(classes.begin(), classes.end());
      info.garment_seams[classes] = read_seam_kinds(g["seams"], at + ".seams");
    }
  }
  LoadedStitchMlp out{StitchMlp(o), info};
  read_weights(folder, *out.model);
  return out;
}

LoadedPointSegmenter load_point_segmenter(const fs::path& folder) {
  const Json j = expect_architecture(folder, "point_segmenter");
  const Reader r(j, (folder / kDescription).string() + ":");
  PointSegmenterOptions o;
  o.features = r.at("sizes").integer("features", 1, kMaxWidth);
  o.hidden = r.at("sizes").integer("hidden", 1, kMaxWidth);
  o.panel_classes = r.at("sizes").integer("panel_classes", 1, kMaxPanelClasses);
  o.garment_context = r.at("sizes").get<bool>("garment_context");
  PointSegmenterInfo info;
  info.classes = r.get<std::vector<std::string>>("panel_classes");
  if (int64_t(info.classes.size()) != o.panel_classes)
    fail_at(r.at("panel_classes").where(), std::to_string(info.classes.size()) + " names for sizes.panel_classes " +
                                               std::to_string(o.panel_classes));
  const Reader offsets = r.at("offsets");
  if (!offsets.json().is_object())
    fail_at(offsets.where(), "expected an object of panel class: the 18 numbers of its offset matrix");
  for (const auto& item : offsets.json().items()) {
    const std::string at = offsets.where() + "." + item.key();
    if (std::find(info.classes.begin(), info.classes.end(), item.key()) == info.classes.end())
      fail_at(at, "not one of panel_classes");
    OffsetMatrix m;
    const std::vector<double> d = offsets.numbers(item.key(), std::size_t(m.size()));
    for (std::size_t i = 0; i < d.size(); ++i) {
      if (!(std::abs(d[i]) <= kMaxOffsetCm))
        fail_at(at + "[" + std::to_string(i) + "]", "must lie within " + std::to_string(int(kMaxOffsetCm)));
      m(int(i) / int(m.cols()), int(i) % int(m.cols())) = d[i];
    }
    info.offsets[item.key()] = m;
  }
  info.training_json = r.at("training").json().dump();
  LoadedPointSegmenter out{PointSegmenter(o), info};
  read_weights(folder, *out.model);
  return out;
}

}  // namespace nt::nn
