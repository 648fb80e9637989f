// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The four-panel skirt example as the input of the fit-check stages
// (post.refit, post.fallback): its scan imitation as the packet's mesh, and
// where those tests keep the body's distance field between runs.
#include "../pipeline/fake_stages.hpp"
#include "garment/specification.hpp"
#include "scan/scan_io.hpp"

#include <filesystem>
#include <string>

namespace nt::test {

inline const std::filesystem::path skirt_example =
    std::filesystem::path(NT_TEST_DATA_DIR).parent_path().parent_path() / "examples/skirt_4_panels";

inline std::string body_cache() { return (std::filesystem::temp_directory_path() / "nt_test_body_cache").string(); }

// The skirt's scan imitation as the input, with no pattern yet.
inline Packet skirt_input(const std::string& tag) {
  Packet p;
  p.id = "skirt";
  p.source = skirt_example / "skirt_4_panels_scan.obj";
  p.output_dir = temp_dir(tag);
  p.mesh = Mesh{};
  static_cast<TriangleMesh&>(*p.mesh) = *read_scan(p.source).mesh;
  return p;
}

}  // namespace nt::test
