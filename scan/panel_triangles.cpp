// SPDX-License-Identifier: BSD-3-Clause
#include "scan/panel_triangles.hpp"

#include "garment/geometry.hpp"

#include <pcl/PolygonMesh.h>
#include <pcl/conversions.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/surface/ear_clipping.h>

#include <cstdint>
#include <memory>

namespace nt {

PanelPolygon triangulate_panel(const Panel& panel) {
  PanelPolygon out;
  for (int e = 0; e < int(panel.edges.size()); ++e) {
    const auto samples = sample_edge(panel, e, panel.edges[size_t(e)].curved ? 9 : 2);
    out.outline.insert(out.outline.end(), samples.begin(), samples.end() - 1);
  }
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (const auto& p : out.outline) cloud.push_back(pcl::PointXYZ(float(p.x()), float(p.y()), 0.f));
  auto mesh = std::make_shared<pcl::PolygonMesh>();
  pcl::toPCLPointCloud2(cloud, mesh->cloud);
  pcl::Vertices loop;
  for (std::uint32_t i = 0; i < out.outline.size(); ++i) loop.vertices.push_back(i);
  mesh->polygons.push_back(loop);
  pcl::EarClipping clipper;
  clipper.setInputMesh(mesh);
  pcl::PolygonMesh triangles;
  clipper.process(triangles);
  for (const auto& t : triangles.polygons)
    if (t.vertices.size() == 3) out.triangles.push_back({int(t.vertices[0]), int(t.vertices[1]), int(t.vertices[2])});
  return out;
}

}  // namespace nt
