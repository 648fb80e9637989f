// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The symbols by which the loader recognises a neuraltailor plugin and checks
// that it was built against a compatible core. neuraltailor_add_stage_plugin()
// compiles NT_DEFINE_PLUGIN_ABI() into every plugin; authors need not write it.

#include "pipeline/stage.hpp"

#define NT_PLUGIN_ABI_SYMBOL "neuraltailor_plugin_abi"
#define NT_PLUGIN_CORE_VERSION_SYMBOL "neuraltailor_plugin_core_version"

#define NT_DEFINE_PLUGIN_ABI(core_version)                                                                   \
  extern "C" __attribute__((visibility("default"))) int neuraltailor_plugin_abi() { return NT_ABI_VERSION; } \
  extern "C" __attribute__((visibility("default"))) const char* neuraltailor_plugin_core_version() {         \
    return core_version;                                                                                     \
  }
