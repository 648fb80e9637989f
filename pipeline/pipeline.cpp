// SPDX-License-Identifier: BSD-3-Clause
#include "pipeline/pipeline.hpp"
#include "garment/text.hpp"

#include "pipeline/config.hpp"
#include "pipeline/registry.hpp"
#include "pipeline/suggest.hpp"

#include <algorithm>
#include <map>

namespace nt {
namespace {

std::vector<std::string> string_list(const ConfigValue& v, const std::string& what) {
  std::vector<std::string> out;
  if (v.kind == ConfigValue::Kind::Scalar) return {v.scalar};
  if (v.kind == ConfigValue::Kind::Null) return out;
  expect(v, ConfigValue::Kind::List, what);
  for (const auto& item : v.items) out.push_back(expect(item, ConfigValue::Kind::Scalar, what).scalar);
  return out;
}

void load_plugins(const ConfigValue& plugins) {
  std::vector<ConfigValue> entries =
      plugins.kind == ConfigValue::Kind::List ? plugins.items : std::vector<ConfigValue>{plugins};
  for (const auto& e : entries) {
    if (e.kind == ConfigValue::Kind::Null) continue;
    expect(e, ConfigValue::Kind::Scalar, "plugins");
    std::filesystem::path p(e.scalar);
    if (p.is_relative()) p = std::filesystem::path(e.base_dir) / p;
    try {
      Registry::instance().load_plugins(p.lexically_normal());
    } catch (const PluginError& err) {
      throw ConfigError(e.where, "", "", err.what());
    }
  }
}

std::vector<const StageInfo*> providers_of(Data wanted) {
  std::vector<const StageInfo*> out;
  for (const StageInfo* info : Registry::instance().all()) {
    Params scratch;
    auto stage = Registry::instance().create(info->name, scratch);
    // A stage that itself needs what is missing would not help.
    if (any(stage->provides() & wanted) && !any(stage->needs().all & wanted)) out.push_back(info);
  }
  return out;
}

}  // namespace

std::string describe(Data d) {
  static const std::pair<Data, const char*> names[] = {
      {Data::Geometry, "geometry (mesh or cloud)"},
      {Data::Mesh, "mesh"},
      {Data::Cloud, "cloud"},
      {Data::Truth, "truth"},
      {Data::Codes, "codes"},
      {Data::Attention, "attention"},
      {Data::Panels, "panels"},
      {Data::Stitches, "stitches"},
      {Data::Metrics, "metrics"},
      {Data::Alignment, "alignment"},
      {Data::Design, "design (a garment type and seed, from `neuraltailor synth`)"}};
  std::vector<std::string> parts;
  for (const auto& [flag, name] : names)
    if (any(d & flag)) parts.push_back(name);
  return parts.empty() ? "nothing" : join(parts);
}

Override parse_override(const std::string& text) {
  const auto eq = text.find('=');
  const std::string key = text.substr(0, eq);
  const auto dot = key.rfind('.');
  if (eq == std::string::npos || dot == std::string::npos || dot == 0 || dot + 1 == key.size())
    throw ConfigError({"--set"}, "", "",
                      "\"" + text + "\" is not of the form stage.option=value (e.g. noise.gaussian.sigma=0.3)");
  return {key.substr(0, dot), key.substr(dot + 1), text.substr(eq + 1)};
}

Pipeline Pipeline::load(const std::filesystem::path& config, const std::vector<std::string>& overrides,
                        const std::vector<std::string>& extra_keys) {
  return from_config(read_yaml(config), overrides, Data::None, extra_keys);
}

Pipeline Pipeline::from_config(const ConfigValue& root, const std::vector<std::string>& overrides, Data given,
                               const std::vector<std::string>& extra_keys) {
  Pipeline p;
  p.file_ = root.where.file;
  if (root.kind != ConfigValue::Kind::Map)
    throw ConfigError(root.where, "", "", "expected a map with a 'pipeline:' list of stages");
  std::vector<std::string> known{"plugins", "inputs", "pipeline"};
  known.insert(known.end(), extra_keys.begin(), extra_keys.end());
  check_keys(root, known, "the top level");

  if (const ConfigValue* plugins = root.get("plugins")) load_plugins(*plugins);

  if (const ConfigValue* inputs = root.get("inputs")) {
    expect(*inputs, ConfigValue::Kind::Map, "inputs");
    check_keys(*inputs, {"include", "exclude"}, "inputs");
    if (const ConfigValue* inc = inputs->get("include")) p.inputs_.include = string_list(*inc, "inputs.include");
    if (const ConfigValue* exc = inputs->get("exclude")) p.inputs_.exclude = string_list(*exc, "inputs.exclude");
  }

  const ConfigValue* list = root.get("pipeline");
  if (!list) throw ConfigError(root.where, "", "", "no 'pipeline:' list of stages");
  expect(*list, ConfigValue::Kind::List, "pipeline");
  if (list->items.empty()) throw ConfigError(list->where, "", "", "the pipeline has no stages");

  Registry& registry = Registry::instance();
  for (size_t i = 0; i < list->items.size(); ++i) {
    const ConfigValue& entry = list->items[i];
    expect(entry, ConfigValue::Kind::Map, "pipeline[" + std::to_string(i + 1) + "]");
    check_keys(entry, {"stage", "id", "with"}, "a pipeline entry");
    const ConfigValue* name = entry.get("stage");
    if (!name) throw ConfigError(entry.where, "", "", "pipeline entry has no 'stage:' name");
    expect(*name, ConfigValue::Kind::Scalar, "stage");
    if (!registry.find(name->scalar)) {
      std::string message = "unknown stage \"" + name->scalar + "\"";
      const std::string near = nearest(name->scalar, registry.names());
      if (!near.empty()) message += " (did you mean \"" + near + "\"?)";
      message += "; registered stages: " + join(registry.names());
      throw ConfigError(name->where, "", "", message);
    }
    StageSlot slot;
    slot.where = name->where;
    slot.id = name->scalar;
    if (const ConfigValue* id = entry.get("id")) slot.id = expect(*id, ConfigValue::Kind::Scalar, "id").scalar;
    slot.label = "pipeline[" + std::to_string(i + 1) + "] " + name->scalar;
    slot.params = std::make_unique<Params>();
    slot.stage = registry.create(name->scalar, *slot.params);
    if (const ConfigValue* with = entry.get("with")) slot.params->assign(*with, name->scalar);
    p.stages_.push_back(std::move(slot));
  }

  for (const auto& text : overrides) {
    const Override o = parse_override(text);
    std::vector<StageSlot*> targets;
    for (auto& s : p.stages_)
      if (s.id == o.target) targets.push_back(&s);
    if (targets.empty()) {
      std::vector<std::string> ids;
      for (const auto& s : p.stages_) ids.push_back(s.id);
      throw ConfigError({"--set"}, "", "",
                        "no stage \"" + o.target + "\" in " + p.file_ + "; its stages are: " + join(ids));
    }
    if (targets.size() > 1)
      throw ConfigError({"--set"}, o.target, "",
                        "appears more than once in " + p.file_ + "; give each an `id:` and --set <id>." + o.option);
    ConfigValue value = parse_yaml(o.value, "--set", std::filesystem::current_path().string());
    value.where = SourceLocation{"--set " + text};
    std::vector<ConfigValue*> stack{&value};
    while (!stack.empty()) {  // every element reports at the override, not "line 1" of it
      ConfigValue* v = stack.back();
      stack.pop_back();
      v->where = SourceLocation{"--set " + text};
      for (auto& item : v->items) stack.push_back(&item);
    }
    targets[0]->params->assign(o.option, value, targets[0]->stage->name(), value.where);
  }

  p.check_chain(given);
  p.check_agreements();
  for (auto& s : p.stages_) {
    try {
      s.stage->prepare();
    } catch (const ConfigError&) {
      throw;
    } catch (const std::exception& e) {
      throw ConfigError(s.where, s.stage->name(), "", e.what());
    }
  }
  return p;
}

void Pipeline::check_agreements() const {
  struct First {
    const StageSlot* slot;
    const Option* option;
  };
  std::map<std::string, First> first;  // per agreement key, the first stage that has it
  for (const auto& s : stages_)
    for (const Option& o : s.params->options()) {
      if (o.agreement_key().empty()) continue;
      const auto [it, inserted] = first.emplace(o.agreement_key(), First{&s, &o});
      if (inserted || it->second.option->agreement_value() == o.agreement_value()) continue;
      const First& f = it->second;
      throw ConfigError(s.where, s.stage->name(), o.name(),
                        o.value_text() + " differs from " + f.option->value_text() + " given to " + f.slot->label +
                            " (line " + std::to_string(f.slot->where.line) +
                            "): the stages of one pipeline must share " + "one '" + o.agreement_key() + "'");
    }
}

void Pipeline::check_chain(Data given) const {
  Data available = given;
  for (const auto& s : stages_) {
    const Needs n = s.stage->needs();
    const Data missing = Data(unsigned(n.all) & ~unsigned(available));
    const bool alternatives_ok = !any(n.any_of) || any(n.any_of & available);
    if (any(missing) || !alternatives_ok) {
      const Data wanted = any(missing) ? missing : n.any_of;
      std::vector<std::string> names;
      for (const StageInfo* info : providers_of(wanted)) names.push_back(info->name);
      std::string message = "needs " + std::string(any(missing) ? "" : "one of: ") + describe(wanted) +
                            ", which no earlier stage provides";
      if (!names.empty()) message += " (put one of these before it: " + join(names) + ")";
      throw ConfigError(s.where, s.stage->name(), "", message);
    }
    available = available | s.stage->provides();
    if (any(available & (Data::Mesh | Data::Cloud))) available = available | Data::Geometry;
  }
}

namespace {

// Every error names its stage and, unless the stage's message does already,
// the input it was working on.
std::string in_context(const Stage& stage, const Packet& packet, std::string message) {
  const std::string source = packet.source.string();
  if (!source.empty() && message.find(source) == std::string::npos) message = source + ": " + message;
  return stage.name() + ": " + message;
}

}  // namespace

void Pipeline::run(Packet& packet) const { run(packet, 0, stages_.size()); }

void Pipeline::run(Packet& packet, size_t begin, size_t end) const {
  for (size_t i = begin; i < std::min(end, stages_.size()); ++i) {
    const Stage& stage = *stages_[i].stage;
    try {
      stage.run(packet);
    } catch (const std::exception& e) {
      throw StageError(in_context(stage, packet, error_text(e)));
    }
  }
}

std::vector<std::string> Pipeline::run(std::vector<Packet>& batch) const {
  std::vector<std::string> errors(batch.size());
  for (const auto& s : stages_) {
    std::vector<size_t> alive;
    std::vector<Packet> group;
    for (size_t i = 0; i < batch.size(); ++i)
      if (errors[i].empty()) {
        alive.push_back(i);
        group.push_back(std::move(batch[i]));
      }
    if (group.empty()) break;
    std::vector<std::string> failed(group.size());
    try {
      s.stage->run(group);
    } catch (const BatchError& e) {
      failed = e.errors;
      failed.resize(group.size());
    } catch (const std::exception& e) {
      if (group.size() == 1) {
        failed[0] = error_text(e);
      } else {
        // The stage failed the batch as a whole (a network that cannot stack
        // one packet, say), leaving the packets as they were: one by one, only
        // the packet at fault fails, with its own message.
        for (size_t k = 0; k < group.size(); ++k) {
          try {
            s.stage->run(group[k]);
          } catch (const std::exception& alone) {
            failed[k] = error_text(alone);
          }
        }
      }
    }
    for (size_t k = 0; k < alive.size(); ++k) {
      batch[alive[k]] = std::move(group[k]);
      if (!failed[k].empty()) errors[alive[k]] = in_context(*s.stage, batch[alive[k]], failed[k]);
    }
  }
  return errors;
}

}  // namespace nt
