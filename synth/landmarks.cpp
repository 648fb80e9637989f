// SPDX-License-Identifier: BSD-3-Clause
#include "synth/landmarks.hpp"

#include "garment/atomic_file.hpp"
#include "garment/errors.hpp"
#include "garment/json_io.hpp"

#include <fstream>
#include <sstream>

namespace nt::synth {
namespace {

[[noreturn]] void raise_file_error(const std::string& message) { throw FileError(message); }

// One table of fields serves reading and writing.
template <typename L, typename Point, typename Number>
void for_each_field(L& lm, Point point, Number number) {
  point("neck_base", lm.neck_base);
  point("shoulder_left", lm.shoulder_left);
  point("armpit_left", lm.armpit_left);
  point("elbow_left", lm.elbow_left);
  point("wrist_left", lm.wrist_left);
  point("arm_direction_left", lm.arm_direction_left);
  point("knee_left", lm.knee_left);
  point("ankle_left", lm.ankle_left);
  number("bust_height", lm.bust_height), number("bust_width", lm.bust_width), number("bust_depth", lm.bust_depth);
  number("waist_height", lm.waist_height), number("waist_width", lm.waist_width), number("waist_depth", lm.waist_depth);
  number("hip_height", lm.hip_height), number("hip_width", lm.hip_width), number("hip_depth", lm.hip_depth);
  number("bust_center_z", lm.bust_center_z), number("waist_center_z", lm.waist_center_z);
  number("hip_center_z", lm.hip_center_z);
  number("crotch_height", lm.crotch_height);
  number("knee_height", lm.knee_height);
  number("ankle_height", lm.ankle_height);
  number("head_top", lm.head_top), number("head_width", lm.head_width), number("head_depth", lm.head_depth);
}

double rounded(double v) { return std::round(v * 1000) / 1000; }

}  // namespace

Landmarks read_landmarks(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw FileError(file.string() + ": cannot open landmarks file");
  std::stringstream text;
  text << in.rdbuf();
  const json_io::Json doc = json_io::parse(text.str(), file.string(), raise_file_error);
  const json_io::Cursor root(doc, file.string(), "", raise_file_error);
  root.require_object();
  Landmarks lm;
  for_each_field(
      lm,
      [&](const char* name, Eigen::Vector3d& p) {
        if (root.has(name)) p = root.member(name).numbers(3);
      },
      [&](const char* name, double& v) {
        if (root.has(name)) v = root.member(name).number();
      });
  for (const std::string& key : root.keys()) {
    bool known = key == "units";
    for_each_field(
        lm, [&](const char* name, Eigen::Vector3d&) { known |= key == name; },
        [&](const char* name, double&) { known |= key == name; });
    if (!known) root.member(key).fail("unknown landmark (known: see synth/landmarks.hpp)");
  }
  if (root.has("units") && root.member("units").string() != "cm") root.member("units").fail("expected \"cm\"");
  return lm;
}

void write_landmarks(const Landmarks& landmarks, const std::filesystem::path& file) {
  json_io::Json doc = json_io::Json::object();
  doc["units"] = "cm";
  Landmarks copy = landmarks;
  for_each_field(
      copy,
      [&](const char* name, Eigen::Vector3d& p) {
        doc[name] = json_io::Json::array({rounded(p.x()), rounded(p.y()), rounded(p.z())});
      },
      [&](const char* name, double& v) { doc[name] = rounded(v); });
  write_file_atomic(file, json_io::format(doc) + "\n");
}

}  // namespace nt::synth
