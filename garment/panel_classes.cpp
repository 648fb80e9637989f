// SPDX-License-Identifier: BSD-3-Clause
#include "garment/panel_classes.hpp"
#include "garment/pattern.hpp"

#include "garment/errors.hpp"
#include "garment/json_io.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>

namespace nt {
namespace {

using json_io::Cursor;
using json_io::Json;

[[noreturn]] void raise_classes_error(const std::string& message) { throw PanelClassesError(message); }

// Registers a class's name and aliases; `fail(i, what)` reports a problem with
// word i (0 = the name, i > 0 = alias i - 1).
void index_class(const PanelClasses::Class& c, int index, std::unordered_map<std::string, int>& lookup,
                 const std::vector<PanelClasses::Class>& known,
                 const std::function<void(std::size_t, const std::string&)>& fail) {
  if (c.name.empty()) fail(0, "a class needs a non-empty name");
  for (std::size_t i = 0; i <= c.aliases.size(); ++i) {
    const std::string& word = i == 0 ? c.name : c.aliases[i - 1];
    if (word.empty()) fail(i, "an alias must not be empty");
    const auto [it, fresh] = lookup.emplace(word, index);
    if (!fresh) {
      const int k = it->second;
      const std::string& owner = k == index ? c.name : known[static_cast<std::size_t>(k)].name;
      const std::string where = "classes[" + std::to_string(k) + "]";
      fail(i, "duplicate: '" + word + "' is already " +
                  (word == owner ? "the name of " + where : "an alias of '" + owner + "' (" + where + ")"));
    }
  }
}

}  // namespace

PanelClasses::PanelClasses(std::vector<Class> classes) : classes_(std::move(classes)) {
  for (std::size_t c = 0; c < classes_.size(); ++c)
    index_class(classes_[c], static_cast<int>(c), index_, classes_, [&](std::size_t, const std::string& what) {
      throw PanelClassesError("panel class " + std::to_string(c) + " ('" + classes_[c].name + "'): " + what);
    });
}

PanelClasses PanelClasses::defaults() {
  static const char* const names[] = {
      "top_front",   "top_front_left",   "top_back",          "sleeve_lf",       "sleeve_lb",        "sleeve_rf",
      "sleeve_rb",   "hood_left",        "hood_right",        "skirt_front",     "skirt_back",       "skirt_left",
      "skirt_right", "skirt_front_left", "skirt_front_right", "skirt_back_left", "skirt_back_right", "wb_front",
      "wb_back",     "pant_front_left",  "pant_front_right",  "pant_back_left",  "pant_back_right"};
  std::vector<Class> classes;
  for (const char* name : names) classes.push_back({name, {}});
  return PanelClasses(std::move(classes));
}

PanelClasses PanelClasses::parse(const std::string& json_text, const std::string& source_name) {
  const Json document = json_io::parse(json_text, source_name, raise_classes_error);
  const Cursor root(document, source_name, "", raise_classes_error);
  root.require_object();
  root.reject_unknown({"classes"});
  const Cursor list = root.member("classes");
  std::vector<Class> classes;
  std::vector<Cursor> words_of;  // where each class was read, for error locations
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Cursor entry = list.element(i);
    Class c;
    if (entry.value().is_string()) {
      c.name = entry.string();
    } else {
      if (!entry.value().is_object()) entry.fail("expected a class name or {\"name\": ..., \"aliases\": [...]}");
      entry.reject_unknown({"name", "aliases"});
      c.name = entry.member("name").string();
      if (entry.has("aliases")) c.aliases = entry.member("aliases").strings();
    }
    classes.push_back(std::move(c));
    words_of.push_back(entry);
  }
  PanelClasses result;
  result.classes_ = std::move(classes);
  for (std::size_t c = 0; c < result.classes_.size(); ++c) {
    const Cursor& entry = words_of[c];
    index_class(result.classes_[c], static_cast<int>(c), result.index_, result.classes_,
                [&](std::size_t word, const std::string& what) {
                  if (entry.value().is_string()) entry.fail(what);
                  if (word == 0) entry.member("name").fail(what);
                  entry.member("aliases").element(word - 1).fail(what);
                });
  }
  return result;
}

PanelClasses PanelClasses::load(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw FileError("cannot read " + file.string() + ": " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), file.string());
}

std::string PanelClasses::format() const {
  Json list = Json::array();
  for (const Class& c : classes_) {
    Json entry = Json::object();
    entry["name"] = c.name;
    entry["aliases"] = c.aliases;
    list.push_back(entry);
  }
  Json root = Json::object();
  root["classes"] = list;
  return json_io::format(root);
}

std::vector<std::string> PanelClasses::names() const {
  std::vector<std::string> out;
  for (const Class& c : classes_) out.push_back(c.name);
  return out;
}

std::optional<int> PanelClasses::index_of(const std::string& panel_name_or_class) const {
  const auto it = index_.find(panel_name_or_class);
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

void assign_panel_classes(Pattern& pattern, const PanelClasses& classes) {
  for (auto& panel : pattern.panels)
    if (panel.panel_class.empty())
      if (auto k = classes.index_of(panel.name)) panel.panel_class = classes.name(*k);
}

}  // namespace nt
