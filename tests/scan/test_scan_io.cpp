// SPDX-License-Identifier: BSD-3-Clause
// Reading scans: every format, and every kind of bad file with its message.
#include "../pipeline/fake_stages.hpp"
#include "scan/scan_io.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <set>
#include <vector>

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

// Each triangle as its three corners, rounded to 0.1 mm and sorted: the same
// surface whatever order and numbering a format gives its vertices.
std::multiset<std::array<long, 9>> triangles_of(const Mesh& m) {
  std::multiset<std::array<long, 9>> out;
  for (Eigen::Index f = 0; f < m.faces.rows(); ++f) {
    std::array<std::array<long, 3>, 3> c;
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d) c[size_t(k)][size_t(d)] = std::lround(m.vertices(m.faces(f, k), d) * 1e3);
    std::sort(c.begin(), c.end());
    std::array<long, 9> t;
    for (int k = 0; k < 9; ++k) t[size_t(k)] = c[size_t(k / 3)][size_t(k % 3)];
    out.insert(t);
  }
  return out;
}

TEST(ScanIO, ReadsStlAsciiAndBinaryAsTheSameMesh) {
  const Scan ply = read_scan(data / "scans/tube_mesh.ply");
  const Scan ascii = read_scan(data / "stl/tube_mesh.stl");
  const Scan binary = read_scan(data / "stl/tube_mesh_binary.stl");  // its header starts with "solid" too
  ASSERT_TRUE(ascii.mesh && binary.mesh);
  // STL repeats each corner per triangle; shared corners become one vertex again.
  EXPECT_EQ(ascii.mesh->vertices.rows(), 16 * 9);
  EXPECT_EQ(binary.mesh->vertices.rows(), 16 * 9);
  EXPECT_EQ(ascii.mesh->faces.rows(), 2 * 16 * 8);
  EXPECT_EQ(triangles_of(*ascii.mesh), triangles_of(*ply.mesh));
  EXPECT_EQ(triangles_of(*binary.mesh), triangles_of(*ply.mesh));
  // Units apply as to every format.
  const Scan metres = read_scan(data / "stl/tube_mesh.stl", /*to_cm=*/100.0);
  EXPECT_NEAR(metres.mesh->vertices.col(1).maxCoeff(), 100.0f * 100.0f, 1e-2f);
}

TEST(ScanIO, APcdHeaderDeclaringNoPointsIsRefused) {
  const fs::path dir = test::temp_dir("pcd_empty");
  const std::string head = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 144\n";
  const fs::path none = test::write_text(dir / "none.pcd", head + "HEIGHT 0\nDATA ascii\n1 2 3\n");
  EXPECT_EQ(error_of(none), none.string() + ": the PCD header declares no points (WIDTH x HEIGHT is 0)");
  const fs::path two = test::write_text(dir / "two.pcd", head + "HEIGHT 1 1\nDATA ascii\n1 2 3\n");
  EXPECT_EQ(error_of(two), two.string() + ": the PCD header's HEIGHT line has 2 values, expected 1");
}

TEST(ScanIO, AsciiStlFollowsItsGrammar) {
  const fs::path dir = test::temp_dir("stl_grammar");
  const std::string facet =
      "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n";
  auto error = [&](const std::string& name, const std::string& text) {
    return error_of(test::write_text(dir / name, text)).substr((dir / name).string().size() + 2);
  };
  // Two solids of one triangle each, mixed case, no trouble.
  const fs::path ok =
      test::write_text(dir / "ok.stl", "solid a\n" + facet + "endsolid a\nSOLID b\n" + facet + "ENDSOLID\n");
  EXPECT_EQ(read_scan(ok).mesh->faces.rows(), 2);
  // What fuzz/fuzz_scan sent VTK's parser out of memory with: a word that is
  // no STL keyword, vertex lines out of place, a control byte.
  EXPECT_EQ(error("word.stl", "solid x\n" + facet + "vertex 1 endloop\nendsolid\n"),
            "line 9: \"vertex\" where ASCII STL has \"facet\" or \"endsolid\"");
  EXPECT_EQ(error("nul.stl", "solid x\n" + facet + std::string("ver\x04\0tex 0 0 0\n", 15) + "endsolid\n"),
            "line 9: a control byte in ASCII STL");
  EXPECT_EQ(error("four.stl",
                  "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nvertex 1 1 0\n"),
            "line 7: a facet with more than 3 vertices");
  EXPECT_EQ(error("cut.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"),
            "ASCII STL that ends inside a facet (truncated?)");
  EXPECT_EQ(error("text.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 zero 0\n"),
            "line 4: \"zero\" is not a number");
  // VTK read a name with a byte beyond ASCII as a binary header, and its
  // triangle count from the name (out of memory; found by fuzz/fuzz_scan).
  EXPECT_EQ(error("name.stl", "solid \x8f\x8f tube\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                              "vertex 0 1 0\nendloop\nendfacet\nendsolid tube\n"),
            "line 1: a byte beyond ASCII (in a name?): ASCII STL is plain ASCII text");
}

TEST(ScanIO, AnObjNamingMaterialLibrariesIsReadWithoutThem) {
  // PCL reads every material file an OBJ names; one it could not make sense
  // of hung it (found by fuzz/fuzz_scan). The geometry needs none.
  const fs::path dir = test::temp_dir("obj_mtllib");
  const std::string tube = [] {
    std::ifstream in(data / "scans/skirt_sample/skirt_sample_sim.obj");
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  fs::create_directories(dir / "folder.mtl");
  const fs::path file = test::write_text(dir / "named.obj", "mtllib folder.mtl missing.mtl\nusemtl cloth\n" + tube);
  const Scan scan = read_scan(file);
  ASSERT_TRUE(scan.mesh);
  EXPECT_EQ(triangles_of(*scan.mesh), triangles_of(*read_scan(data / "scans/tube_mesh.ply").mesh));
  // Line numbers in messages stay those of the file itself.
  const fs::path bad = test::write_text(dir / "bad.obj", "mtllib missing.mtl\nv 1 2\n");
  EXPECT_EQ(error_of(bad), bad.string() + ": line 2: \"v\" with 2 values, expected 3 to 7");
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
  EXPECT_EQ(error_of(bad / "nan.xyz"),
            (bad / "nan.xyz").string() + ": point 1 has a non-finite coordinate (4, nan, 6)");
  EXPECT_EQ(error_of(bad / "unknown.fbx"),
            (bad / "unknown.fbx").string() + ": unknown extension '.fbx' (supported: .ply .obj .stl .pcd .xyz .txt)");
  EXPECT_EQ(error_of(bad / "no_triangles.stl"), (bad / "no_triangles.stl").string() + ": ASCII STL with no triangles");
  EXPECT_EQ(error_of(bad / "truncated.stl"),
            (bad / "truncated.stl").string() +
                ": binary STL (its header declares 256 triangles, 12884 bytes, but the file "
                "has 4294: truncated, or a damaged header)");
  EXPECT_EQ(error_of(bad / "vertex_two_numbers.stl"),
            (bad / "vertex_two_numbers.stl").string() + ": line 5: \"vertex\" with 2 values, expected 3");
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
  EXPECT_EQ(error_of(file), file.string() +
                                ": its header declares vertex 400000000, face 1: at least 4800000001 bytes, "
                                "but the file has " +
                                std::to_string(fs::file_size(file)) + " (truncated, or a damaged header)");
  const fs::path ascii =
      test::write_text(dir / "ascii.ply",
                       "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
                       "end_header\n0 0 0\n1 0 0\n");
  EXPECT_NE(error_of(ascii).find("declares vertex 5: at least 30 bytes"), std::string::npos) << error_of(ascii);
}

TEST(ScanIO, APointTooFarForAGarmentIsRefused) {
  const fs::path dir = test::temp_dir("far_point");
  const fs::path file = test::write_text(dir / "far.xyz", "0 0 0\n1 2 3\n1e38 0 0\n");
  EXPECT_EQ(error_of(file), file.string() +
                                ": point 2 lies at (1e+38, 0, 0), too far from the origin for a garment in "
                                "any unit: a damaged file?");
}

// A binary little-endian PLY of vertices with double coordinates.
fs::path write_double_ply(const fs::path& file, const std::vector<double>& xyz) {
  std::ofstream out(file, std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\nelement vertex " << xyz.size() / 3
      << "\nproperty double x\nproperty double y\nproperty double z\nend_header\n";
  out.write(reinterpret_cast<const char*>(xyz.data()), std::streamsize(xyz.size() * sizeof(double)));
  return file;
}

// pcl::fromPCLPointCloud2 maps only float fields: coordinates a file stores
// as double (Open3D writes its PLY clouds so) came out as zeros.
TEST(ScanIO, CoordinatesStoredAsDoublesOrIntegersAreReadAsTheyAre) {
  const fs::path dir = test::temp_dir("doubles");
  const std::string points = "1.5 -2.25 3\n4 5 6.75\n-7 8 9\n";
  const fs::path ply = test::write_text(dir / "double.ply",
                                        "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\n"
                                        "property double y\nproperty double z\nend_header\n" + points);
  const fs::path binary = write_double_ply(dir / "double_binary.ply", {1.5, -2.25, 3, 4, 5, 6.75, -7, 8, 9});
  const fs::path pcd = test::write_text(dir / "double.pcd",
                                        "VERSION 0.7\nFIELDS x y z\nSIZE 8 8 8\nTYPE F F F\nCOUNT 1 1 1\n"
                                        "WIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n" + points);
  const fs::path ints = test::write_text(dir / "int.pcd",
                                         "VERSION 0.7\nFIELDS x y z\nSIZE 2 2 2\nTYPE I I I\nCOUNT 1 1 1\n"
                                         "WIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n1 -2 3\n4 5 6\n-7 8 9\n");
  const float expected[9] = {1.5f, -2.25f, 3, 4, 5, 6.75f, -7, 8, 9};
  for (const fs::path& f : {ply, binary, pcd, ints}) {
    const Scan scan = read_scan(f);
    ASSERT_TRUE(scan.cloud) << f;
    ASSERT_EQ(scan.cloud->size(), 3u) << f;
    for (int i = 0; i < 3; ++i) {
      const auto& p = (*scan.cloud)[size_t(i)];
      // The integer file holds the values cut to whole numbers.
      auto want = [&](int k) { return f == ints ? std::trunc(expected[k]) : expected[k]; };
      EXPECT_EQ(p.x, want(3 * i)) << f;
      EXPECT_EQ(p.y, want(3 * i + 1)) << f;
      EXPECT_EQ(p.z, want(3 * i + 2)) << f;
    }
  }
}

// PCL keeps coordinates in floats: it read 3e306 in an XYZ file as 0 and in
// an ASCII PLY as NaN, and a binary double one overflowed in the conversion.
TEST(ScanIO, NumbersBeyondWhatAFloatHoldsAreRefusedWhereTheyAre) {
  const fs::path dir = test::temp_dir("beyond_float");
  const fs::path xyz = test::write_text(dir / "big.xyz", "0 0 0\n3e306 1 2\n");
  EXPECT_EQ(error_of(xyz), xyz.string() +
                               ": line 2: \"3e306\" is beyond the range of the 32-bit numbers a scan is read "
                               "into (3.4e38)");
  const fs::path ply = test::write_text(dir / "big.ply",
                                        "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                                        "property float y\nproperty float z\nend_header\n0 0 0\n1 -3e306 2\n");
  EXPECT_EQ(error_of(ply), ply.string() +
                               ": line 9 (vertex 1): \"-3e306\" is beyond the range of the 32-bit numbers a "
                               "scan is read into (3.4e38)");
  const fs::path obj = test::write_text(dir / "big.obj", "v 0 0 0\nv 1e39 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_NE(error_of(obj).find("big.obj: line 2: \"1e39\" is beyond the range"), std::string::npos)
      << error_of(obj);
  const fs::path binary = write_double_ply(dir / "big_binary.ply", {0, 0, 0, 1, 2, 3e306});
  EXPECT_EQ(error_of(binary), binary.string() +
                                  ": point 1 has a coordinate (3e+306) beyond the range of the 32-bit numbers "
                                  "a scan is read into (3.4e38)");
}

TEST(ScanIO, XyzLinesThatAreNotPointsAreRefusedWithTheirNumber) {
  const fs::path dir = test::temp_dir("xyz_lines");
  const fs::path text = test::write_text(dir / "text.xyz", "0 0 0\n1 2 3\nsee above\n4 5 6\n");
  EXPECT_EQ(error_of(text),
            text.string() + ": line 3: expected 3 numbers, as on the first data line, found \"see above\"");
  // PCL would read these as points.
  const fs::path blank = test::write_text(dir / "blank.xyz", "0 0 0\n1 2 3\n\n");
  EXPECT_EQ(error_of(blank), blank.string() +
                                 ": line 3 is blank: an ASCII cloud holds one point per line and "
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
  const std::string header =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n";
  // PCL read the word as NaN, and the message said "non-finite".
  const fs::path word = test::write_text(dir / "word.ply", header + "0 0 0\n1 two 3\n4 5 6\n");
  EXPECT_EQ(error_of(word), word.string() + ": line 9 (vertex 1): \"two\" is not a number");
  // PCL stopped after the declared three and dropped the fourth without a word.
  const fs::path more = test::write_text(dir / "more.ply", header + "0 0 0\n1 2 3\n4 5 6\n7 8 9\n");
  EXPECT_EQ(error_of(more), more.string() +
                                ": line 11: more data than its header declares (vertex 3); fix the "
                                "element counts in the header");
  const fs::path good = test::write_text(dir / "good.ply", header + "0 0 0\n1 2 3\n4 5 6\n\n");
  EXPECT_EQ(read_scan(good).cloud->size(), 3u);
}

TEST(ScanIO, ObjFaceErrorsCountAsTheFileDoes) {
  const fs::path dir = test::temp_dir("obj_faces");
  // OBJ numbers vertices from 1: vertex 4 of 3 is on line 5.
  const fs::path file = test::write_text(dir / "bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n");
  EXPECT_EQ(error_of(file), file.string() +
                                ": line 5: face 2 references vertex 4, but the file has 3 vertices "
                                "(numbered from 1)");
}

TEST(ScanIO, ObjLinesPclWouldMisreadAreRefusedWithTheirLine) {
  // Found by fuzz/fuzz_scan: a vertex line of two numbers crashed PCL's reader.
  const fs::path dir = test::temp_dir("obj_lines");
  const fs::path two = test::write_text(dir / "two.obj", "v 0 0 0\nv 25 600\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(error_of(two), two.string() + ": line 2: \"v\" with 2 values, expected 3 to 7");
  const fs::path word = test::write_text(dir / "word.obj", "# a comment\nv 0 0 0\nv 1 zero 0\n");
  EXPECT_EQ(error_of(word), word.string() + ": line 3: \"zero\" is not a number");
  const fs::path face = test::write_text(dir / "face.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n");
  EXPECT_EQ(error_of(face), face.string() + ": line 4: \"f\" with 2 values, expected at least 3");
  const fs::path good = test::write_text(dir / "good.obj",
                                         "o x\nv 0 0 0 1 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\n"
                                         "usemtl m\nf 1/1/1 2//1 -1\n");
  EXPECT_EQ(read_scan(good).mesh->faces.rows(), 1);
}

TEST(ScanIO, WhatPclThrowsNamesTheFile) {
  // Found by fuzz/fuzz_scan: PCL's OBJ header reader threw std::out_of_range
  // on a broken mtllib line; the message was libstdc++'s alone.
  const fs::path dir = test::temp_dir("pcl_throws");
  std::ifstream kept(data.parent_path().parent_path() / "fuzz/regressions/fuzz_scan/obj_mtllib_throws",
                     std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(kept)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 1u);
  const fs::path file = dir / "mtllib.obj";
  std::ofstream(file, std::ios::binary) << bytes.substr(1);  // the first byte picked the format
  EXPECT_EQ(error_of(file).rfind(file.string() + ": PCL could not read the file (", 0), 0u) << error_of(file);
}

TEST(ScanIO, ASymbolicLinkLoopIsNamedSo) {
  const fs::path dir = test::temp_dir("link_loop");
  fs::create_symlink(dir / "b.ply", dir / "a.ply");
  fs::create_symlink(dir / "a.ply", dir / "b.ply");
  EXPECT_EQ(error_of(dir / "a.ply"), (dir / "a.ply").string() + ": is a loop of symbolic links");
  fs::create_symlink(dir / "gone.ply", dir / "dangling.ply");
  EXPECT_EQ(error_of(dir / "dangling.ply"), (dir / "dangling.ply").string() + ": is a symbolic link to a missing path");
}

TEST(ScanIO, APlyHeaderLineItDoesNotKnowIsRefused) {
  // Found by fuzz/fuzz_scan: with "element face" misspelt, the face list
  // became a property of the vertices and PCL's reader aborted the process.
  const fs::path dir = test::temp_dir("ply_header");
  const std::string start =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  const fs::path misspelt =
      test::write_text(dir / "misspelt.ply", start +
                                                 "eliment face 1\nproperty list uchar int "
                                                 "vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(error_of(misspelt), misspelt.string() +
                                    ": line 7 of the PLY header, \"eliment face 1\", is not a header "
                                    "line (format, comment, obj_info, element, property or end_header)");
  const fs::path typo =
      test::write_text(dir / "typo.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty flot x\nend_header\n0\n");
  EXPECT_EQ(error_of(typo), typo.string() +
                                ": line 4 of the PLY header, \"property flot x\", is not \"property TYPE "
                                "NAME\" with a PLY type");
  // Found by fuzz/fuzz_scan: no element named "vertex" (UBSan: a reference to
  // the first of no points).
  const fs::path no_vertex = test::write_text(dir / "no_vertex.ply",
                                              "ply\nformat ascii 1.0\nelement uint8vertex 1\n"
                                              "property float x\nend_header\n0\n");
  EXPECT_EQ(error_of(no_vertex),
            no_vertex.string() + ": its PLY header declares no vertex element (elements: uint8vertex 1)");
  const fs::path not_ply = test::write_text(dir / "not.ply", "solid cube\n");
  EXPECT_EQ(error_of(not_ply),
            not_ply.string() + ": line 1 of the PLY header, \"solid cube\", is not \"ply\": not a PLY file");
}

TEST(ScanIO, APcdHeaderIsCheckedBeforePclReadsIt) {
  const fs::path dir = test::temp_dir("pcd");
  // One NUL byte crashed PCL's PCD reader (found by fuzz/fuzz_scan).
  const fs::path nul = dir / "nul.pcd";
  std::ofstream(nul, std::ios::binary).write("\0", 1);
  EXPECT_NE(error_of(nul).find("nul.pcd: not a PCD header"), std::string::npos) << error_of(nul);
  const std::string head = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  const fs::path many = test::write_text(
      dir / "many.pcd", head + "WIDTH 1000000\nHEIGHT 1\nPOINTS 1000000\nDATA binary\n" + std::string(24, '\0'));
  EXPECT_EQ(error_of(many), many.string() +
                                ": its header declares 1000000 points (binary): at least 12000000 bytes "
                                "after the header, but the file has 24 (truncated, or a damaged header)");
  const fs::path no_z = test::write_text(dir / "no_z.pcd",
                                         "VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nWIDTH 1\n"
                                         "HEIGHT 1\nDATA ascii\n1 2\n");
  EXPECT_EQ(error_of(no_z), no_z.string() + ": the PCD file has no z field (FIELDS x ...)");
  const fs::path sizes = test::write_text(dir / "sizes.pcd",
                                          "VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\n"
                                          "WIDTH 1\nHEIGHT 1\nDATA ascii\n1 2 3\n");
  EXPECT_EQ(error_of(sizes), sizes.string() + ": the PCD header's SIZE has 2 entries for 3 fields");
  // A 2-byte float: PCL wrote 4 bytes per value past the cloud it sized (found by fuzz/fuzz_scan).
  const fs::path half = test::write_text(dir / "half.pcd",
                                         "VERSION 0.7\nFIELDS x y z\nSIZE 2 4 4\nTYPE F F F\n"
                                         "WIDTH 2\nHEIGHT 1\nDATA ascii\n1 2 3\n4 5 6\n");
  EXPECT_EQ(error_of(half),
            half.string() + ": the PCD header's field x is TYPE F (floating point) with SIZE 2, expected 4 or 8");
  // ASCII data: PCL dropped a line of another length without a word, and read
  // past its fields on " FIELDSDATA970" after the header (found by fuzz/fuzz_scan).
  const std::string three = head + "WIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n";
  const fs::path word = test::write_text(dir / "word.pcd", three + " FIELDSDATA970\n1 2 3\n4 5 6\n");
  EXPECT_EQ(error_of(word), word.string() + ": line 10: \"FIELDSDATA970\" is not a number");
  const fs::path two = test::write_text(dir / "two.pcd", three + "10 20 30\n40 50\n70 80 90\n");
  EXPECT_EQ(error_of(two), two.string() + ": line 11: 2 values, but the header declares 3 per point");
  const fs::path more = test::write_text(dir / "more.pcd", three + "1 2 3\n4 5 6\n7 8 9\n1 1 1\n");
  EXPECT_EQ(error_of(more), more.string() + ": line 13: more points than its header declares (3)");
  const fs::path fewer = test::write_text(dir / "fewer.pcd", three + "10 20 30\n40 50 60\n");
  EXPECT_EQ(error_of(fewer), fewer.string() + ": its header declares 3 points, but it holds 2");
  // A field of no values: PCL read past its list of fields (found by fuzz/fuzz_scan).
  const fs::path none = test::write_text(dir / "none.pcd",
                                         "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 0 1 1\n"
                                         "WIDTH 2\nHEIGHT 1\nDATA ascii\n1 2\n4 5\n");
  EXPECT_EQ(error_of(none),
            none.string() + ": the PCD header's COUNT for field x is 0: every field holds at least one value");
  const fs::path good =
      test::write_text(dir / "good.pcd", head + "WIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3\n4 5 6\n");
  EXPECT_EQ(read_scan(good).cloud->size(), 2u);
}

// PCL read on past a header with no end_header and bound a reference to the
// first of no vertices (UBSan; found by fuzz/fuzz_scan).
TEST(ScanIO, APlyHeaderWithoutEndHeaderIsRefused) {
  const fs::path dir = test::temp_dir("ply_no_end");
  const fs::path file =
      test::write_text(dir / "open.ply", "ply\nformat ascii 1.0\nelement vertex 000\nobj_info float \n");
  EXPECT_EQ(error_of(file), file.string() + ": its PLY header has no end_header line (in its first 64 KiB)");
}

// PCL's OBJ reader takes a line of only blanks (" ", or "\r" between the
// Windows line ends of an empty line) for the line before it: it read a
// vertex twice and wrote the last one past the end of the cloud (heap
// corruption, found by fuzz/fuzz_scan). Such lines reach PCL empty.
TEST(ScanIO, BlankLinesOfAnObjWithWindowsLineEndsAreNotReadAsVertices) {
  const fs::path dir = test::temp_dir("obj_blank_lines");
  const fs::path file =
      test::write_text(dir / "crlf.obj", "v 0 0 0\r\n\r\nv 10 0 0\r\n \r\nv 0 10 0\r\n\t\r\nv 0 0 10\r\n\r\n");
  const Scan s = read_scan(file);
  ASSERT_TRUE(s.cloud);
  ASSERT_EQ(s.cloud->size(), 4u);
  const float expected[4][3] = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {0, 0, 10}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ((*s.cloud)[i].x, expected[i][0]) << i;
    EXPECT_EQ((*s.cloud)[i].y, expected[i][1]) << i;
    EXPECT_EQ((*s.cloud)[i].z, expected[i][2]) << i;
  }
}

TEST(ScanIO, AFacelessObjIsACloud) {
  const Scan s = read_scan(data / "bad/no_faces.obj");
  EXPECT_FALSE(s.mesh);
  ASSERT_TRUE(s.cloud);
  EXPECT_EQ(s.cloud->size(), 20u);
}

}  // namespace
}  // namespace nt
