// SPDX-License-Identifier: BSD-3-Clause
// The dataset plan: how many samples of each type go where, their names, and
// seeds that stay the same from release to release (a dataset is remade from
// its config).
#include "synth/dataset_plan.hpp"
#include "test_design_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace nt::synth {
namespace {

TEST(DatasetPlan, SplitsEachTypeInTheConfiguredProportions) {
  DatasetPlan plan;  // 400 / 100 / 100 per seen type, 150 per unseen one
  const auto types = test::shipped_types();
  const std::vector<TypePlan> full = plan_types(plan, types);
  ASSERT_EQ(full.size(), types.size());
  for (const auto& p : full) {
    EXPECT_EQ(p.count, p.split == "seen" ? 600 : 150) << p.type;
    EXPECT_EQ(p.folder, p.type + "_" + std::to_string(p.count));
  }
  const std::vector<TypePlan> ten = plan_types(plan, types, 10);
  const auto tee = std::find_if(ten.begin(), ten.end(), [](const TypePlan& p) { return p.type == "tee"; });
  ASSERT_NE(tee, ten.end());
  EXPECT_EQ(tee->train, 8);
  EXPECT_EQ(tee->validation, 1);
  EXPECT_EQ(tee->test, 1);
  EXPECT_EQ(tee->split_of(7), "train");
  EXPECT_EQ(tee->split_of(8), "validation");
  EXPECT_EQ(tee->split_of(9), "test");
  EXPECT_EQ(tee->sample_id(9), "tee_10/tee_00009");
  const auto dress = std::find_if(ten.begin(), ten.end(), [](const TypePlan& p) { return p.type == "dress"; });
  ASSERT_NE(dress, ten.end());
  EXPECT_EQ(dress->count, 10);
  EXPECT_EQ(dress->split_of(0), "unseen");
}

TEST(DatasetPlan, SeedsAreStable) {
  EXPECT_EQ(sample_seed(9, "tee", 0), 7100262136241270060ull);  // data/fresh_test's first tee
  EXPECT_NE(sample_seed(9, "tee", 1), sample_seed(9, "tee", 0));
  EXPECT_NE(sample_seed(10, "tee", 0), sample_seed(9, "tee", 0));
  EXPECT_NE(sample_seed(9, "dress", 0), sample_seed(9, "tee", 0));
}

}  // namespace
}  // namespace nt::synth
