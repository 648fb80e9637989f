// SPDX-License-Identifier: BSD-3-Clause
#include "apps/render_command.hpp"

#include "garment/dataset.hpp"
#include "garment/atomic_file.hpp"
#include "garment/mesh_io.hpp"
#include "synth/body_model.hpp"
#include "synth/render.hpp"

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace nt {
namespace {

// The garment mesh of a sample folder (its _sim.obj), or the OBJ given.
fs::path garment_mesh(const fs::path& p) {
  if (fs::is_directory(p)) {
    const fs::path sim = p / (p.filename().string() + "_sim.obj");
    if (fs::exists(sim)) return sim;
    for (const auto& e : fs::directory_iterator(p))
      if (e.path().extension() == ".obj") return e.path();
    throw std::runtime_error(p.string() + ": no garment mesh (.obj) in this folder");
  }
  if (p.extension() != ".obj") throw std::runtime_error(p.string() + ": expected a sample folder or an .obj file");
  return p;
}

std::string base64(const std::string& bytes) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned n = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8 | (unsigned char)bytes[i + 2];
    out += {t[n >> 18], t[(n >> 12) & 63], t[(n >> 6) & 63], t[n & 63]};
  }
  if (i + 1 == bytes.size()) {
    const unsigned n = (unsigned char)bytes[i] << 16;
    out += {t[n >> 18], t[(n >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    const unsigned n = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8;
    out += {t[n >> 18], t[(n >> 12) & 63], t[(n >> 6) & 63], '='};
  }
  return out;
}

}  // namespace

int render_command(const std::vector<std::string>& samples, const std::string& output, int size) {
  const synth::BodyModel& body = synth::body_model();
  fs::create_directories(output);
  std::vector<synth::Image> sheet;
  std::vector<std::string> names;
  const int w = size, h = size * 3 / 2;
  for (const auto& s : samples) {
    const fs::path mesh_file = garment_mesh(s);
    const TriangleMesh garment = read_obj(mesh_file);
    synth::ColouredMesh g{&garment, {0.2f, 0.45f, 0.8f}, {}};
    const fs::path labels = mesh_file.parent_path() / (mesh_file.stem().string() + "_segmentation.txt");
    if (fs::exists(labels)) {
      const auto names_per_vertex = read_segmentation_labels(labels);
      if (Eigen::Index(names_per_vertex.size()) == garment.vertices.rows()) {
        std::map<std::string, int> index;
        for (const auto& n : names_per_vertex) {
          const int k = index.emplace(n, int(index.size())).first->second;
          g.vertex_colours.push_back(synth::label_colour(k));
        }
      }
    }
    const std::vector<synth::ColouredMesh> scene{{&body.mesh, {0.82f, 0.8f, 0.78f}, {}}, g};
    const synth::Image front = synth::render(scene, synth::View::Front, w, h);
    const synth::Image back = synth::render(scene, synth::View::Back, w, h);
    const std::string name = fs::is_directory(s) ? fs::path(s).filename().string() : mesh_file.stem().string();
    synth::write_png(front, fs::path(output) / (name + "_front.png"));
    synth::write_png(back, fs::path(output) / (name + "_back.png"));
    sheet.push_back(synth::tile({front, back}, 2, 0));
    names.push_back(name);
    std::fprintf(stderr, "rendered %s\n", name.c_str());
  }
  if (sheet.empty()) return 0;
  // The contact sheet: pictures with their names, as SVG (PNG inside) for any viewer.
  const int columns = std::min<int>(int(sheet.size()), 4), cell_w = sheet[0].width, cell_h = sheet[0].height + 24;
  const int rows = int((sheet.size() + size_t(columns) - 1) / size_t(columns));
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\""
      << columns * cell_w << "\" height=\"" << rows * cell_h
      << "\" font-family=\"sans-serif\" font-size=\"16\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (size_t i = 0; i < sheet.size(); ++i) {
    const fs::path png = fs::path(output) / (".sheet_" + std::to_string(i) + ".png");
    synth::write_png(sheet[i], png);
    std::ifstream in(png, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), {});
    fs::remove(png);
    const int x = int(i % size_t(columns)) * cell_w, y = int(i / size_t(columns)) * cell_h;
    svg << "<text x=\"" << x + cell_w / 2 << "\" y=\"" << y + 18 << "\" text-anchor=\"middle\">" << names[i]
        << "</text>\n"
        << "<image x=\"" << x << "\" y=\"" << y + 24 << "\" width=\"" << cell_w << "\" height=\"" << cell_h - 24
        << "\" xlink:href=\"data:image/png;base64," << base64(bytes) << "\"/>\n";
  }
  svg << "</svg>\n";
  write_file_atomic(fs::path(output) / "contact_sheet.svg", svg.str());
  synth::write_png(synth::tile(sheet, columns), fs::path(output) / "contact_sheet.png");
  std::fprintf(stderr, "%zu samples; contact sheet: %s/contact_sheet.png (labelled: contact_sheet.svg)\n", sheet.size(),
               output.c_str());
  return 0;
}

}  // namespace nt
