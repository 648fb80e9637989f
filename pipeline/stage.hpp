// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A pipeline stage. One file per stage: options in declare(), the work in run().
// run() may be called from several threads at once on different packets, so it
// is const: it cannot change the stage's members; prepare() is the place for
// one-off work.
//
//   class GaussianNoise : public nt::Stage {
//     double sigma_cm_ = 0;
//     void declare(nt::Params& p) override { p.add("sigma", &sigma_cm_, 0.5, "cm").min(0); }
//     nt::Needs needs() const override { return nt::Data::Cloud; }
//     void run(nt::Packet& packet) const override;
//   };
//   NT_REGISTER_STAGE(GaussianNoise, "noise.gaussian", "Add Gaussian noise to point positions");

#include "pipeline/data.hpp"
#include "pipeline/packet.hpp"
#include "pipeline/params.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

#define NT_ABI_VERSION 4

namespace nt {

class Stage {
 public:
  virtual ~Stage() = default;
  virtual void declare(Params& params) { (void)params; }
  // Called once after the options are set: check what crosses options, load models.
  virtual void prepare() {}
  virtual Needs needs() const { return {}; }
  virtual Data provides() const { return Data::None; }
  virtual void run(Packet& packet) const = 0;
  // Several packets at once (the runner's --batch). The default runs them one by
  // one. An override either finishes every packet, or throws BatchError saying
  // which failed (the others finished), or throws anything else having changed
  // no packet: the pipeline then runs each of them alone, so that only the
  // packet at fault fails.
  virtual void run(std::vector<Packet>& batch) const;

  const std::string& name() const { return name_; }  // the registered name

 private:
  friend class Registry;
  std::string name_;
};

// An error a stage throws when its options do not fit together (prepare) or when
// a packet cannot be processed (run). The framework adds the stage and input.
class StageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Thrown by Stage::run(batch) when some packets of the batch failed: `errors`
// holds one message per packet, empty for those that finished.
class BatchError : public std::runtime_error {
 public:
  explicit BatchError(std::vector<std::string> errors)
      : std::runtime_error("some packets of the batch failed"), errors(std::move(errors)) {}
  std::vector<std::string> errors;
};

// What an exception says, in words for a user (std::bad_alloc's own text is
// "std::bad_alloc"): what the framework reports for a stage's failure.
std::string error_text(const std::exception& e);

using StageFactory = std::function<std::unique_ptr<Stage>()>;

struct StageRegistration {
  StageRegistration(const char* name, const char* description, StageFactory factory);
};

}  // namespace nt

#define NT_REGISTER_STAGE(Class, Name, Description)                                   \
  namespace {                                                                         \
  const ::nt::StageRegistration nt_stage_registration_##Class(Name, Description, [] { \
    return std::unique_ptr<::nt::Stage>(new Class());                                 \
  });                                                                                 \
  }
