#include "nn/evaluate.hpp"
#include "pipeline/registry.hpp"
#include "stages/io/scan_io.hpp"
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

  void run(Packet& packet) override {
    const LoadedModels& m = model_.get();
    const int trained = nn::training_points(m.shape_info);
    const double ratio = double(packet.cloud->size()) / double(trained);
    if (ratio > 1.5 || ratio < 1 / 1.5)
      packet.warnings.push_back("the cloud has " + std::to_string(packet.cloud->size()) + " points but the model was trained on " +
                                std::to_string(trained) + " (set pcl.resample points to match)");
    Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor> pts = cloud_points(*packet.cloud);
    const torch::Tensor points = torch::from_blob(pts.data(), {1, pts.rows(), 3}, torch::kFloat32);
    torch::NoGradGuard no_grad;
    auto [codes, attention] = const_cast<nn::ShapeModel&>(m.shape).encode(m.shape_info.stats.standardize_points(points).to(torch::kFloat32));
    const torch::Tensor c = codes[0].contiguous().to(torch::kFloat32);
    packet.codes = Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
        c.data_ptr<float>(), c.size(0), c.size(1));
    if (attention.defined()) {
      const torch::Tensor a = attention[0].contiguous().to(torch::kFloat32);
      packet.attention = Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          a.data_ptr<float>(), a.size(0), a.size(1));
    }
  }
};

NT_REGISTER_STAGE(Encode, "nn.encode", "Point cloud -> one latent code per panel class, and per-point attention");

}  // namespace nt
