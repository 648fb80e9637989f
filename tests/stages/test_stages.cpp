// SPDX-License-Identifier: BSD-3-Clause
// The built-in stages and the example plugin, run through a pipeline on packets.
#include "../pipeline/fake_stages.hpp"

#include "garment/mesh_io.hpp"
#include "garment/specification.hpp"
#include "pipeline/config.hpp"
#include "pipeline/pipeline.hpp"
#include "stages/builtin.hpp"
#include "scan/scan_io.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <csignal>

namespace fs = std::filesystem;

namespace nt {
namespace {

const fs::path data = NT_TEST_DATA_DIR;

Pipeline pipeline(const std::string& yaml, Data given = Data::None) {
  return test::pipeline_of(yaml, data.string(), given);
}

Packet packet_for(const fs::path& source, const std::string& id = "sample") {
  Packet p;
  p.id = id;
  p.source = source;
  p.output_dir = test::temp_dir("stage");
  return p;
}

using test::run_error;

TEST(Stages, GaussianNoiseHasTheRequestedStatistics) {
  const Pipeline p = pipeline("pipeline:\n  - stage: noise.gaussian\n    with: {sigma: 0.5, seed: 3}\n", Data::Cloud);
  auto run = [&](const std::string& id) {
    Packet packet;
    packet.id = id;
    packet.cloud = make_cloud(Eigen::MatrixX3f::Zero(20000, 3));
    p.run(packet);
    return cloud_points(*packet.cloud);
  };
  const Eigen::MatrixX3f a = run("a");
  const Eigen::ArrayXf flat = Eigen::Map<const Eigen::ArrayXf>(a.data(), a.size());
  const double mean = flat.mean();
  const double std = std::sqrt((flat - float(mean)).square().mean());
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(std, 0.5, 0.01);
  EXPECT_NEAR((flat.abs() < 0.5f).cast<float>().mean(), 0.6827, 0.01);  // Gaussian, not uniform
  EXPECT_TRUE(run("a").isApprox(a));                                    // seeded by stage seed and input
  EXPECT_FALSE(run("b").isApprox(a));                                   // another input, other noise
}

TEST(Stages, ResampleRefusesMorePointsThanAnyScanNeeds) {
  // 2,000,000,000 points validated and then took all memory.
  try {
    pipeline("pipeline:\n  - stage: io.load_scan\n  - stage: pcl.resample\n    with: {points: 2000000000}\n");
    ADD_FAILURE() << "accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.message(), "value 2000000000 is out of range, expected [1, 10000000]");
  }
  EXPECT_NO_THROW(
      pipeline("pipeline:\n  - stage: io.load_scan\n  - stage: pcl.resample\n    with: {points: 10000000}\n"));
}

TEST(Stages, LoadScanReadsMeshLabelsAndTruth) {
  const Pipeline p = pipeline("pipeline:\n  - stage: io.load_scan\n  - stage: pcl.resample\n    with: {points: 300}\n");
  Packet packet = packet_for(data / "scans/skirt_sample/skirt_sample_sim.obj");
  p.run(packet);
  ASSERT_TRUE(packet.mesh);
  EXPECT_EQ(packet.mesh->label_names, (std::vector<std::string>{"front", "back"}));
  ASSERT_TRUE(packet.truth);
  EXPECT_EQ(packet.truth->panels.size(), 2u);
  EXPECT_EQ(packet.truth->stitches.size(), 2u);
  ASSERT_EQ(packet.cloud->size(), 300u);
  ASSERT_EQ(packet.cloud_labels.size(), 300u);
  // Labels follow the points: "front" (0) vertices are those at z >= 0 (make_scans.py).
  double z[2] = {0, 0};
  int n[2] = {0, 0};
  for (size_t i = 0; i < 300; ++i) {
    z[packet.cloud_labels[i]] += (*packet.cloud)[i].z;
    ++n[packet.cloud_labels[i]];
  }
  EXPECT_GT(z[0] / n[0], 8.0);
  EXPECT_LT(z[1] / n[1], -8.0);
}

TEST(Stages, LoadScanUnits) {
  const Pipeline p = pipeline("pipeline:\n  - stage: io.load_scan\n    with: {units: m}\n");
  Packet packet = packet_for(data / "scans/tube_points.xyz");
  p.run(packet);
  EXPECT_NEAR((*packet.cloud)[0].x, 2500.f, 0.01f);
}

TEST(Stages, ResampleMethods) {
  Packet cloud_packet = packet_for(data / "scans/tube_points.pcd");
  const Pipeline fps =
      pipeline("pipeline:\n  - stage: io.load_scan\n  - stage: pcl.resample\n    with: {points: 100, method: fps}\n");
  fps.run(cloud_packet);
  EXPECT_EQ(cloud_packet.cloud->size(), 100u);

  const Pipeline area =
      pipeline("pipeline:\n  - stage: io.load_scan\n  - stage: pcl.resample\n    with: {method: area}\n");
  Packet faceless = packet_for(data / "bad/no_faces.obj");
  EXPECT_EQ(run_error(area, faceless),
            "pcl.resample: " + (data / "bad/no_faces.obj").string() +
                ": mesh has no faces; area sampling needs triangles (use method: random or fps)");
  const Pipeline mesh_only = pipeline("pipeline:\n  - stage: io.load_scan\n    with: {expect: mesh}\n");
  Packet again = packet_for(data / "bad/no_faces.obj");
  EXPECT_EQ(run_error(mesh_only, again),
            "io.load_scan: " + (data / "bad/no_faces.obj").string() +
                ": mesh has no faces (20 vertices only); expect: mesh needs a triangle mesh");
}

TEST(Stages, WritePatternWritesTheTruthWhenThereIsNoPrediction) {
  const Pipeline p = pipeline("pipeline:\n  - stage: io.load_scan\n  - stage: io.write_pattern\n");
  Packet packet = packet_for(data / "scans/skirt_sample/skirt_sample_sim.obj");
  p.run(packet);
  const Pattern written = read_specification(packet.output_dir / "specification.json");
  const Pattern truth = read_specification(data / "scans/skirt_sample/specification.json");
  ASSERT_EQ(written.panels.size(), truth.panels.size());
  EXPECT_TRUE(written.panels[1].vertices[2].isApprox(truth.panels[1].vertices[2]));
  EXPECT_EQ(written.stitches.size(), 2u);
  EXPECT_TRUE(fs::exists(packet.output_dir / "pattern.svg"));

  Packet no_truth = packet_for(data / "scans/tube_mesh.ply");
  EXPECT_EQ(
      run_error(p, no_truth),
      "io.write_pattern: " + (data / "scans/tube_mesh.ply").string() +
          ": no predicted or ground-truth pattern to write (no prediction stage, and no specification.json beside "
          "the input)");
  EXPECT_FALSE(fs::exists(no_truth.output_dir / "specification.json"));
}

// The cutting-table formats take the stage's options: with no allowance the
// DXF has no separate sew line (layer 14); Letter paper reaches the PDF.
TEST(Stages, WritePatternWritesDxfAndPdfWithItsCuttingOptions) {
  auto text_of = [](const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  auto count = [](const std::string& text, const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  };
  const std::string head = "pipeline:\n  - stage: io.load_scan\n  - stage: io.write_pattern\n    with: {formats: [dxf, pdf], ";
  const Pipeline wide = pipeline(head + "seam_allowance: 2.5, paper: letter}\n");
  const Pipeline none = pipeline(head + "seam_allowance: 0, hem_allowance: 0}\n");
  Packet a = packet_for(data / "scans/skirt_sample/skirt_sample_sim.obj");
  wide.run(a);
  Packet b = packet_for(data / "scans/skirt_sample/skirt_sample_sim.obj");
  b.output_dir = a.output_dir / "none";
  fs::create_directories(b.output_dir);
  none.run(b);
  const std::string dxf = text_of(a.output_dir / "pattern.dxf"), plain = text_of(b.output_dir / "pattern.dxf");
  EXPECT_EQ(dxf.substr(dxf.size() - 4), "EOF\n");
  EXPECT_GT(count(dxf, "\n  8\n14\n"), 0u);
  EXPECT_EQ(count(plain, "\n  8\n14\n"), 0u);
  EXPECT_EQ(count(dxf, "Piece Name: "), 2u);
  EXPECT_NE(text_of(a.output_dir / "pattern.pdf").find("/MediaBox [ 0 0 612 792 ]"), std::string::npos);
  EXPECT_NE(text_of(b.output_dir / "pattern.pdf").find("/MediaBox [ 0 0 595.275591 841.889764 ]"), std::string::npos);
}

TEST(Stages, WriteCloudWritesAReadablePly) {
  const Pipeline p = pipeline(
      "pipeline:\n  - stage: io.load_scan\n  - stage: pcl.resample\n    with: {points: 64}\n  - stage: "
      "io.write_cloud\n");
  Packet packet = packet_for(data / "scans/tube_mesh.ply");
  p.run(packet);
  const Scan back = read_scan(packet.output_dir / "points.ply");
  ASSERT_TRUE(back.cloud);
  EXPECT_TRUE(cloud_points(*back.cloud).isApprox(cloud_points(*packet.cloud)));
  for (const auto& e : fs::directory_iterator(packet.output_dir))  // no temporary file left behind
    EXPECT_EQ(e.path().filename(), "points.ply");
}

TEST(Stages, WriteCloudNoticesAWriteCutShortAndLeavesNothing) {
  const Pipeline p = pipeline(
      "pipeline:\n  - stage: io.load_scan\n  - stage: pcl.resample\n    with: {points: 2000}\n"
      "  - stage: io.write_cloud\n    with: {binary: false}\n");
  Packet packet = packet_for(data / "scans/tube_mesh.ply");
  // A file size limit of 20 blocks (10 KiB), as `ulimit -f 20`; the cloud needs
  // about 40 KiB. Once PCL's writer reported such a cut file as written.
  struct rlimit before {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &before), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = before;
  small.rlim_cur = 20 * 512;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string error = "no error";
  try {
    p.run(packet);
  } catch (const std::exception& e) {
    error = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &before);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_NE(error.find("io.write_cloud: " + packet.source.string() + ": cannot write " +
                       (packet.output_dir / "points.ply").string() + ": the file came out incomplete"),
            std::string::npos)
      << error;
  EXPECT_TRUE(fs::is_empty(packet.output_dir));  // neither the file nor its temporary
}

TEST(Stages, LoadPatternNamesClassesThroughAliases) {
  const auto dir = test::temp_dir("stage");
  test::write_text(dir / "classes.json", R"({"classes": [{"name": "skirt_front", "aliases": ["front"]},
                                                      {"name": "skirt_back", "aliases": ["back"]}]})");
  const Pipeline p = pipeline(
      "pipeline:\n  - stage: io.load_pattern\n    with: {panel_classes: " + (dir / "classes.json").string() + "}\n");
  Packet packet = packet_for(data / "scans/skirt_sample/specification.json");
  p.run(packet);
  ASSERT_TRUE(packet.truth);
  ASSERT_EQ(packet.truth->panels.size(), 2u);
  EXPECT_EQ(packet.truth->find("front")->panel_class, "skirt_front");
  EXPECT_EQ(packet.truth->find("back")->panel_class, "skirt_back");
}

TEST(Stages, WriteMeshWritesObjAndLabels) {
  const Pipeline p =
      pipeline("pipeline:\n  - stage: io.load_scan\n    with: {expect: mesh}\n  - stage: io.write_mesh\n");
  Packet packet = packet_for(data / "scans/skirt_sample/skirt_sample_sim.obj");
  p.run(packet);
  const TriangleMesh back = read_obj(packet.output_dir / "mesh.obj");
  EXPECT_EQ(back.faces, packet.mesh->faces);
  const auto labels = read_segmentation_labels(packet.output_dir / "mesh_segmentation.txt");
  EXPECT_EQ(labels, read_segmentation_labels(data / "scans/skirt_sample/skirt_sample_sim_segmentation.txt"));
}

TEST(Stages, CropBoxPluginRunsFromYaml) {
  const Pipeline p =
      pipeline(std::string("plugins: [") + NT_PLUGIN_DIR +
               "]\npipeline:\n  - stage: io.load_scan\n    with: {expect: cloud}\n  - stage: pcl.crop_box\n"
               "    with: {min: [-100, 0, -100], max: [100, 80, 100]}\n");
  Packet packet = packet_for(data / "scans/tube_points.xyz");
  p.run(packet);
  // Of 9 rings at heights 60, 65, ..., 100, those up to 80 remain: 5 rings of 16.
  EXPECT_EQ(packet.cloud->size(), 80u);
  for (const auto& pt : *packet.cloud) EXPECT_LE(pt.y, 80.f);
}

// io.faux makes shapes whose numbers are known: every sphere vertex on the
// ellipsoid, the box's extents exactly its size, the plane flat; the jitter is
// the packet's (same seed and id: the same points) and the cloud is the mesh's vertices.
TEST(Stages, FauxShapesAreWhatTheyClaim) {
  Packet sphere;
  sphere.id = "s";
  pipeline(
      "pipeline:\n  - stage: io.faux\n    with: {shape: sphere, size: [20, 20, 20], center: [1, 2, 3], cells: 8}\n")
      .run(sphere);
  ASSERT_TRUE(sphere.mesh.has_value());
  EXPECT_EQ(sphere.mesh->faces.rows(), 2 * 16 * 16);
  const Eigen::RowVector3f centre(1, 2, 3);
  for (Eigen::Index i = 0; i < sphere.mesh->vertices.rows(); ++i)
    ASSERT_NEAR((sphere.mesh->vertices.row(i) - centre).norm(), 10.f, 1e-4f);
  EXPECT_LE(sphere.mesh->faces.maxCoeff(), sphere.mesh->vertices.rows() - 1);

  Packet box;
  box.id = "b";
  pipeline("pipeline:\n  - stage: io.faux\n").run(box);
  const Eigen::RowVector3f lo = box.mesh->vertices.colwise().minCoeff(), hi = box.mesh->vertices.colwise().maxCoeff();
  EXPECT_TRUE((hi - lo).isApprox(Eigen::RowVector3f(40, 60, 20))) << hi - lo;
  EXPECT_EQ(box.mesh->faces.rows(), 6 * 2 * 16 * 16);
  // Closed and turned outwards: the faces' signed volume is the box's.
  double volume = 0;
  for (Eigen::Index f = 0; f < box.mesh->faces.rows(); ++f) {
    const Eigen::Vector3d a = box.mesh->vertices.row(box.mesh->faces(f, 0)).cast<double>(),
                          b = box.mesh->vertices.row(box.mesh->faces(f, 1)).cast<double>(),
                          c = box.mesh->vertices.row(box.mesh->faces(f, 2)).cast<double>();
    volume += a.dot(b.cross(c)) / 6;
  }
  EXPECT_NEAR(volume, 40.0 * 60 * 20, 1e-3 * 40 * 60 * 20);

  const Pipeline jittered =
      pipeline("pipeline:\n  - stage: io.faux\n    with: {shape: plane, jitter: 0.5, seed: 4, output: cloud}\n");
  auto points = [&](const std::string& id) {
    Packet p;
    p.id = id;
    jittered.run(p);
    EXPECT_FALSE(p.mesh.has_value());
    return cloud_points(*p.cloud);
  };
  const Eigen::MatrixX3f a = points("one"), again = points("one"), other = points("two");
  EXPECT_EQ(a.rows(), 17 * 17);
  EXPECT_TRUE(a == again);
  EXPECT_FALSE(a == other);
  const double sigma = std::sqrt(a.col(2).cast<double>().squaredNorm() / double(a.rows()));
  EXPECT_GT(sigma, 0.4);
  EXPECT_LT(sigma, 0.6);
}

// post.symmetry as a stage: a seam found on one side only is sewn on the other
// too, and says so; with stitches: false it is left as it was.
TEST(Stages, SymmetryAddsTheSeamOfTheOtherSide) {
  const fs::path tee = data.parent_path().parent_path() / "examples/tee/specification.json";
  auto run = [&](const std::string& with) {
    Packet packet;
    packet.id = "tee";
    packet.pattern = read_specification(tee);
    auto& st = packet.pattern->stitches;
    const auto left = std::find_if(
        st.begin(), st.end(), [](const Stitch& s) { return s.a.panel == "sleeve_lf" && s.b.panel == "sleeve_lb"; });
    EXPECT_NE(left, st.end());
    st.erase(left);
    pipeline("pipeline:\n  - stage: post.symmetry\n    with: {" + with + "}\n", Data::Panels | Data::Stitches)
        .run(packet);
    return packet;
  };
  const size_t all = read_specification(tee).stitches.size();
  const Packet fixed = run("");
  EXPECT_EQ(fixed.pattern->stitches.size(), all);
  EXPECT_EQ(fixed.metadata.at("symmetry.stitches_added"), "1");
  int sleeve_seams = 0;
  for (const Stitch& s : fixed.pattern->stitches) sleeve_seams += s.a.panel == "sleeve_lf" && s.b.panel == "sleeve_lb";
  EXPECT_EQ(sleeve_seams, 2);
  const Packet kept = run("stitches: false");
  EXPECT_EQ(kept.pattern->stitches.size(), all - 1);
  EXPECT_EQ(kept.metadata.at("symmetry.stitches_added"), "0");
}

}  // namespace
}  // namespace nt
