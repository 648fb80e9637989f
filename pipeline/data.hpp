// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What a stage needs from the packet and what it adds to it. The pipeline checks
// the chain with these before any data moves.

#include <string>

namespace nt {

enum class Data : unsigned {
  None = 0,
  Geometry = 1u << 0,  // a mesh or a point cloud, whichever the input holds
  Mesh = 1u << 1,
  Cloud = 1u << 2,
  Truth = 1u << 3,      // ground-truth pattern (present only for samples that have one)
  Codes = 1u << 4,      // per-panel latent codes
  Attention = 1u << 5,  // per-point attention weights
  Panels = 1u << 6,     // predicted panels with placement
  Stitches = 1u << 7,   // predicted stitches
  Metrics = 1u << 8,
  Alignment = 1u << 9,  // the motion into the networks' frame (Packet::to_training)
  Design = 1u << 10,    // a garment type and seed to sample (Packet::design; `neuraltailor synth` gives it)
};

constexpr Data operator|(Data a, Data b) { return Data(unsigned(a) | unsigned(b)); }
constexpr Data operator&(Data a, Data b) { return Data(unsigned(a) & unsigned(b)); }
constexpr bool any(Data d) { return unsigned(d) != 0; }

// Names of the set flags, e.g. "cloud, truth".
std::string describe(Data d);

// `all`: every one of these must be available; `any_of`: at least one of these.
struct Needs {
  Data all = Data::None;
  Data any_of = Data::None;
  Needs() = default;
  Needs(Data all_of) : all(all_of) {}
  static Needs one_of(Data alternatives) {
    Needs n;
    n.any_of = alternatives;
    return n;
  }
};

}  // namespace nt
