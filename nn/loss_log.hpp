// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The training log: one CSV row per epoch, and the loss curves drawn as SVG.

#include <filesystem>
#include <string>
#include <vector>

namespace nt::nn {

struct EpochRecord {
  int epoch = 0;
  double lr = 0;
  double train_total = 0, train_edge = 0, train_loop = 0, train_placement = 0, train_extra = 0;
  double validation_total = 0;
  double seconds = 0;  // wall time of the epoch
};

class LossLog {
 public:
  explicit LossLog(std::filesystem::path folder) : folder_(std::move(folder)) {}
  // Reads log.csv back (on resume), keeping rows before `first_epoch`.
  void restore(int first_epoch);
  void add(const EpochRecord& record);  // rewrites log.csv and loss.svg, atomically
  const std::vector<EpochRecord>& records() const { return records_; }

 private:
  std::filesystem::path folder_;
  std::vector<EpochRecord> records_;
};

// An SVG chart of the train and validation totals per epoch (log scale).
std::string loss_svg(const std::vector<EpochRecord>& records, const std::string& title);

}  // namespace nt::nn
