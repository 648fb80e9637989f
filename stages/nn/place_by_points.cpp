// SPDX-License-Identifier: BSD-3-Clause
#include "nn/point_placement.hpp"
#include "pipeline/registry.hpp"
#include "scan/scan_io.hpp"
#include "stages/nn/model_option.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace nt {

// After nn.decode_panels: each panel moves towards where the points of its
// class put it (nn/point_placement.hpp), with the model's point segmenter.
// The cloud and the pattern are both in the networks' frame there.
class PlaceByPoints : public Stage {
  ModelOption model_;
  double weight_ = 0.5;

  void declare(Params& p) override {
    model_.declare(p);
    p.add("weight", &weight_, 0.5,
          "How far each panel moves from the network's translation towards where its class's points put it "
          "(0: the network's alone, and no segmenter needed; 1: the points' alone)")
        .range(0, 1);
  }
  void prepare() override {
    const LoadedModels& m = model_.get();
    if (weight_ > 0 && !m.segmenter)
      throw StageError((model_.folder / "segmentation").string() +
                       ": missing; nn.place_by_points needs the model's point segmenter (make it with "
                       "`neuraltailor segment " +
                       model_.folder.string() + " --input DATASET`)");
  }
  Needs needs() const override { return Data::Cloud | Data::Panels; }
  Data provides() const override { return Data::Panels; }

  void run(Packet& packet) const override {
    if (weight_ == 0) return;
    std::vector<Packet*> one{&packet};
    place(one);
  }

  // Clouds of the same size go through the networks as one batch; everything
  // is computed before any pattern changes.
  void run(std::vector<Packet>& batch) const override {
    if (weight_ == 0) return;
    const auto groups = by_cloud_size(batch);
    if (groups.empty()) return Stage::run(batch);  // one by one: the packets without a cloud fail alone
    for (const auto& [size, group] : groups) place(group);
  }

  void place(const std::vector<Packet*>& group) const {
    const LoadedModels& m = model_.get();
    std::vector<Eigen::MatrixX3d> points;
    std::vector<torch::Tensor> clouds;
    for (const Packet* p : group) {
      if (!p->cloud || p->cloud->empty()) throw StageError("no points to place the panels by");
      Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor> pts = cloud_points(*p->cloud);
      points.push_back(pts.cast<double>());
      clouds.push_back(torch::from_blob(pts.data(), {pts.rows(), 3}, torch::kFloat32).clone());
    }
    torch::NoGradGuard no_grad;
    const torch::Tensor probabilities = without_torch_trace([&] {
      const torch::Tensor x = m.shape_info.stats.standardize_points(torch::stack(clouds)).to(torch::kFloat32);
      return nn::point_class_probabilities(m.shape, m.segmenter, x).to(torch::kFloat64).contiguous();
    });
    using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    for (size_t i = 0; i < group.size(); ++i) {
      const torch::Tensor p = probabilities[int64_t(i)].contiguous();
      const nn::PointCentroids c =
          nn::point_centroids(points[i], Eigen::Map<const Rows>(p.data_ptr<double>(), p.size(0), p.size(1)));
      nn::place_by_points(*group[i]->pattern, m.shape_info.classes, c, m.segmenter_info.offsets, weight_);
    }
  }
};

NT_REGISTER_STAGE(PlaceByPoints, "nn.place_by_points",
                  "Panels moved towards where the points of their class are (the model's point segmenter)");

}  // namespace nt
