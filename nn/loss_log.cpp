// SPDX-License-Identifier: BSD-3-Clause
#include "nn/loss_log.hpp"
#include "garment/chart.hpp"

#include "garment/atomic_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace nt::nn {

void LossLog::restore(int first_epoch) {
  records_.clear();
  std::ifstream in(folder_ / "log.csv");
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    EpochRecord r;
    if (std::sscanf(line.c_str(), "%d,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &r.epoch, &r.lr, &r.train_total, &r.train_edge,
                    &r.train_loop, &r.train_placement, &r.train_extra, &r.validation_total, &r.seconds) == 9 &&
        r.epoch < first_epoch)
      records_.push_back(r);
  }
}

void LossLog::add(const EpochRecord& record) {
  records_.push_back(record);
  std::string csv = "epoch,lr,train_total,train_edge,train_loop,train_placement,train_extra,validation_total,seconds\n";
  char row[320];
  for (const auto& r : records_) {
    std::snprintf(row, sizeof row, "%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.3f\n", r.epoch, r.lr, r.train_total,
                  r.train_edge, r.train_loop, r.train_placement, r.train_extra, r.validation_total, r.seconds);
    csv += row;
  }
  write_file_atomic(folder_ / "log.csv", csv);
  write_file_atomic(folder_ / "loss.svg", loss_svg(records_, folder_.filename().string()));
}

std::string loss_svg(const std::vector<EpochRecord>& records, const std::string& title) {
  Chart c;
  c.title = title + ": loss per epoch";
  c.log_y = true;
  c.series = {{"train", "#1f77b4", {}}, {"validation", "#ff7f0e", {}}};
  int last = 1;
  for (const auto& r : records) {
    c.series[0].points.push_back({r.epoch + 0.5, r.train_total});
    c.series[1].points.push_back({r.epoch + 0.5, r.validation_total});
    last = std::max(last, r.epoch + 1);
  }
  c.x_max = last;
  c.x_label = "epoch (of " + std::to_string(last) + ")";
  return charts_svg({c}, 640, 400);
}

}  // namespace nt::nn
