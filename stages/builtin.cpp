// SPDX-License-Identifier: BSD-3-Clause
#include "stages/builtin.hpp"
namespace nt {
void link_builtin_stages() {}
}  // namespace nt
