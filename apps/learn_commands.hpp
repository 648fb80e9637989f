#pragma once
#include <string>
#include <vector>

namespace nt {

// `neuraltailor train CONFIG --output MODEL_DIR`: the shape model, then the stitch model.
int train_command(const std::string& config, const std::string& output, const std::vector<std::string>& overrides);

// `neuraltailor eval MODEL_DIR --input DATASET [--output DIR]`: the paper's tables.
int eval_command(const std::string& model_dir, const std::string& dataset, const std::string& output,
                 const std::string& input_kind, int threads);

}  // namespace nt
