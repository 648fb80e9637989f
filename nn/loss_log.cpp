// SPDX-License-Identifier: BSD-3-Clause
#include "nn/loss_log.hpp"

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
  const double W = 640, H = 400, left = 70, right = 20, top = 40, bottom = 50;
  double lo = 1e300, hi = -1e300;
  int last = 1;
  for (const auto& r : records) {
    for (double v : {r.train_total, r.validation_total})
      if (v > 0 && std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    last = std::max(last, r.epoch + 1);
  }
  if (!(lo < hi)) {
    lo = lo > 0 && lo < 1e300 ? lo / 2 : 1e-3;
    hi = lo * 10;
  }
  const double l0 = std::floor(std::log10(lo)), l1 = std::ceil(std::log10(hi));
  auto x = [&](double epoch) { return left + (W - left - right) * epoch / double(last); };
  auto y = [&](double v) { return top + (H - top - bottom) * (l1 - std::log10(v)) / std::max(1e-9, l1 - l0); };
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    << "<text x=\"" << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << title
    << ": loss per epoch</text>\n";
  for (double l = l0; l <= l1 + 1e-9; l += 1) {
    s << "<line x1=\"" << left << "\" x2=\"" << W - right << "\" y1=\"" << y(std::pow(10, l)) << "\" y2=\""
      << y(std::pow(10, l)) << "\" stroke=\"#ddd\"/><text x=\"" << left - 6 << "\" y=\"" << y(std::pow(10, l)) + 4
      << "\" text-anchor=\"end\">1e" << int(l) << "</text>\n";
  }
  s << "<line x1=\"" << left << "\" y1=\"" << H - bottom << "\" x2=\"" << W - right << "\" y2=\"" << H - bottom
    << "\" stroke=\"black\"/>\n"
    << "<text x=\"" << (left + W - right) / 2 << "\" y=\"" << H - 15 << "\" text-anchor=\"middle\">epoch (of " << last
    << ")</text>\n";
  auto line = [&](double EpochRecord::*field, const char* colour, const char* label, double ly) {
    s << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.5\" points=\"";
    for (const auto& r : records)
      if (r.*field > 0 && std::isfinite(r.*field)) s << x(r.epoch + 0.5) << "," << y(r.*field) << " ";
    s << "\"/>\n<text x=\"" << W - right - 110 << "\" y=\"" << ly << "\" fill=\"" << colour << "\">" << label
      << "</text>\n";
  };
  line(&EpochRecord::train_total, "#1f77b4", "train", top + 15);
  line(&EpochRecord::validation_total, "#ff7f0e", "validation", top + 32);
  s << "</svg>\n";
  return s.str();
}

}  // namespace nt::nn
