// SPDX-License-Identifier: BSD-3-Clause
#pragma once
namespace nt {
// Referencing this keeps the built-in stage library linked (its stages register
// themselves when it loads).
void link_builtin_stages();
}  // namespace nt
