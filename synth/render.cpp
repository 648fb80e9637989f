// SPDX-License-Identifier: BSD-3-Clause
#include "synth/render.hpp"

#include <png.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <unistd.h>

namespace nt::synth {
namespace {

// World to camera: x right, y up, z towards the viewer.
Eigen::Matrix3f camera(View view) {
  Eigen::Matrix3f r = Eigen::Matrix3f::Identity();
  switch (view) {
    case View::Front:
      break;  // the body faces +Z, towards the viewer
    case View::Back:
      r = Eigen::AngleAxisf(float(M_PI), Eigen::Vector3f::UnitY()).toRotationMatrix();
      break;
    case View::Left:
      r = Eigen::AngleAxisf(float(-M_PI / 2), Eigen::Vector3f::UnitY()).toRotationMatrix();
      break;
    case View::Right:
      r = Eigen::AngleAxisf(float(M_PI / 2), Eigen::Vector3f::UnitY()).toRotationMatrix();
      break;
  }
  return r;
}

}  // namespace

Eigen::Vector3f label_colour(int index) {
  static const float palette[][3] = {{0.12f, 0.47f, 0.71f}, {1.0f, 0.50f, 0.05f},  {0.17f, 0.63f, 0.17f},
                                     {0.84f, 0.15f, 0.16f}, {0.58f, 0.40f, 0.74f}, {0.55f, 0.34f, 0.29f},
                                     {0.89f, 0.47f, 0.76f}, {0.50f, 0.50f, 0.50f}, {0.74f, 0.74f, 0.13f},
                                     {0.09f, 0.75f, 0.81f}};
  const auto& c = palette[size_t(std::abs(index)) % 10];
  const float shade = 1.0f - 0.25f * float((std::abs(index) / 10) % 3);
  return Eigen::Vector3f(c[0], c[1], c[2]) * shade;
}

Image render(const std::vector<ColouredMesh>& meshes, View view, int width, int height) {
  const Eigen::Matrix3f cam = camera(view);
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
  for (const auto& m : meshes)
    for (Eigen::Index i = 0; i < m.mesh->vertices.rows(); ++i) {
      const Eigen::Vector3f p = cam * m.mesh->vertices.row(i).transpose();
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  Image image(width, height, 255);
  if (!(lo.x() <= hi.x())) return image;
  const float margin = 0.05f;
  const float scale = std::min(width * (1 - 2 * margin) / std::max(hi.x() - lo.x(), 1e-3f),
                               height * (1 - 2 * margin) / std::max(hi.y() - lo.y(), 1e-3f));
  const Eigen::Vector2f centre(0.5f * (lo.x() + hi.x()), 0.5f * (lo.y() + hi.y()));
  auto to_pixel = [&](const Eigen::Vector3f& p) {
    return Eigen::Vector3f(width / 2.f + (p.x() - centre.x()) * scale, height / 2.f - (p.y() - centre.y()) * scale,
                           p.z());
  };
  std::vector<float> depth(size_t(width) * size_t(height), -std::numeric_limits<float>::max());
  const Eigen::Vector3f light = Eigen::Vector3f(0.3f, 0.5f, 1.0f).normalized();

  for (const auto& m : meshes) {
    const TriangleMesh& mesh = *m.mesh;
    for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
      Eigen::Vector3f w[3], s[3], col[3];
      for (int k = 0; k < 3; ++k) {
        const int v = mesh.faces(f, k);
        w[k] = cam * mesh.vertices.row(v).transpose();
        s[k] = to_pixel(w[k]);
        col[k] = m.vertex_colours.empty() ? m.colour : m.vertex_colours[size_t(v)];
      }
      Eigen::Vector3f n = (w[1] - w[0]).cross(w[2] - w[0]);
      if (n.squaredNorm() < 1e-20f) continue;
      n.normalize();
      const float shade = 0.25f + 0.75f * std::abs(n.dot(light));  // cloth is seen from both sides
      const int x0 = std::max(0, int(std::floor(std::min({s[0].x(), s[1].x(), s[2].x()}))));
      const int x1 = std::min(width - 1, int(std::ceil(std::max({s[0].x(), s[1].x(), s[2].x()}))));
      const int y0 = std::max(0, int(std::floor(std::min({s[0].y(), s[1].y(), s[2].y()}))));
      const int y1 = std::min(height - 1, int(std::ceil(std::max({s[0].y(), s[1].y(), s[2].y()}))));
      const float area = (s[1].x() - s[0].x()) * (s[2].y() - s[0].y()) - (s[2].x() - s[0].x()) * (s[1].y() - s[0].y());
      if (std::abs(area) < 1e-12f) continue;
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const float px = x + 0.5f, py = y + 0.5f;
          const float b0 = ((s[1].x() - px) * (s[2].y() - py) - (s[2].x() - px) * (s[1].y() - py)) / area;
          const float b1 = ((s[2].x() - px) * (s[0].y() - py) - (s[0].x() - px) * (s[2].y() - py)) / area;
          const float b2 = 1 - b0 - b1;
          if (b0 < 0 || b1 < 0 || b2 < 0) continue;
          const float z = b0 * s[0].z() + b1 * s[1].z() + b2 * s[2].z();
          float& d = depth[size_t(y) * size_t(width) + size_t(x)];
          if (z <= d) continue;
          d = z;
          const Eigen::Vector3f c = (b0 * col[0] + b1 * col[1] + b2 * col[2]) * shade;
          std::uint8_t* px_rgb = &image.rgb[(size_t(y) * size_t(width) + size_t(x)) * 3];
          for (int k = 0; k < 3; ++k) px_rgb[k] = std::uint8_t(std::clamp(c[k], 0.f, 1.f) * 255.f + 0.5f);
        }
    }
  }
  return image;
}

Image tile(const std::vector<Image>& images, int columns, int gap) {
  if (images.empty()) return Image();
  int cell_w = 0, cell_h = 0;
  for (const auto& im : images) {
    cell_w = std::max(cell_w, im.width);
    cell_h = std::max(cell_h, im.height);
  }
  const int rows = int((images.size() + size_t(columns) - 1) / size_t(columns));
  Image out(columns * cell_w + (columns + 1) * gap, rows * cell_h + (rows + 1) * gap, 255);
  for (size_t i = 0; i < images.size(); ++i) {
    const int ox = gap + int(i % size_t(columns)) * (cell_w + gap),
              oy = gap + int(i / size_t(columns)) * (cell_h + gap);
    const Image& im = images[i];
    for (int y = 0; y < im.height; ++y)
      std::copy_n(&im.rgb[size_t(y) * size_t(im.width) * 3], size_t(im.width) * 3,
                  &out.rgb[(size_t(oy + y) * size_t(out.width) + size_t(ox)) * 3]);
  }
  return out;
}

void write_png(const Image& image, const std::filesystem::path& file) {
  const auto temp = file.parent_path() / ("." + file.filename().string() + ".tmp" + std::to_string(getpid()));
  FILE* fp = std::fopen(temp.c_str(), "wb");
  if (!fp) throw std::runtime_error("cannot write " + file.string());
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(fp);
    std::filesystem::remove(temp);
    throw std::runtime_error("cannot encode " + file.string() + " as PNG");
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, const_cast<png_bytep>(&image.rgb[size_t(y) * size_t(image.width) * 3]));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(fp) != 0) {
    std::filesystem::remove(temp);
    throw std::runtime_error("cannot write " + file.string());
  }
  std::filesystem::rename(temp, file);
}

}  // namespace nt::synth
