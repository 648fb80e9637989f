// SPDX-License-Identifier: BSD-3-Clause
// A shared object that registers a stage but lacks the plugin ABI symbols, as a
// library built without neuraltailor_add_stage_plugin would.
#include "pipeline/registry.hpp"

class Nothing : public nt::Stage {
  void run(nt::Packet&) const override {}
};
NT_REGISTER_STAGE(Nothing, "test.no_abi", "Does nothing")
