// SPDX-License-Identifier: BSD-3-Clause
#include "synth/scan_imitation.hpp"

#include <embree3/rtcore.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

namespace nt::synth {
namespace {

struct EmbreeScene {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  EmbreeScene() {
    device = rtcNewDevice("threads=1");
    if (!device) throw std::runtime_error("Embree: cannot create a device");
    scene = rtcNewScene(device);
  }
  ~EmbreeScene() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  void add(const TriangleMesh& mesh) {
    if (mesh.faces.rows() == 0) return;
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), size_t(mesh.vertices.rows())));
    auto* f = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                             3 * sizeof(unsigned), size_t(mesh.faces.rows())));
    for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i)
      for (int k = 0; k < 3; ++k) v[3 * i + k] = mesh.vertices(i, k);
    for (Eigen::Index i = 0; i < mesh.faces.rows(); ++i)
      for (int k = 0; k < 3; ++k) {
        const int idx = mesh.faces(i, k);
        if (idx < 0 || idx >= mesh.vertices.rows())
          throw std::invalid_argument("scan imitation: face " + std::to_string(i) + " references vertex " +
                                      std::to_string(idx) + " of " + std::to_string(mesh.vertices.rows()));
        f[3 * i + k] = unsigned(idx);
      }
    rtcCommitGeometry(geom);
    rtcAttachGeometry(scene, geom);
    rtcReleaseGeometry(geom);
  }
};

// Distance along the ray to where it leaves the box, and whether it leaves
// through the open bottom (which no camera covers).
float exit_distance(const Eigen::Vector3f& o, const Eigen::Vector3f& d, const Eigen::Vector3f& lo,
                    const Eigen::Vector3f& hi, bool& through_bottom) {
  float t_exit = std::numeric_limits<float>::infinity();
  int axis = -1;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12f) continue;
    const float t = ((d[k] > 0 ? hi[k] : lo[k]) - o[k]) / d[k];
    if (t < t_exit) {
      t_exit = t;
      axis = k;
    }
  }
  through_bottom = axis == 1 && d[1] < 0;
  return t_exit;
}

}  // namespace

std::vector<bool> visible_faces(const TriangleMesh& garment, const TriangleMesh& body,
                                const ScanImitationOptions& options) {
  if (garment.faces.rows() == 0) return {};
  Eigen::Vector3f lo = garment.vertices.colwise().minCoeff().transpose();
  Eigen::Vector3f hi = garment.vertices.colwise().maxCoeff().transpose();
  if (body.vertices.rows() > 0) {
    lo = lo.cwiseMin(body.vertices.colwise().minCoeff().transpose());
    hi = hi.cwiseMax(body.vertices.colwise().maxCoeff().transpose());
  }
  const Eigen::Vector3f centre = 0.5f * (lo + hi), extent = hi - lo;
  const float half_width = 0.5f * options.box_width_factor * std::max(extent.x(), extent.z());
  const float half_height = 0.5f * options.box_height_factor * extent.y();
  const Eigen::Vector3f box_lo = centre - Eigen::Vector3f(half_width, half_height, half_width);
  const Eigen::Vector3f box_hi = centre + Eigen::Vector3f(half_width, half_height, half_width);

  EmbreeScene embree;
  embree.add(garment);
  embree.add(body);
  rtcCommitScene(embree.scene);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);

  std::mt19937_64 rng(options.seed);
  std::normal_distribution<float> gauss(0.f, 1.f);
  const float scale = std::max(extent.maxCoeff(), 1.f);
  std::vector<bool> keep(size_t(garment.faces.rows()));
  for (Eigen::Index f = 0; f < garment.faces.rows(); ++f) {
    const Eigen::Vector3f c = (garment.vertices.row(garment.faces(f, 0)) + garment.vertices.row(garment.faces(f, 1)) +
                               garment.vertices.row(garment.faces(f, 2)))
                                  .transpose() /
                              3.f;
    int visible = 0;
    for (int r = 0; r < options.rays && visible < options.min_visible; ++r) {
      Eigen::Vector3f d(gauss(rng), gauss(rng), gauss(rng));  // uniform on the sphere once normalised
      if (d.squaredNorm() < 1e-12f) continue;
      d.normalize();
      bool bottom = false;
      const float t_exit = exit_distance(c, d, box_lo, box_hi, bottom);
      if (bottom) continue;
      RTCRay ray{};
      ray.org_x = c.x();
      ray.org_y = c.y();
      ray.org_z = c.z();
      ray.dir_x = d.x();
      ray.dir_y = d.y();
      ray.dir_z = d.z();
      ray.tnear = 1e-4f * scale;  // step off the face the ray starts on
      ray.tfar = t_exit;
      ray.mask = 0xFFFFFFFFu;
      ray.flags = 0;
      rtcOccluded1(embree.scene, &context, &ray);
      if (ray.tfar >= 0) ++visible;  // Embree sets tfar to -inf when something was hit
    }
    keep[size_t(f)] = visible >= options.min_visible;
  }
  return keep;
}

TriangleMesh keep_faces(const TriangleMesh& mesh, const std::vector<bool>& keep, std::vector<int>* vertex_map) {
  if (keep.size() != size_t(mesh.faces.rows()))
    throw std::invalid_argument("keep_faces: " + std::to_string(keep.size()) + " flags for " +
                                std::to_string(mesh.faces.rows()) + " faces");
  std::vector<int> new_index(size_t(mesh.vertices.rows()), -1), old_index;
  std::vector<Eigen::Vector3i> faces;
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
    if (!keep[size_t(f)]) continue;
    Eigen::Vector3i face;
    for (int k = 0; k < 3; ++k) {
      int& n = new_index[size_t(mesh.faces(f, k))];
      if (n < 0) {
        n = int(old_index.size());
        old_index.push_back(mesh.faces(f, k));
      }
      face[k] = n;
    }
    faces.push_back(face);
  }
  TriangleMesh out;
  out.vertices.resize(Eigen::Index(old_index.size()), 3);
  for (size_t i = 0; i < old_index.size(); ++i) out.vertices.row(Eigen::Index(i)) = mesh.vertices.row(old_index[i]);
  out.faces.resize(Eigen::Index(faces.size()), 3);
  for (size_t i = 0; i < faces.size(); ++i) out.faces.row(Eigen::Index(i)) = faces[i].transpose();
  if (vertex_map) *vertex_map = std::move(old_index);
  return out;
}

Mesh imitate_scan(const Mesh& mesh, const TriangleMesh& body, const ScanImitationOptions& options) {
  std::vector<int> kept_vertices;
  Mesh out;
  static_cast<TriangleMesh&>(out) = keep_faces(mesh, visible_faces(mesh, body, options), &kept_vertices);
  out.label_names = mesh.label_names;
  if (!mesh.labels.empty())
    for (int v : kept_vertices) out.labels.push_back(mesh.labels[size_t(v)]);
  return out;
}

}  // namespace nt::synth
