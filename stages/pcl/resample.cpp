// SPDX-License-Identifier: BSD-3-Clause
#include "pipeline/registry.hpp"
#include "scan/scan_io.hpp"
#include "scan/sampling.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace nt {

class Resample : public Stage {
  int points_ = 2000, seed_ = 0;
  std::string method_;

  void declare(Params& p) override {
    p.add("points", &points_, 2000, "Number of points to produce, exactly").min(1).max(10000000);
    p.add_choice("method", &method_, "auto", {"auto", "area", "random", "fps"},
                 "area: uniform by area on the mesh surface; random / fps: a random or farthest-point subset of the "
                 "points; auto: area for meshes, random for clouds");
    p.add("seed", &seed_, 0, "Random seed (combined with the input's id, so results do not depend on thread order)");
  }
  Needs needs() const override { return Data::Geometry; }
  Data provides() const override { return Data::Cloud; }

  void run(Packet& packet) const override {
    const std::uint64_t seed = packet.seed_for(std::uint64_t(seed_));
    std::string method = method_;
    if (method == "auto") method = packet.mesh ? "area" : "random";
    if (method == "area") {
      if (!packet.mesh)
        throw StageError("mesh has no faces; area sampling needs triangles (use method: random or fps)");
      SurfaceSample s = sample_surface(*packet.mesh, points_, seed);
      packet.cloud = make_cloud(s.points);
      packet.cloud_labels.clear();
      if (!packet.mesh->labels.empty())
        for (int f : s.faces) packet.cloud_labels.push_back(packet.mesh->labels[size_t(packet.mesh->faces(f, 0))]);
      return;
    }
    std::vector<int> old_labels;
    if (!packet.cloud) {  // a mesh's vertices stand in for the cloud
      packet.cloud = make_cloud(packet.mesh->vertices);
      old_labels = packet.mesh->labels;
    } else {
      old_labels = packet.cloud_labels;
    }
    const std::vector<int> keep =
        method == "fps" ? sample_farthest(*packet.cloud, points_, seed) : sample_random(*packet.cloud, points_, seed);
    auto out = std::make_shared<Cloud>();
    packet.cloud_labels.clear();
    for (int i : keep) {
      out->push_back((*packet.cloud)[size_t(i)]);
      if (!old_labels.empty()) packet.cloud_labels.push_back(old_labels[size_t(i)]);
    }
    packet.cloud = out;
  }
};

NT_REGISTER_STAGE(Resample, "pcl.resample",
                  "Exactly N points: area-weighted on a mesh, random or farthest-point on a cloud");

}  // namespace nt
