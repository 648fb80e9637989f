// Reading scans: every format, and every kind of bad file with its message.
#include "../pipeline/fake_stages.hpp"
#include "stages/io/scan_io.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

namespace fs = std::filesystem;

namespace nt {
namespace {

const fs::path data = NT_TEST_DATA_DIR;

std::string error_of(const fs::path& f) {
  try {
    read_scan(f);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(ScanIO, ReadsAMeshFromPlyAndObjAlike) {
  const Scan ply = read_scan(data / "scans/tube_mesh.ply");
  const Scan obj = read_scan(data / "scans/skirt_sample/skirt_sample_sim.obj");
  ASSERT_TRUE(ply.mesh && obj.mesh);
  EXPECT_EQ(ply.mesh->vertices.rows(), 16 * 9);
  EXPECT_EQ(ply.mesh->faces.rows(), 2 * 16 * 8);
  EXPECT_EQ(obj.mesh->faces, ply.mesh->faces);
  EXPECT_TRUE(obj.mesh->vertices.isApprox(ply.mesh->vertices, 1e-6f));
  // First vertex: radius 20 * 1.25 at angle 0, height 60 (see make_scans.py).
  EXPECT_NEAR(ply.mesh->vertices(0, 0), 25.0f, 1e-4f);
  EXPECT_NEAR(ply.mesh->vertices(0, 1), 60.0f, 1e-4f);
}

TEST(ScanIO, ReadsCloudsAndConvertsUnits) {
  const Scan xyz = read_scan(data / "scans/tube_points.xyz", /*to_cm=*/100.0);
  const Scan pcd = read_scan(data / "scans/tube_points.pcd");
  ASSERT_TRUE(xyz.cloud && pcd.cloud);
  EXPECT_FALSE(xyz.mesh);
  ASSERT_EQ(xyz.cloud->size(), 144u);
  ASSERT_EQ(pcd.cloud->size(), 144u);
  EXPECT_NEAR((*xyz.cloud)[0].x, 2500.0f, 1e-2f);
  EXPECT_NEAR((*pcd.cloud)[0].x, 25.0f, 1e-4f);
  EXPECT_NEAR((*pcd.cloud)[143].y, 100.0f, 1e-4f);
}

TEST(ScanIO, BadFilesSayWhatIsWrong) {
  const fs::path bad = data / "bad";
  EXPECT_EQ(error_of(bad / "empty.ply"), (bad / "empty.ply").string() + ": file is empty");
  EXPECT_EQ(error_of(bad / "nan.xyz"), (bad / "nan.xyz").string() + ": point 1 has a non-finite coordinate (4, nan, 6)");
  EXPECT_EQ(error_of(bad / "unknown.stl"),
            (bad / "unknown.stl").string() + ": unknown extension '.stl' (supported: .ply .obj .pcd .xyz .txt)");
  EXPECT_EQ(error_of(bad / "missing.ply"), (bad / "missing.ply").string() + ": does not exist");
  EXPECT_EQ(error_of(bad), bad.string() + ": is a folder, expected a scan file");
  const std::string truncated = error_of(bad / "truncated.ply");
  EXPECT_EQ(truncated.substr(0, (bad / "truncated.ply").string().size() + 2), (bad / "truncated.ply").string() + ": ");
  EXPECT_TRUE(truncated.find("truncated") != std::string::npos) << truncated;
}

TEST(ScanIO, APlyHeaderDeclaringMoreThanTheFileHoldsIsRefusedBeforeReading) {
  // 400 million vertices in a file of a few hundred bytes: PCL took 23 s and
  // 5 GB to find it malformed.
  const fs::path dir = test::temp_dir("ply_counts");
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 400000000\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const fs::path file = test::write_text(dir / "huge.ply", header + std::string(40, '\0'));
  EXPECT_EQ(error_of(file), file.string() + ": its header declares vertex 400000000, face 1: at least 4800000001 bytes, "
                                            "but the file has " + std::to_string(fs::file_size(file)) +
                                            " (truncated, or a damaged header)");
  const fs::path ascii = test::write_text(
      dir / "ascii.ply", "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
                         "end_header\n0 0 0\n1 0 0\n");
  EXPECT_NE(error_of(ascii).find("declares vertex 5: at least 30 bytes"), std::string::npos) << error_of(ascii);
}

TEST(ScanIO, APointTooFarForAGarmentIsRefused) {
  const fs::path dir = test::temp_dir("far_point");
  const fs::path file = test::write_text(dir / "far.xyz", "0 0 0\n1 2 3\n1e38 0 0\n");
  EXPECT_EQ(error_of(file), file.string() + ": point 2 lies at (1e+38, 0, 0), too far from the origin for a garment in "
                                            "any unit: a damaged file?");
}

TEST(ScanIO, XyzLinesThatAreNotPointsAreRefusedWithTheirNumber) {
  const fs::path dir = test::temp_dir("xyz_lines");
  const fs::path text = test::write_text(dir / "text.xyz", "0 0 0\n1 2 3\nsee above\n4 5 6\n");
  EXPECT_EQ(error_of(text), text.string() + ": line 3: expected 3 numbers, as on the first data line, found \"see above\"");
  // PCL would read these as points.
  const fs::path blank = test::write_text(dir / "blank.xyz", "0 0 0\n1 2 3\n\n");
  EXPECT_EQ(error_of(blank), blank.string() + ": line 3 is blank: an ASCII cloud holds one point per line and "
                                              "nothing else (remove it)");
  const fs::path comment = test::write_text(dir / "comment.xyz", "# x y z\n0 0 0\n");
  EXPECT_NE(error_of(comment).find("line 1 is a comment"), std::string::npos) << error_of(comment);
  const fs::path two = test::write_text(dir / "two.xyz", "0 0 0\n1 2\n");
  EXPECT_EQ(error_of(two), two.string() + ": line 2: expected 3 numbers, as on the first data line, found \"1 2\"");
  const fs::path good = test::write_text(dir / "good.xyz", "0,0,0\n1 2 3\n4\t5\t6\n");
  EXPECT_EQ(read_scan(good).cloud->size(), 3u);
}

TEST(ScanIO, AnAsciiPlyHoldsNumbersAndNoMoreThanItsHeaderDeclares) {
  const fs::path dir = test::temp_dir("ascii_ply");
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                             "property float z\nend_header\n";
  // PCL read the word as NaN, and the message said "non-finite".
  const fs::path word = test::write_text(dir / "word.ply", header + "0 0 0\n1 two 3\n4 5 6\n");
  EXPECT_EQ(error_of(word), word.string() + ": line 9 (vertex 1): \"two\" is not a number");
  // PCL stopped after the declared three and dropped the fourth without a word.
  const fs::path more = test::write_text(dir / "more.ply", header + "0 0 0\n1 2 3\n4 5 6\n7 8 9\n");
  EXPECT_EQ(error_of(more), more.string() + ": line 11: more data than its header declares (vertex 3); fix the "
                                            "element counts in the header");
  const fs::path good = test::write_text(dir / "good.ply", header + "0 0 0\n1 2 3\n4 5 6\n\n");
  EXPECT_EQ(read_scan(good).cloud->size(), 3u);
}

TEST(ScanIO, ObjFaceErrorsCountAsTheFileDoes) {
  const fs::path dir = test::temp_dir("obj_faces");
  // OBJ numbers vertices from 1: vertex 4 of 3 is on line 5.
  const fs::path file = test::write_text(dir / "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n");
  EXPECT_EQ(error_of(file), file.string() + ": line 5: face 2 references vertex 4, but the file has 3 vertices "
                                            "(numbered from 1)");
}

TEST(ScanIO, ASymbolicLinkLoopIsNamedSo) {
  const fs::path dir = test::temp_dir("link_loop");
  fs::create_symlink(dir / "b.ply", dir / "a.ply");
  fs::create_symlink(dir / "a.ply", dir / "b.ply");
  EXPECT_EQ(error_of(dir / "a.ply"), (dir / "a.ply").string() + ": is a loop of symbolic links");
  fs::create_symlink(dir / "gone.ply", dir / "dangling.ply");
  EXPECT_EQ(error_of(dir / "dangling.ply"), (dir / "dangling.ply").string() + ": is a symbolic link to a missing path");
}

TEST(ScanIO, AFacelessObjIsACloud) {
  const Scan s = read_scan(data / "bad/no_faces.obj");
  EXPECT_FALSE(s.mesh);
  ASSERT_TRUE(s.cloud);
  EXPECT_EQ(s.cloud->size(), 20u);
}

}  // namespace
}  // namespace nt
