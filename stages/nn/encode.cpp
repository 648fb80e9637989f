// SPDX-License-Identifier: BSD-3-Clause
#include "nn/evaluate.hpp"
#include "pipeline/registry.hpp"
#include "scan/scan_io.hpp"
#include "stages/nn/model_option.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace nt {

class Encode : public Stage {
  ModelOption model_;
  void declare(Params& p) override { model_.declare(p); }
  void prepare() override { model_.get(); }
  Needs needs() const override { return Data::Cloud; }
  Data provides() const override { return Data::Codes | Data::Attention; }

  void run(Packet& packet) const override {
    std::vector<Packet*> one{&packet};
    encode(one);
  }

  // Clouds of the same size go through the network as one batch. Everything is
  // computed before any packet changes, so a failure leaves the batch as it was.
  void run(std::vector<Packet>& batch) const override {
    const auto groups = by_cloud_size(batch);
    if (groups.empty()) return Stage::run(batch);  // one by one: the packets without a cloud fail alone
    for (const auto& [size, group] : groups) encode(group);
  }

  void encode(const std::vector<Packet*>& group) const {
    const LoadedModels& m = model_.get();
    const int trained = nn::training_points(m.shape_info);
    std::vector<torch::Tensor> clouds;
    for (const Packet* p : group) {
      Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor> pts = cloud_points(*p->cloud);
      clouds.push_back(torch::from_blob(pts.data(), {pts.rows(), 3}, torch::kFloat32).clone());
    }
    torch::NoGradGuard no_grad;
    auto [codes, attention] = without_torch_trace([&] {
      const torch::Tensor points = m.shape_info.stats.standardize_points(torch::stack(clouds)).to(torch::kFloat32);
      return m.shape.encode(points);
    });
    using Rows = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    for (size_t i = 0; i < group.size(); ++i) {
      Packet& packet = *group[i];
      const double ratio = double(packet.cloud->size()) / double(trained);
      if (ratio > 1.5 || ratio < 1 / 1.5)
        packet.warnings.push_back({name(), "the cloud has " + std::to_string(packet.cloud->size()) +
                                               " points but the model was trained on " + std::to_string(trained) +
                                               " (set pcl.resample points to match)"});
      const torch::Tensor c = codes[int64_t(i)].contiguous().to(torch::kFloat32);
      packet.codes = Eigen::Map<const Rows>(c.data_ptr<float>(), c.size(0), c.size(1));
      if (attention.defined()) {
        const torch::Tensor a = attention[int64_t(i)].contiguous().to(torch::kFloat32);
        packet.attention = Eigen::Map<const Rows>(a.data_ptr<float>(), a.size(0), a.size(1));
      }
    }
  }
};

NT_REGISTER_STAGE(Encode, "nn.encode", "Point cloud -> one latent code per panel class, and per-point attention");

}  // namespace nt
