// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "garment/geometry.hpp"
#include "garment/panel_classes.hpp"
#include "garment/placement.hpp"
#include "garment/specification.hpp"
#include "garment/validate.hpp"
#include "synth/component.hpp"
#include "synth/panel_mesh.hpp"
#include "test_design_support.hpp"

namespace nt::synth {
namespace {

using test::shipped_type;
using test::shipped_types;

const std::map<std::string, int> kPanelCounts = {{"tee", 6},
                                                 {"tee_sleeveless", 2},
                                                 {"jacket", 7},
                                                 {"jacket_hood", 9},
                                                 {"pants_straight_sides", 4},
                                                 {"wb_pants_straight", 6},
                                                 {"skirt_2_panels", 2},
                                                 {"skirt_4_panels", 4},
                                                 {"skirt_8_panels", 8},
                                                 {"dress_sleeveless", 4},
                                                 {"wb_dress_sleeveless", 6},
                                                 {"jumpsuit_sleeveless", 6},
                                                 {"tee_hood", 8},
                                                 {"jacket_sleeveless", 3},
                                                 {"jacket_hood_sleeveless", 5},
                                                 {"dress", 8},
                                                 {"jumpsuit", 10},
                                                 {"skirt_waistband", 4},
                                                 {"wb_jumpsuit_sleeveless", 8}};

Eigen::Vector3d centre(const Panel& p) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& v : p.vertices) c += to_world(p, v);
  return c / static_cast<double>(p.vertices.size());
}

// The lowest world height of the garment's body panels (sleeves hang free in the layout).
double lowest(const Pattern& pattern) {
  double y = 1e9;
  for (const auto& p : pattern.panels)
    if (p.name.rfind("sleeve", 0) != 0)
      for (int e = 0; e < static_cast<int>(p.edges.size()); ++e)
        for (const auto& q : sample_edge(p, e, 9)) y = std::min(y, to_world(p, q).y());
  return y;
}

// Every panel's normal faces away from the body part it covers (the arm for a
// sleeve, the vertical body axis otherwise): what the mesher's seam pairing
// relies on.
void expect_panels_face_outward(const Pattern& pattern, const Landmarks& body) {
  for (const auto& p : pattern.panels) {
    const Eigen::Vector3d c = centre(p), n = panel_rotation(p).col(2);
    Eigen::Vector3d away;
    if (p.name.rfind("sleeve", 0) == 0) {
      const Eigen::Vector3d shoulder = p.name[7] == 'l' ? body.shoulder_left : Landmarks::mirror(body.shoulder_left);
      const Eigen::Vector3d arm =
          (p.name[7] == 'l' ? body.arm_direction_left : Landmarks::mirror(body.arm_direction_left)).normalized();
      away = (c - shoulder) - (c - shoulder).dot(arm) * arm;
    } else {
      away = {c.x(), 0, c.z() - body.bust_center_z};
    }
    EXPECT_GT(n.dot(away.normalized()), 0.3) << pattern.name << " " << p.name;
  }
}

TEST(DesignTypes, TheNineteenTypesLoadWithTheirSplit) {
  std::set<std::string> seen, unseen;
  for (const auto& t : shipped_types()) (t.split == "seen" ? seen : unseen).insert(t.name);
  EXPECT_EQ(seen, (std::set<std::string>{"tee", "tee_sleeveless", "jacket", "jacket_hood", "pants_straight_sides",
                                         "wb_pants_straight", "skirt_2_panels", "skirt_4_panels", "skirt_8_panels",
                                         "dress_sleeveless", "wb_dress_sleeveless", "jumpsuit_sleeveless"}));
  EXPECT_EQ(unseen, (std::set<std::string>{"tee_hood", "jacket_sleeveless", "jacket_hood_sleeveless", "dress",
                                           "jumpsuit", "skirt_waistband", "wb_jumpsuit_sleeveless"}));
}

TEST(DesignTypes, EveryTypeSamplesValidPatternsWithOnePanelPerKnownClass) {
  const PanelClasses classes = PanelClasses::defaults();
  for (const auto& type : shipped_types()) {
    for (std::uint64_t seed = 0; seed < 12; ++seed) {
      SCOPED_TRACE(type.name + " seed " + std::to_string(seed));
      const Pattern pattern = sample_pattern(type, seed, Landmarks{});
      EXPECT_TRUE(validation_problems(pattern).empty());
      EXPECT_EQ(static_cast<int>(pattern.panels.size()), kPanelCounts.at(type.name));
      std::set<int> slots;
      for (const auto& p : pattern.panels) {
        const auto slot = classes.index_of(p.panel_class);
        ASSERT_TRUE(slot.has_value()) << p.panel_class;
        EXPECT_TRUE(slots.insert(*slot).second) << "two panels of class " << p.panel_class;
        EXPECT_LE(p.edges.size(), 14u);
        EXPECT_TRUE(edge_loop_is_normalized(p));
        EXPECT_GT(signed_area(p), 50.0) << p.name;
      }
    }
  }
}

// No corner of a type's parameter space fails to build.
TEST(DesignTypes, TwoHundredSeedsOfEveryTypeBuildOnBothBodies) {
  for (const Landmarks& body : {Landmarks{}, test::shipped_body_landmarks()})
    for (const auto& type : shipped_types())
      for (std::uint64_t seed = 100; seed < 300; ++seed) {
        const Pattern p = sample_pattern(type, seed, body);
        EXPECT_TRUE(validation_problems(p).empty()) << type.name;
        expect_panels_face_outward(p, body);
      }
}

// A bigger body in T-pose (the dataset's pose): every type still builds.
TEST(DesignTypes, TypesBuildOnAnotherBody) {
  Landmarks body;
  for (Eigen::Vector3d* p : {&body.neck_base, &body.shoulder_left, &body.armpit_left, &body.elbow_left,
                             &body.wrist_left, &body.knee_left, &body.ankle_left})
    *p *= 1.1;
  body.arm_direction_left = {1, 0, 0};
  for (double* v : {&body.bust_height, &body.bust_width, &body.bust_depth, &body.waist_height, &body.waist_width,
                    &body.waist_depth, &body.hip_height, &body.hip_width, &body.hip_depth, &body.crotch_height,
                    &body.knee_height, &body.ankle_height, &body.head_top, &body.head_width, &body.head_depth})
    *v *= 1.1;
  body.bust_center_z = body.waist_center_z = body.hip_center_z = 4;  // a torso ahead of the origin
  for (const auto& type : shipped_types())
    for (std::uint64_t seed = 0; seed < 5; ++seed) {
      const Pattern p = sample_pattern(type, seed, body);
      expect_panels_face_outward(p, body);
      EXPECT_TRUE(validation_problems(p).empty()) << type.name;
      if (const Panel* sleeve = p.find("sleeve_lf"))
        EXPECT_GT(centre(*sleeve).x(), 25.0);  // along the arm, out to the side
    }
}

TEST(DesignTypes, SameSeedSamePatternOtherSeedOtherPattern) {
  for (const auto& type : shipped_types()) {
    SCOPED_TRACE(type.name);
    const std::string a = format_specification(sample_pattern(type, 42, Landmarks{}));
    EXPECT_EQ(a, format_specification(sample_pattern(type, 42, Landmarks{})));
    EXPECT_NE(a, format_specification(sample_pattern(type, 43, Landmarks{})));
  }
}

TEST(DesignTypes, StitchedEdgesHaveEqualLengths) {
  for (const auto& type : shipped_types()) {
    for (std::uint64_t seed = 0; seed < 8; ++seed) {
      const Pattern pattern = sample_pattern(type, seed, Landmarks{});
      EXPECT_GE(pattern.stitches.size(), 2u) << type.name;
      for (const auto& s : pattern.stitches) {
        const double la = edge_length(*pattern.find(s.a.panel), s.a.edge);
        const double lb = edge_length(*pattern.find(s.b.panel), s.b.edge);
        EXPECT_NEAR(la, lb, 1e-6 * la) << type.name << " " << s.a.panel << " / " << s.b.panel;
        EXPECT_GT(la, 1.0);
      }
    }
  }
}

TEST(DesignTypes, SleeveCapsMatchTheirArmholesThoughTheirCurvesDiffer) {
  const Pattern tee = sample_pattern(shipped_type("tee"), 3, Landmarks{});
  int caps = 0;
  for (const auto& s : tee.stitches) {
    if (s.a.panel.rfind("top_", 0) != 0 || s.b.panel.rfind("sleeve_", 0) != 0) continue;
    const Panel& bodice = *tee.find(s.a.panel);
    const Panel& sleeve = *tee.find(s.b.panel);
    ++caps;
    EXPECT_TRUE(bodice.edges[s.a.edge].curved);
    EXPECT_TRUE(sleeve.edges[s.b.edge].curved);
    EXPECT_NEAR(edge_length(bodice, s.a.edge), edge_length(sleeve, s.b.edge), 1e-9);
  }
  EXPECT_EQ(caps, 4);
}

TEST(DesignTypes, UnseenTypesRecombineComponentsAndSeamsOfSeenTypes) {
  std::set<std::string> kinds, seams;
  auto seam_key = [](const GarmentType& t, const Connection& c) {
    auto kind = [&](const std::string& n) {
      for (const auto& s : t.components)
        if (s.name == n) return s.kind;
      return std::string("?");
    };
    return kind(c.upstream) + "." + c.upstream_interface + "-" + kind(c.downstream) + "." + c.downstream_interface;
  };
  for (const auto& t : shipped_types()) {
    if (t.split != "seen") continue;
    for (const auto& c : t.components) kinds.insert(c.kind);
    for (const auto& c : t.connections) seams.insert(seam_key(t, c));
  }
  EXPECT_EQ(kinds.size(), 6u);
  for (const auto& t : shipped_types()) {
    if (t.split != "unseen") continue;
    for (const auto& c : t.components) EXPECT_TRUE(kinds.count(c.kind)) << t.name << " uses " << c.kind;
    for (const auto& c : t.connections) EXPECT_TRUE(seams.count(seam_key(t, c))) << t.name << " " << seam_key(t, c);
  }
}

// Panels sit where their class says: left = +X, right = -X, front = +Z, back = -Z.
TEST(DesignTypes, PanelsArePlacedWhereTheirClassSays) {
  for (const auto& type : shipped_types()) {
    const Pattern pattern = sample_pattern(type, 5, Landmarks{});
    for (const auto& p : pattern.panels) {
      SCOPED_TRACE(type.name + " " + p.name);
      const Eigen::Vector3d c = centre(p);
      const std::string& n = p.name;
      auto has = [&](const std::string& s) { return n.find(s) != std::string::npos; };
      const bool left = has("_left") || has("_lf") || has("_lb");
      const bool right =
          has("_right") || has("_rf") || has("_rb") || (n == "top_front" && pattern.find("top_front_left"));
      if (left) EXPECT_GT(c.x(), 2.0);
      if (right) EXPECT_LT(c.x(), -2.0);
      if (!left && !right && !has("hood")) EXPECT_NEAR(c.x(), 0.0, 1e-6);
      if (has("front") || has("_lf") || has("_rf")) EXPECT_GT(c.z(), 2.0);
      if (has("back") || has("_lb") || has("_rb")) EXPECT_LT(c.z(), -2.0);
      if (has("sleeve")) EXPECT_GT(std::abs(c.x()), 15.0);
    }
  }
}

// The "filtering" of FACTS.md: ranges keep neighbouring types apart, on the
// default and on the shipped body.
class OverlapOnBody : public ::testing::TestWithParam<bool> {};
INSTANTIATE_TEST_SUITE_P(Bodies, OverlapOnBody, ::testing::Values(false, true),
                         [](const auto& info) { return std::string(info.param ? "ShippedBody" : "DefaultBody"); });

TEST_P(OverlapOnBody, ParameterRangesKeepOverlappingTypesApart) {
  const Landmarks body = GetParam() ? test::shipped_body_landmarks() : Landmarks{};
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    for (const std::string top : {"tee", "tee_sleeveless", "jacket", "tee_hood", "jacket_sleeveless"})
      EXPECT_GT(lowest(sample_pattern(shipped_type(top), seed, body)), body.crotch_height + 1.5) << top;
    for (const std::string dress : {"dress", "dress_sleeveless", "wb_dress_sleeveless"})
      EXPECT_LT(lowest(sample_pattern(shipped_type(dress), seed, body)), body.crotch_height - 11.5) << dress;
    // Hem / waist of the three skirts fall in disjoint intervals.
    const std::map<std::string, std::pair<double, double>> flare = {
        {"skirt_2_panels", {1.0, 1.45}}, {"skirt_4_panels", {1.55, 2.4}}, {"skirt_8_panels", {2.45, 3.7}}};
    for (const auto& [skirt, bounds] : flare) {
      const Pattern p = sample_pattern(shipped_type(skirt), seed, body);
      double hem = 0, top = 0;
      for (const auto& panel : p.panels) {
        hem += edge_length(panel, 0);  // the loop starts at the low-left corner: edge 0 is the hem
        top += edge_length(panel, 3);  // then two side edges, then the top
        EXPECT_NEAR(panel.vertices[panel.edges[3].start].y(), panel.vertices[panel.edges[3].end].y(), 1e-9);
      }
      EXPECT_GT(hem / top, bounds.first) << skirt;
      EXPECT_LT(hem / top, bounds.second) << skirt;
    }
  }
}

// What reading `yaml` as the type file bad.yaml reports ("no error" when it reads).
std::string message(const std::string& yaml) {
  try {
    parse_garment_type(yaml, "bad.yaml");
  } catch (const ConfigError& e) {  // GarmentTypeError is a ConfigError
    return e.what();
  }
  return "no error";
}

TEST(DesignTypes, ErrorsNameTheFileLineAndWhatIsWrong) {
  const std::string head = "name: x\ncomponents:\n  - component: skirt\n    options: {panels: \"4\"}\n    params:\n";
  const std::string params =
      "      length_cm: 50\n      waist_ease_cm: 2\n      hip_ease_cm: 4\n      hem_ratio: [1, 2]\n";
  EXPECT_EQ(message(head + params), "no error");
  EXPECT_NE(message(head + params + "      flare: 2\n").find("bad.yaml:10:7: skirt has no parameter 'flare'"),
            std::string::npos);
  EXPECT_NE(
      message(head + "      length_cm: 50\n").find("bad.yaml:3:5: skirt (skirt) lacks the parameter 'waist_ease_cm'"),
      std::string::npos);
  EXPECT_NE(message(head + "      length_cm: [60, 50]\n").find("bad.yaml:6:18: parameter 'length_cm'"),
            std::string::npos);
  const std::string bodice =
      "name: x\ncomponents:\n  - component: bodice\n    options: {bottom: waist}\n    params: {bust_ease_cm: 1, "
      "shoulder_inset_cm: 1, neck_width_cm: 1, neck_depth_front_cm: 1, neck_depth_back_cm: 1, armhole_drop_cm: 1, "
      "armhole_scoop_front: 1, armhole_scoop_back: 1, waist_shift_cm: 0";
  EXPECT_NE(message(bodice + "}\n")
                .find("bad.yaml:3:5: bodice (bodice) lacks the parameter 'waist_ease_cm' (needed "
                      "with bottom: waist)"),
            std::string::npos);
  EXPECT_NE(message(bodice + ", waist_ease_cm: 1, hem_above_crotch_cm: 5}\n")
                .find("bodice parameter 'hem_above_crotch_cm' is only used with bottom: hem"),
            std::string::npos);
  EXPECT_NE(message("name: x\ncomponents:\n  - component: sleve\n").find("unknown component 'sleve'"),
            std::string::npos);
  const std::string two = "name: x\ncomponents:\n  - component: waistband\n    params: {width_cm: 5, ease_cm: 2}\n" +
                          std::string("  - component: skirt\n    options: {panels: \"4\"}\n    params:\n") + params +
                          "connect:\n  - [waistband.bottom, skirt.waist]\n";
  EXPECT_NE(message(two).find("bad.yaml:13:5: waistband.bottom (front_back) cannot connect to skirt.waist (gores4)"),
            std::string::npos)
      << message(two);
  EXPECT_NE(message("name: x\ncomponents:\n  - component: sleeves\n    params: {length_cm: 1, bicep_width_cm: 1, "
                    "cuff_width_cm: 1, cap_chord_ratio: 1}\n")
                .find("bad.yaml:3:5: sleeves needs its interface 'armholes' connected"),
            std::string::npos);
}

// Garment type files are read with the YAML layer of every other config file:
// positions with columns, the nearest known name for a typo, duplicate keys
// and alias cycles refused.
TEST(DesignTypes, MistakesGetTheNearestNameAsInEveryConfigFile) {
  const std::string skirt = "name: x\ncomponents:\n  - component: skirt\n    options: {panels: \"4\"}\n";
  const std::string params = "    params: {length_cm: 50, waist_ease_cm: 2, hip_ease_cm: 4, hem_ratio: 1.5}\n";
  ASSERT_EQ(message(skirt + params), "no error");
  EXPECT_EQ(message("name: x\ncomponents:\n  - component: sleve\n"),
            "bad.yaml:3:16: unknown component 'sleve' (did you mean 'sleeves'?)");
  EXPECT_EQ(message(skirt + "    parms: {length_cm: 50}\n"),
            "bad.yaml:5:5: unknown key \"parms\" in a component; did you mean \"params\"?");
  EXPECT_EQ(message(skirt + "    params: {lenght_cm: 50}\n"),
            "bad.yaml:5:14: skirt has no parameter 'lenght_cm' (did you mean 'length_cm'?)");
  EXPECT_EQ(message("name: x\ncomponents:\n  - component: skirt\n    options: {panel: \"4\"}\n" + params),
            "bad.yaml:4:15: skirt has no option 'panel' (did you mean 'panels'?)");
  EXPECT_NE(message(skirt + "    params: {length_cm: 50, length_cm: 60}\n")
                .find("bad.yaml:5:29: key \"length_cm\" appears twice"),
            std::string::npos);
  EXPECT_EQ(message("name: x\nsplt: seen\n"),
            "bad.yaml:2:1: unknown key \"splt\" in a garment type; did you mean \"split\"?");
  EXPECT_NE(message("name: x\ncomponents: &a [*a]\n").find("a cycle"), std::string::npos);
  // Syntax errors too come as GarmentTypeError, at their position.
  EXPECT_THROW(parse_garment_type("name: [x\n", "bad.yaml"), GarmentTypeError);
  EXPECT_EQ(message("name: x\n  split: seen\n").rfind("bad.yaml:2:", 0), 0u) << message("name: x\n  split: seen\n");
  EXPECT_EQ(message(skirt + "    params: {length_cm: .nan, waist_ease_cm: 2, hip_ease_cm: 4, hem_ratio: 1.5}\n"),
            "bad.yaml:5:25: parameter 'length_cm' must be a finite number, not '.nan'");
}

}  // namespace
}  // namespace nt::synth
