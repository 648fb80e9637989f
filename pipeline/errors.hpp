// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Configuration errors point at the place the user has to fix: file:line:column,
// the stage, the option, and what was expected.

#include <stdexcept>
#include <string>

namespace nt {

struct SourceLocation {
  std::string file;  // a config path, or "--set" for a command-line override
  int line = 0;      // 1-based; 0 = unknown
  int column = 0;    // 1-based; 0 = unknown
  std::string str() const;
};

class ConfigError : public std::runtime_error {
 public:
  ConfigError(const SourceLocation& where, const std::string& stage, const std::string& option,
              const std::string& message);
  const SourceLocation& where() const { return where_; }
  const std::string& stage() const { return stage_; }
  const std::string& option() const { return option_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string stage_, option_, message_;
};

// A plugin file that cannot be used: missing, not a shared object, wrong ABI.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace nt
