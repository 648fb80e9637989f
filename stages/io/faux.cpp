// SPDX-License-Identifier: BSD-3-Clause
// io.faux: a known shape instead of a scan (as PDAL's FauxReader), so that a
// stage can be tested, or a pipeline tried, on data whose answer is known: a
// sphere (an ellipsoid with the given diameters), a plane facing +z, or a
// closed box, optionally with seeded Gaussian jitter.
#include "pipeline/registry.hpp"
#include "scan/scan_io.hpp"

#include <cmath>
#include <random>

namespace nt {
namespace {

// A (cells+1) x (cells+1) grid of surface(u, v), u and v in [0, 1], as triangles.
template <class Surface>
void add_grid(TriangleMesh& mesh, int cells, Surface&& surface) {
  const Eigen::Index base = mesh.vertices.rows(), side = cells + 1;
  mesh.vertices.conservativeResize(base + side * side, 3);
  for (int i = 0; i <= cells; ++i)
    for (int j = 0; j <= cells; ++j)
      mesh.vertices.row(base + i * side + j) = surface(double(i) / cells, double(j) / cells).template cast<float>();
  const Eigen::Index faces = mesh.faces.rows();
  mesh.faces.conservativeResize(faces + 2 * cells * cells, 3);
  Eigen::Index f = faces;
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j) {
      const int a = int(base + i * side + j), b = a + 1, c = a + int(side), d = c + 1;
      mesh.faces.row(f++) = Eigen::RowVector3i(a, c, b);
      mesh.faces.row(f++) = Eigen::RowVector3i(b, c, d);
    }
}

}  // namespace

class Faux : public Stage {
  std::string shape_, output_;
  std::vector<double> size_, center_;
  int cells_ = 16, seed_ = 0;
  double jitter_cm_ = 0;

  void declare(Params& p) override {
    p.add_choice("shape", &shape_, "box", {"sphere", "plane", "box"},
                 "sphere: an ellipsoid with diameters `size`; plane: size x by y at z 0, facing +z; box: closed, of "
                 "extents `size`");
    p.add("size", &size_, {40, 60, 20}, "Extents along x, y, z, cm (a garment-sized box by default)").length(3);
    p.add("center", &center_, {0, 0, 0}, "Where the shape's centre is, cm").length(3);
    p.add("cells", &cells_, 16,
          "Grid cells along each side of every face (the sphere's one grid, pole to pole: twice as many)")
        .range(1, 1000);
    p.add("jitter", &jitter_cm_, 0.0, "Standard deviation of Gaussian noise on every vertex, cm").min(0);
    p.add("seed", &seed_, 0, "Random seed of the jitter (combined with the packet's id)");
    p.add_choice("output", &output_, "mesh", {"mesh", "cloud"}, "A triangle mesh, or its vertices as a point cloud");
  }
  Data provides() const override { return output_ == "mesh" ? Data::Mesh : Data::Cloud; }

  void run(Packet& packet) const override {
    const Eigen::Vector3d half = Eigen::Vector3d(size_[0], size_[1], size_[2]) / 2,
                          centre(center_[0], center_[1], center_[2]);
    Mesh mesh;
    mesh.vertices.resize(0, 3);
    mesh.faces.resize(0, 3);
    if (shape_ == "sphere") {
      add_grid(mesh, cells_ * 2, [&](double u, double v) {
        const double theta = 2 * M_PI * u, phi = M_PI * v;
        return Eigen::Vector3d(std::sin(phi) * std::cos(theta), std::cos(phi), std::sin(phi) * std::sin(theta));
      });
    } else if (shape_ == "plane") {
      add_grid(mesh, cells_, [](double u, double v) { return Eigen::Vector3d(2 * u - 1, 2 * v - 1, 0); });
    } else {
      // Six faces, each seen from outside with its triangles turning the same way.
      for (int axis = 0; axis < 3; ++axis)
        for (int sign : {-1, 1})
          add_grid(mesh, cells_, [&](double u, double v) {
            Eigen::Vector3d p;
            p[axis] = sign;
            p[(axis + 1) % 3] = sign * (2 * u - 1);
            p[(axis + 2) % 3] = 2 * v - 1;
            return p;
          });
    }
    std::mt19937_64 rng(packet.seed_for(std::uint64_t(seed_)));
    std::normal_distribution<double> noise(0, jitter_cm_ > 0 ? jitter_cm_ : 1);
    for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i) {
      Eigen::Vector3d v = centre + mesh.vertices.row(i).cast<double>().transpose().cwiseProduct(half);
      if (jitter_cm_ > 0) v += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      mesh.vertices.row(i) = v.transpose().cast<float>();
    }
    if (output_ == "mesh") {
      packet.mesh = std::move(mesh);
    } else {
      packet.mesh.reset();
      packet.cloud = make_cloud(mesh.vertices);
    }
  }
};

NT_REGISTER_STAGE(Faux, "io.faux", "A known shape (sphere, plane, box) instead of a scan, for tests and trials");

}  // namespace nt
