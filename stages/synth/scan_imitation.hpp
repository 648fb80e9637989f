#pragma once
// Scan imitation of a packet mesh (shared by noise.scan_imitation and synth.write_sample).

#include "pipeline/packet.hpp"
#include "synth/scan_imitation.hpp"

namespace nt {

// The faces of `mesh` a scanner around it would see, with labels carried over.
inline Mesh imitate_scan(const Mesh& mesh, const TriangleMesh& body, const synth::ScanImitationOptions& options) {
  std::vector<int> kept_vertices;
  Mesh out;
  static_cast<TriangleMesh&>(out) = synth::keep_faces(mesh, synth::visible_faces(mesh, body, options), &kept_vertices);
  out.label_names = mesh.label_names;
  if (!mesh.labels.empty())
    for (int v : kept_vertices) out.labels.push_back(mesh.labels[size_t(v)]);
  return out;
}

}  // namespace nt
