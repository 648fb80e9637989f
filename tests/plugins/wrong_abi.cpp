// SPDX-License-Identifier: BSD-3-Clause
// A plugin that claims to be built for another ABI version.
#include "pipeline/registry.hpp"

class Nothing : public nt::Stage {
  void run(nt::Packet&) const override {}
};
NT_REGISTER_STAGE(Nothing, "test.wrong_abi", "Does nothing")

extern "C" __attribute__((visibility("default"))) int neuraltailor_plugin_abi() { return NT_ABI_VERSION + 41; }
extern "C" __attribute__((visibility("default"))) const char* neuraltailor_plugin_core_version() { return "9.9.9"; }
