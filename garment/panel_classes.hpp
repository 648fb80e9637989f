// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The panel classes a model predicts: an ordered list (the order fixes each
// class's slot in the network's output) with aliases, the panel names other
// datasets use for a class.
//
//   nt::PanelClasses classes = nt::PanelClasses::load("configs/panel_classes.json");
//   std::optional<int> slot = classes.index_of(panel.name);   // by class name or alias
//
// File format: {"classes": [{"name": "top_front", "aliases": ["front"]}, "top_back", ...]};
// an entry may be just the class name.

#include <filesystem>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace nt {

class PanelClasses {
 public:
  struct Class {
    std::string name;
    std::vector<std::string> aliases;
    bool operator==(const Class& o) const { return name == o.name && aliases == o.aliases; }
  };

  PanelClasses() = default;
  // Throws nt::PanelClassesError for an empty name, or a name or alias used twice.
  explicit PanelClasses(std::vector<Class> classes);

  // The 23 condensed classes of the NeuralTailor dataset, in their fixed order, no aliases.
  static PanelClasses defaults();
  // nt::FileError if unreadable; nt::PanelClassesError with the file and JSON location otherwise.
  static PanelClasses load(const std::filesystem::path& file);
  static PanelClasses parse(const std::string& json_text, const std::string& source_name);
  std::string format() const;  // the file format, readable by parse()

  int size() const { return static_cast<int>(classes_.size()); }
  const std::vector<Class>& classes() const { return classes_; }
  const std::string& name(int index) const { return classes_.at(static_cast<std::size_t>(index)).name; }
  std::vector<std::string> names() const;
  // Index of the class named so, or having it as an alias; exact, case-sensitive.
  std::optional<int> index_of(const std::string& panel_name_or_class) const;

  bool operator==(const PanelClasses& o) const { return classes_ == o.classes_; }
  bool operator!=(const PanelClasses& o) const { return !(*this == o); }

 private:
  std::vector<Class> classes_;
  std::unordered_map<std::string, int> index_;  // class names and aliases
};

// Give every panel without a class the class its name is, or is an alias of.
struct Pattern;
void assign_panel_classes(Pattern& pattern, const PanelClasses& classes);

}  // namespace nt
