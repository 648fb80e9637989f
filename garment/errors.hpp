// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The exceptions garment/ throws. Each message says where the problem is
// (file, and the location inside it) and what is wrong.

#include <stdexcept>
#include <string>

namespace nt {

// A sewing pattern, or a file describing one, that breaks the format or the
// model's rules, e.g.
// "spec.json: pattern.panels.front.edges[3].endpoints: vertex 7 does not exist (panel has 5 vertices)".
class PatternError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A panel class list (configs/panel_classes.json) that cannot be used.
class PanelClassesError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A file that could not be read or written; the message names the path and
// the operating system's reason.
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace nt
