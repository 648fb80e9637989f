// SPDX-License-Identifier: BSD-3-Clause
// Real garment designs draped on the default body: sampled from the shipped
// types, meshed and draped as the synth pipeline does, through the quality gates.
#include "test_design_support.hpp"
#include "test_drape_support.hpp"

#include "synth/drape.hpp"
#include "synth/panel_mesh.hpp"

#include <gtest/gtest.h>

namespace nt::synth {
namespace {

struct Draped {
  GarmentMesh mesh;
  DrapeResult result;
};

Draped drape_sample(const std::string& type, std::uint64_t seed) {
  const Pattern pattern = sample_pattern(nt::test::shipped_type(type), seed, test::default_landmarks());
  Draped d;
  d.mesh = mesh_pattern(pattern, PanelMeshOptions{1.75});
  d.result = drape(cloth_mesh(d.mesh), test::body_field());
  return d;
}

// Highest and lowest Y of one panel's vertices.
std::pair<double, double> panel_heights(const Draped& d, const std::string& panel) {
  double lo = 1e30, hi = -1e30;
  for (std::size_t i = 0; i < d.mesh.vertex_panel.size(); ++i)
    if (d.mesh.panel_names[size_t(d.mesh.vertex_panel[i])] == panel) {
      lo = std::min(lo, d.result.positions(Eigen::Index(i), 1));
      hi = std::max(hi, d.result.positions(Eigen::Index(i), 1));
    }
  return {lo, hi};
}

TEST(GarmentsDrape, TwoPanelSkirtClosesItsSideSeamsAndHangsFromTheWaist) {
  const Landmarks& lm = test::default_landmarks();
  const Draped d = drape_sample("skirt_2_panels", 3);
  const DrapeResult& r = d.result;
  EXPECT_TRUE(r.passed) << r.failure;
  EXPECT_LE(r.max_stitch_gap_cm, 0.5);  // side seams start ~28 cm apart
  EXPECT_LE(r.penetrating_fraction, 0.01);
  EXPECT_TRUE(r.at_rest);
  const auto [lo, hi] = panel_heights(d, "skirt_front");
  EXPECT_GT(hi, lm.hip_height);    // held above the hips ...
  EXPECT_LT(lo, lm.hip_height);    // ... and hanging below them
  EXPECT_LT(r.mean_strain, 0.06);  // jersey-tight at the waist, not torn
}

TEST(GarmentsDrape, TeeSewsItsSleevesOnAndRestsOnTheShoulders) {
  const Landmarks& lm = test::default_landmarks();
  const Draped d = drape_sample("tee", 1);
  const DrapeResult& r = d.result;
  EXPECT_TRUE(r.passed) << r.failure;
  EXPECT_LE(r.max_stitch_gap_cm, 0.5);  // shoulders, sides, armholes, under the arms
  EXPECT_LE(r.penetrating_fraction, 0.01);
  EXPECT_GT(panel_heights(d, "top_front").second, lm.shoulder_left.y() - 3);
  // The left sleeve lies along the left arm: its vertices are out at the arm's x.
  double sleeve_x = 0;
  int count = 0;
  for (std::size_t i = 0; i < d.mesh.vertex_panel.size(); ++i)
    if (d.mesh.panel_names[size_t(d.mesh.vertex_panel[i])] == "sleeve_lb")
      sleeve_x += r.positions(Eigen::Index(i), 0), ++count;
  ASSERT_GT(count, 0);
  EXPECT_GT(sleeve_x / count, lm.bust_width / 2);
}

// This jumpsuit leaves one vertex at the crotch flipping between two places,
// frame by frame, between a seam and the body. Measured over one frame its
// "speed" (11.8 cm/s) stayed above the rest gate and the drape ran to
// max_frames (400); measured over two frames it is at rest with the rest of
// the garment.
TEST(GarmentsDrape, AVertexFlippingInPlaceDoesNotKeepTheGarmentDraping) {
  const DrapeResult r = drape_sample("jumpsuit_sleeveless", 1).result;
  EXPECT_TRUE(r.passed) << r.failure;
  EXPECT_TRUE(r.at_rest);
  EXPECT_LT(r.frames, 150);
  EXPECT_LT(r.max_speed_cm_s, DrapeSettings{}.rest_max_speed_cm_s);
}

}  // namespace
}  // namespace nt::synth
