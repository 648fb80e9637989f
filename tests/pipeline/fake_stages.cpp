// SPDX-License-Identifier: BSD-3-Clause
// Stages that exist only in the tests: they exercise the framework without PCL.
#include "fake_stages.hpp"

#include "garment/atomic_file.hpp"
#include "pipeline/registry.hpp"

#include <csignal>
#include <fstream>
#include <new>
#include <sstream>

namespace nt::test {

std::atomic<int> text_runs{0};

class ReadText : public Stage {
  std::string output_;
  void declare(Params& p) override { p.add("output", &output_, "copy.txt", "file written per input"); }
  Data provides() const override { return Data::Mesh; }
  void run(Packet& packet) const override {
    ++text_runs;
    std::ifstream in(packet.source);
    std::stringstream text;
    text << in.rdbuf();
    // A first file, then the failure: the staging folder must vanish with it.
    write_file_atomic(packet.output_dir / "first.txt", "written before the failure\n");
    if (text.str().find("bad") != std::string::npos) throw StageError(packet.source.string() + ": marked bad");
    if (text.str().find("interrupt") != std::string::npos) std::raise(SIGINT);  // as Ctrl-C during this input
    if (text.str().find("huge") != std::string::npos) throw std::bad_alloc();
    if (text.str().find("poison") != std::string::npos) packet.metadata["poison"] = "1";
    write_file_atomic(packet.output_dir / output_, text.str());
    packet.mesh = Mesh{};
  }
};
NT_REGISTER_STAGE(ReadText, "test.read_text",
                  "Copy the input text to the output (fails on 'bad' and 'huge', raises SIGINT on 'interrupt')")

std::atomic<int> largest_batch{0};

// Sees batches whole: records their size, and marks each packet with its batch size.
class BatchSizes : public Stage {
  Needs needs() const override { return Data::Mesh; }
  void run(Packet& packet) const override { packet.metadata["batch"] = "1"; }
  void run(std::vector<Packet>& batch) const override {
    for (int seen = largest_batch;
         int(batch.size()) > seen && !largest_batch.compare_exchange_weak(seen, int(batch.size()));) {
    }
    for (auto& p : batch) p.metadata["batch"] = std::to_string(batch.size());
  }
};
NT_REGISTER_STAGE(BatchSizes, "test.batch_sizes", "Record the size of the batches it is given")

// Like a network that cannot stack its batch: one poisoned packet makes the
// batched call throw for every packet; alone, only the poisoned one fails.
class BatchFailsWhole : public Stage {
  Needs needs() const override { return Data::Mesh; }
  void run(Packet& packet) const override {
    if (packet.metadata.count("poison")) throw StageError("cannot take this packet");
    packet.metadata["whole"] = "alone";
  }
  void run(std::vector<Packet>& batch) const override {
    for (const auto& p : batch)
      if (p.metadata.count("poison")) throw StageError("the batch cannot be stacked");
    for (auto& p : batch) p.metadata["whole"] = "batched";
  }
};
NT_REGISTER_STAGE(BatchFailsWhole, "test.batch_fails_whole", "Fail a whole batch for one poisoned packet")

class Model : public Stage {
  std::filesystem::path model_;
  double scale_ = 0.5;
  int count_ = 1;
  std::string mode_;
  std::vector<double> box_;
  bool flag_ = false;
  std::vector<std::string> tags_;
  void declare(Params& p) override {
    p.add("model", &model_, std::filesystem::path(), "model folder").must_exist().agree("model");
    p.add("scale", &scale_, 0.5, "a fraction").range(0, 1);
    p.add("count", &count_, 1, "how many").min(1);
    p.add_choice("mode", &mode_, "fast", {"fast", "exact"}, "how");
    p.add("box", &box_, {0, 0, 0}, "a corner").length(3);
    p.add("flag", &flag_, false, "a switch");
    p.add("tags", &tags_, {}, "labels");
  }
  Needs needs() const override { return Data::Geometry; }
  Data provides() const override { return Data::Codes; }
  void run(Packet&) const override {}
};
NT_REGISTER_STAGE(Model, "test.model", "Options of every kind")

class NeedsPanels : public Stage {
  Needs needs() const override { return Data::Panels; }
  void run(Packet&) const override {}
};
NT_REGISTER_STAGE(NeedsPanels, "test.needs_panels", "Needs predicted panels")

}  // namespace nt::test
