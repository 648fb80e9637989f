// SPDX-License-Identifier: BSD-3-Clause
// The dataset layout: listing samples (ours and the original's properties
// format), the split file, OBJ and segmentation files.
#include "test_support.hpp"

#include "garment/dataset.hpp"
#include "garment/errors.hpp"
#include "garment/mesh_io.hpp"
#include "garment/mesh_sampling.hpp"

namespace nt {
namespace {

const std::filesystem::path data = NT_TEST_DATA_DIR;

TEST(Dataset, TypeOfFolder) {
  EXPECT_EQ(garment_type_of_folder("tee_2300"), "tee");
  EXPECT_EQ(garment_type_of_folder("skirt_2_panels_150"), "skirt_2_panels");
  EXPECT_EQ(garment_type_of_folder("skirt_2_panels"), "skirt_2_panels");
  EXPECT_EQ(garment_type_of_folder("jacket_hood_sleeveless_25"), "jacket_hood_sleeveless");
}

TEST(Dataset, ListsUsableSamplesOfTheOriginalLayout) {
  const auto samples = list_dataset(data / "dataset");
  ASSERT_EQ(samples.size(), 2u);  // tee_FAIL is listed as failed, tee_nospec has no pattern
  EXPECT_EQ(samples[0].id, "skirt_2_panels_3/skirt_2_panels_B");
  EXPECT_EQ(samples[0].type, "skirt_2_panels");
  EXPECT_EQ(samples[1].id, "tee_2/tee_A");
  EXPECT_EQ(samples[1].type, "tee");
  EXPECT_EQ(samples[1].sim_mesh(), data / "dataset/tee_2/tee_A/tee_A_sim.obj");
  EXPECT_EQ(samples[1].scan_segmentation().filename(), "tee_A_scan_imitation_segmentation.txt");
  EXPECT_EQ(failed_samples(data / "dataset/tee_2/dataset_properties.json"), (std::vector<std::string>{"tee_FAIL"}));
  EXPECT_THROW(list_dataset(data / "nowhere"), FileError);
}

TEST(Dataset, SplitRoundTrip) {
  test::ScratchDir dir;
  DatasetSplit s{{"tee_2/a", "tee_2/b"}, {"tee_2/c"}, {}, {"dress_1/x"}};
  write_split(s, dir.path() / "split.json");
  const DatasetSplit back = read_split(dir.path() / "split.json");
  EXPECT_EQ(back.train, s.train);
  EXPECT_EQ(back.validation, s.validation);
  EXPECT_TRUE(back.test.empty());
  EXPECT_EQ(back.unseen, s.unseen);
  std::ofstream(dir.path() / "bad.json") << R"({"train": "tee_2/a"})";
  try {
    read_split(dir.path() / "bad.json");
    FAIL() << "no error";
  } catch (const PatternError& e) {
    EXPECT_EQ(std::string(e.what()), (dir.path() / "bad.json").string() + ": \"train\" must be a list of sample ids");
  }
}

TEST(MeshIO, ReadsObjVariantsAndRoundTrips) {
  test::ScratchDir dir;
  std::ofstream(dir.path() / "m.obj") << "# a quad and a triangle\nv 0 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\nvn 0 0 1\n"
                                         "f 1/1/1 2/2/1 3/3/1 4/4/1\nf -4//1 -2//1 -1//1\n";
  const TriangleMesh m = read_obj(dir.path() / "m.obj");
  ASSERT_EQ(m.vertices.rows(), 4);
  ASSERT_EQ(m.faces.rows(), 3);
  EXPECT_EQ(m.faces.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(m.faces.row(1), Eigen::RowVector3i(0, 2, 3));
  EXPECT_EQ(m.faces.row(2), Eigen::RowVector3i(0, 2, 3));
  EXPECT_FLOAT_EQ(m.vertices(2, 0), 2.f);
  write_obj(m, dir.path() / "back.obj");
  const TriangleMesh back = read_obj(dir.path() / "back.obj");
  EXPECT_EQ(back.faces, m.faces);
  EXPECT_TRUE(back.vertices.isApprox(m.vertices));
}

TEST(MeshIO, ObjErrorsNameTheLine) {
  test::ScratchDir dir;
  std::ofstream(dir.path() / "bad.obj") << "v 0 0 0\nv 1 0 0\nf 1 2 5\n";
  try {
    read_obj(dir.path() / "bad.obj");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), (dir.path() / "bad.obj").string() + ":3: face references vertex 5 of 2");
  }
  std::ofstream(dir.path() / "nan.obj") << "v 0 nan 0\n";
  EXPECT_THROW(read_obj(dir.path() / "nan.obj"), std::runtime_error);
}

TEST(MeshIO, Segmentation) {
  const auto labels = read_segmentation_labels(data / "dataset/tee_2/tee_A/tee_A_sim_segmentation.txt");
  EXPECT_EQ(labels, (std::vector<std::string>{"front", "front", "stitch", "None"}));
  test::ScratchDir dir;
  write_segmentation_labels(labels, dir.path() / "s.txt");
  EXPECT_EQ(read_segmentation_labels(dir.path() / "s.txt"), labels);
}

}  // namespace
}  // namespace nt

namespace nt {
namespace {

TEST(MeshSampling, CachedPointsAreTheSampledOnesAndComeFromTheCache) {
  test::ScratchDir dir;
  TriangleMesh m;
  m.vertices.resize(4, 3);
  m.vertices << 0, 0, 0, 10, 0, 0, 10, 10, 0, 0, 10, 0;
  m.faces.resize(2, 3);
  m.faces << 0, 1, 2, 0, 2, 3;
  write_obj(m, dir.path() / "m.obj");
  const Eigen::MatrixX3f fresh = sample_surface(m, 300, 4).points;
  const CachedSurface first = cached_surface_sample(dir.path() / "m.obj", 300, 4, dir.path() / "cache");
  EXPECT_TRUE(first.points.isApprox(fresh, 1e-5f));
  EXPECT_LT((first.centroid - Eigen::Vector3d(5, 5, 0)).norm(),
            1e-12);  // the OBJ keeps 4 decimals; these are whole numbers
  ASSERT_EQ(std::distance(std::filesystem::directory_iterator(dir.path() / "cache"), {}), 1);
  const auto cache = std::filesystem::directory_iterator(dir.path() / "cache")->path();
  // Scribble over the points in the cache: a second read must return the scribble.
  {
    std::fstream f(cache, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(10 + 3 * 8);  // past the magic, the count and the centroid
    const float seven = 7.f;
    f.write(reinterpret_cast<const char*>(&seven), 4);
  }
  const Eigen::MatrixX3f second = cached_surface_sample(dir.path() / "m.obj", 300, 4, dir.path() / "cache").points;
  EXPECT_EQ(second(0, 0), 7.f);
  EXPECT_TRUE(second.bottomRows(299).isApprox(fresh.bottomRows(299), 1e-5f));
  // Another count is another cache entry.
  EXPECT_EQ(cached_surface_sample(dir.path() / "m.obj", 50, 4, dir.path() / "cache").points.rows(), 50);
}

TEST(MeshSampling, AreaCentroidWeighsTrianglesByArea) {
  // A big triangle and a small one far away: the centroid stays near the big one,
  // where a mean of the vertices would not.
  TriangleMesh m;
  m.vertices.resize(6, 3);
  m.vertices << 0, 0, 0, 30, 0, 0, 0, 30, 0, 100, 0, 0, 101, 0, 0, 100, 1, 0;
  m.faces.resize(2, 3);
  m.faces << 0, 1, 2, 3, 4, 5;
  const double big = 450, small = 0.5;
  const Eigen::Vector3d expected =
      (big * Eigen::Vector3d(10, 10, 0) + small * Eigen::Vector3d(301.0 / 3, 1.0 / 3, 0)) / (big + small);
  EXPECT_LT((area_centroid(m) - expected).norm(), 1e-9);
  TriangleMesh flat = m;
  flat.vertices.col(1).setZero();
  EXPECT_THROW(area_centroid(flat), std::runtime_error);
}

}  // namespace
}  // namespace nt
