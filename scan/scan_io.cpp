// SPDX-License-Identifier: BSD-3-Clause
#include "scan/scan_io.hpp"
#include "garment/text.hpp"

#include "garment/file_status.hpp"

#include <pcl/PolygonMesh.h>
#include <pcl/common/io.h>
#include <pcl/conversions.h>
#include <pcl/console/print.h>
#include <pcl/io/ascii_io.h>
#include <pcl/io/obj_io.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <mutex>
#include <vector>
#include <set>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace nt {
namespace {

[[noreturn]] void fail(const fs::path& file, const std::string& why) {
  throw std::runtime_error(file.string() + ": " + why);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

void quiet_pcl() {
  // PCL prints its own complaints and carries on; we check its results and say what is wrong.
  static std::once_flag once;
  std::call_once(once, [] {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    vtkObject::GlobalWarningDisplayOff();  // VTK's STL reader, likewise
  });
}

// A PCL reader's result; what it throws (std::out_of_range from a line it
// cut wrong, say: found by fuzz/fuzz_scan) becomes a message naming the file.
template <class Read>
int pcl_read(const fs::path& file, Read read) {
  try {
    return read();
  } catch (const std::exception& e) {
    fail(file, std::string("PCL could not read the file (") + e.what() + ")");
  }
}

std::string shortened(std::string line) {
  if (line.size() > 60) line = line.substr(0, 57) + "...";
  return line;
}

bool is_number(const std::string& token) {
  char* end = nullptr;
  std::strtod(token.c_str(), &end);
  return end != token.c_str() && *end == '\0';
}

// What is wrong with a number of a text scan, or "" when nothing is. PCL keeps
// coordinates in 32-bit floats, and its readers turn a larger number into 0
// or NaN without a word.
std::string number_problem(const std::string& token) {
  if (!is_number(token)) return "\"" + shortened(token) + "\" is not a number";
  const double v = std::strtod(token.c_str(), nullptr);
  if (std::isnan(v) || std::abs(v) <= double(std::numeric_limits<float>::max())) return "";
  return "\"" + shortened(token) + "\" is beyond the range of the 32-bit numbers a scan is read into (3.4e38)";
}

// The columns of an ASCII cloud, from its first line; every line must hold
// that many numbers. PCL's reader would drop a shorter line without a word,
// and take a blank or comment line for a point.
size_t ascii_columns(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  size_t columns = 0, number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::string values = line;
    std::replace(values.begin(), values.end(), ',', ' ');
    const size_t first = values.find_first_not_of(" \t\r");
    if (first == std::string::npos || values[first] == '#')
      fail(file, "line " + std::to_string(number) + " is " + (first == std::string::npos ? "blank" : "a comment") +
                     ": an ASCII cloud holds one point per line and nothing else (remove it)");
    std::istringstream tokens(values);
    std::string t;
    size_t n = 0;
    bool numbers = true;
    while (tokens >> t) {
      ++n;
      if (const std::string problem = number_problem(t); is_number(t) && !problem.empty())
        fail(file, "line " + std::to_string(number) + ": " + problem);
      numbers = numbers && is_number(t);
    }
    if (columns == 0) columns = n;
    if (!numbers || n != columns) {
      fail(file, "line " + std::to_string(number) + ": expected " + std::to_string(columns) +
                     " numbers, as on the first data line, found \"" + shortened(line) + "\"");
    }
  }
  return columns;
}

// The x, y and z of every point of a PCL blob, whatever number type the file
// gave them. pcl::fromPCLPointCloud2 maps only fields stored as float, and
// leaves double coordinates (Open3D's PLY, a PCD of TYPE F SIZE 8) at 0.
pcl::PointCloud<pcl::PointXYZ> xyz_of(const fs::path& file, const pcl::PCLPointCloud2& blob) {
  const pcl::PCLPointField* axis[3] = {nullptr, nullptr, nullptr};
  for (const auto& f : blob.fields)
    for (int a = 0; a < 3; ++a)
      if (f.name == std::string(1, char('x' + a))) axis[a] = &f;
  if (!axis[0] || !axis[1] || !axis[2]) fail(file, "its points have no x, y and z");
  auto value = [&](const std::uint8_t* at, const pcl::PCLPointField& f) -> double {
    auto get = [at](auto v) {
      std::memcpy(&v, at, sizeof v);
      return double(v);
    };
    switch (f.datatype) {
      case pcl::PCLPointField::INT8: return get(std::int8_t());
      case pcl::PCLPointField::UINT8: return get(std::uint8_t());
      case pcl::PCLPointField::INT16: return get(std::int16_t());
      case pcl::PCLPointField::UINT16: return get(std::uint16_t());
      case pcl::PCLPointField::INT32: return get(std::int32_t());
      case pcl::PCLPointField::UINT32: return get(std::uint32_t());
      case pcl::PCLPointField::FLOAT32: return get(float());
      case pcl::PCLPointField::FLOAT64: return get(double());
      default: fail(file, "field " + f.name + " has a number type PCL did not say");
    }
  };
  const std::size_t size_of[] = {0, 1, 1, 2, 2, 4, 4, 4, 8};
  for (const auto* f : axis)
    if (f->datatype < 1 || f->datatype > 8 || f->offset + size_of[f->datatype] > blob.point_step)
      fail(file, "field " + f->name + " does not fit in its point");
  const std::size_t row = std::max<std::size_t>(blob.row_step, std::size_t(blob.width) * blob.point_step);
  if (blob.data.size() < std::size_t(blob.height) * row)
    fail(file, "the file is truncated: fewer point data than its header declares");
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.reserve(std::size_t(blob.width) * blob.height);
  for (std::size_t r = 0; r < blob.height; ++r)
    for (std::size_t c = 0; c < blob.width; ++c) {
      const std::uint8_t* point = blob.data.data() + r * row + c * blob.point_step;
      float xyz[3];
      for (int a = 0; a < 3; ++a) {
        const double v = value(point + axis[a]->offset, *axis[a]);
        if (std::isfinite(v) && std::abs(v) > double(std::numeric_limits<float>::max())) {
          std::ostringstream why;
          why << "point " << cloud.size() << " has a coordinate (" << v
              << ") beyond the range of the 32-bit numbers a scan is read into (3.4e38)";
          fail(file, why.str());
        }
        xyz[a] = float(v);
      }
      cloud.push_back(pcl::PointXYZ(xyz[0], xyz[1], xyz[2]));
    }
  return cloud;
}

pcl::PointCloud<pcl::PointXYZ> read_ascii(const fs::path& file) {
  const size_t columns = ascii_columns(file);
  if (columns < 3) fail(file, "expected at least 3 numbers (x y z) per line, found " + std::to_string(columns));
  std::vector<pcl::PCLPointField> fields;
  for (size_t c = 0; c < columns; ++c) {
    pcl::PCLPointField f;
    f.name = c == 0 ? "x" : c == 1 ? "y" : c == 2 ? "z" : "column" + std::to_string(c);
    f.offset = std::uint32_t(4 * c);
    f.datatype = pcl::PCLPointField::FLOAT32;
    f.count = 1;
    fields.push_back(f);
  }
  pcl::ASCIIReader reader;
  reader.setInputFields(fields);
  reader.setSepChars(" ,\t");
  reader.setExtension(file.extension().string());
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0;
  if (pcl_read(file, [&] { return reader.read(file.string(), blob, origin, orientation, version); }) < 0)
    fail(file, "PCL could not read the points (malformed ASCII cloud)");
  return xyz_of(file, blob);
}

struct PlyHeader {
  std::string format;
  struct Element {
    std::string name;
    unsigned long long count = 0;
    unsigned long long least_bytes = 0;  // binary: its fixed-size properties; ASCII: 2 per value
  };
  std::vector<Element> elements;
  std::size_t lines = 0, bytes = 0;
  bool ended = false;  // an end_header line was found
};

PlyHeader read_ply_header(const fs::path& file, std::istream& in) {
  auto type_size = [](const std::string& t) -> unsigned long long {
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
    if (t == "double" || t == "float64") return 8;
    return 0;  // not a PLY type
  };
  // PCL's parser trusts the header: a misspelt keyword or a list property on
  // the vertices made it abort (found by fuzz/fuzz_scan).
  PlyHeader h;
  auto header_fail = [&](const std::string& line, const std::string& why) {
    fail(file, "line " + std::to_string(h.lines) + " of the PLY header, \"" + shortened(line) + "\", " + why);
  };
  std::string line;
  while (h.bytes < (1u << 16) && std::getline(in, line)) {
    h.bytes += line.size() + 1;
    ++h.lines;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (h.lines == 1) {
      if (key != "ply") header_fail(line, "is not \"ply\": not a PLY file");
      continue;
    }
    if (key == "end_header") {
      h.ended = true;
      break;
    }
    if (key != "format" && key != "comment" && key != "obj_info" && key != "element" && key != "property")
      header_fail(line, "is not a header line (format, comment, obj_info, element, property or end_header)");
    if (key == "format") words >> h.format;
    if (key == "element") {
      std::string name, count;
      words >> name >> count;
      if (count.empty() || count.find_first_not_of("0123456789") != std::string::npos || count.size() > 19)
        fail(file, "the PLY header's line \"" + line + "\" does not give a count");
      h.elements.push_back({name, std::stoull(count), 0});
    }
    if (key == "property") {
      if (h.elements.empty()) header_fail(line, "comes before any element");
      std::string type, item, name;
      words >> type;
      const bool list = type == "list";
      if (list) words >> type >> item;  // the count's type: the least a list takes
      words >> name;
      if (!type_size(type) || (list && !type_size(item)) || name.empty())
        header_fail(line, list ? "is not \"property list COUNT_TYPE ITEM_TYPE NAME\" with PLY types"
                               : "is not \"property TYPE NAME\" with a PLY type");
      if (list && h.elements.back().name == "vertex") header_fail(line, "gives the vertices a list property");
      h.elements.back().least_bytes += h.format == "ascii" ? 2 : type_size(type);
    }
  }
  return h;
}

std::string declared_counts(const PlyHeader& h) {
  std::string declared;
  for (const auto& e : h.elements) declared += (declared.empty() ? "" : ", ") + e.name + " " + std::to_string(e.count);
  return declared;
}

// An ASCII PLY holds one element per line, in the header's order: every value
// must be a number (PCL reads a word as NaN), and nothing may follow the
// declared elements (PCL stops there without a word).
void check_ascii_ply_data(const fs::path& file, std::istream& in, const PlyHeader& h) {
  std::string line, token;
  std::size_t number = h.lines;
  auto next_data_line = [&] {
    while (std::getline(in, line)) {
      ++number;
      if (line.find_first_not_of(" \t\r") != std::string::npos) return true;
    }
    return false;
  };
  for (const auto& e : h.elements)
    for (unsigned long long k = 0; k < e.count; ++k) {
      if (!next_data_line()) return;  // fewer lines than declared: PCL's read fails and says so
      std::istringstream tokens(line);
      while (tokens >> token)
        if (const std::string problem = number_problem(token); !problem.empty())
          fail(file, "line " + std::to_string(number) + " (" + e.name + " " + std::to_string(k) + "): " + problem);
    }
  if (next_data_line())
    fail(file, "line " + std::to_string(number) + ": more data than its header declares (" + declared_counts(h) +
                   "); fix the element counts in the header");
}

// A PLY header declares how many elements follow; PCL allocates for them before
// it finds that the file is too short. The least room each element can take
// (binary: its fixed-size properties, the count of a list; ASCII: one digit and
// a separator per value) times the declared counts must fit in the file, or it
// is refused before anything is allocated. An ASCII file's data is checked
// line by line as well.
void check_ply(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  const PlyHeader h = read_ply_header(file, in);
  // PCL reads on without one and bound a reference to the first of no
  // vertices (UBSan; found by fuzz/fuzz_scan).
  if (!h.ended) fail(file, "its PLY header has no end_header line (in its first 64 KiB)");
  if (std::none_of(h.elements.begin(), h.elements.end(),
                   [](const PlyHeader::Element& e) { return e.name == "vertex"; }))
    fail(file, "its PLY header declares no vertex element (elements: " +
                   (h.elements.empty() ? std::string("none") : declared_counts(h)) + ")");
  std::error_code ec;
  const unsigned long long size = fs::file_size(file, ec);
  if (ec) return;
  long double needed = 0;
  for (const auto& e : h.elements)
    needed += static_cast<long double>(e.count) * static_cast<long double>(e.least_bytes);
  if (needed + h.bytes > static_cast<long double>(size))
    fail(file, "its header declares " + declared_counts(h) + ": at least " +
                   std::to_string(static_cast<unsigned long long>(needed)) + " bytes, but the file has " +
                   std::to_string(size) + " (truncated, or a damaged header)");
  if (h.format == "ascii") check_ascii_ply_data(file, in, h);
}

// The line of an OBJ file that holds its face `face` (0-based), for messages.
std::size_t obj_face_line(const fs::path& file, std::size_t face) {
  std::ifstream in(file);
  std::string line;
  std::size_t number = 0, faces = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::size_t first = line.find_first_not_of(" \t");
    if (first != std::string::npos && line.compare(first, 2, "f ") == 0 && faces++ == face) return number;
  }
  return 0;
}

// PCL's OBJ reader takes the values of "v", "vn" and "vt" lines by position
// without counting them: a vertex line with two numbers crashed it (found by
// fuzz/fuzz_scan). Each such line must hold numbers, as many as the format
// allows; a face, vertex references. Returns whether PCL must be given a
// copy (ObjForPcl): when the file names material libraries ("mtllib" lines),
// which PCL would go and read, or has a line of only blanks (" ", or "\r" in a
// file with Windows line ends), which PCL's reader takes for the line before
// it: a second vertex "v" line, written past the end of the cloud it sized
// from the vertex count (heap corruption, found by fuzz/fuzz_scan).
bool check_obj(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string line, key, token;
  std::size_t number = 0;
  bool copy = false;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream words(line);
    if (!(words >> key)) {
      copy = copy || !line.empty();
      continue;
    }
    if (key[0] == '#') continue;
    if (key.compare(0, 6, "mtllib") == 0) copy = true;
    std::size_t least = 0, most = 0;
    if (key == "v")
      least = 3, most = 7;  // x y z [w], or x y z r g b [a]
    else if (key == "vn")
      least = most = 3;
    else if (key == "vt")
      least = 1, most = 3;
    else if (key != "f")
      continue;  // o, g, s, usemtl, mtllib, l, ...: not read
    std::size_t n = 0;
    while (words >> token) {
      ++n;
      if (key == "f" && token.find_first_of("0123456789") != (token[0] == '-' ? 1u : 0u))
        fail(file, "line " + std::to_string(number) + ": \"" + shortened(token) + "\" is not a vertex reference");
      if (key != "f")
        if (const std::string problem = number_problem(token); !problem.empty())
          fail(file, "line " + std::to_string(number) + ": " + problem);
    }
    if (key == "f" ? n < 3 : (n < least || n > most))
      fail(file, "line " + std::to_string(number) + ": \"" + key + "\" with " + std::to_string(n) +
                     " values, expected " +
                     (key == "f"      ? std::string("at least 3")
                      : least == most ? std::to_string(least)
                                      : std::to_string(least) + " to " + std::to_string(most)));
  }
  return copy;
}

// A copy of an OBJ for PCL's reader, removed when it goes, with the same line
// numbers: "mtllib" lines made comments (the geometry needs no materials, and
// PCL's material reader hung on a named file it could not make sense of) and
// lines of only blanks made empty (see check_obj).
class ObjForPcl {
 public:
  explicit ObjForPcl(const fs::path& file) {
    static std::atomic<unsigned> serial{0};
    path_ = fs::temp_directory_path() /
            ("neuraltailor_obj_" + std::to_string(::getpid()) + "_" + std::to_string(serial++) + ".obj");
    std::ifstream in(file, std::ios::binary);
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    std::string line;
    while (std::getline(in, line)) {
      const auto start = line.find_first_not_of(" \t\r\v\f");
      if (start == std::string::npos)
        line.clear();
      else if (line.compare(start, 6, "mtllib") == 0)
        line = "#";
      out << line << '\n';
    }
    if (!out.flush()) fail(file, "could not copy it for PCL's reader to " + path_.string());
  }
  ~ObjForPcl() {
    std::error_code ec;
    fs::remove(path_, ec);
  }
  ObjForPcl(const ObjForPcl&) = delete;
  ObjForPcl& operator=(const ObjForPcl&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// STL comes binary (an 80-byte header, a triangle count, 50 bytes per
// triangle) or ASCII ("solid", then facets of three "vertex x y z" lines).
// VTK's reader (through PCL) says little when a file is neither: checked here
// that a binary file's size matches its count, and that every ASCII vertex
// line holds three numbers, in whole facets.
void check_stl(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::uintmax_t size = fs::file_size(file);
  char head[84] = {};
  in.read(head, sizeof head);
  std::uint32_t count = 0;
  if (size >= 84) std::memcpy(&count, head + 80, 4);  // little-endian, as STL is written
  if (size >= 84 && size == 84 + 50 * std::uintmax_t(count)) {
    if (count == 0) fail(file, "binary STL with no triangles");
    return;
  }
  std::string first(head, std::size_t(in.gcount()));
  const auto word = first.find_first_not_of(" \t\r\n");
  // Binary files may begin with "solid" too; text has no control bytes.
  const bool text = std::none_of(first.begin(), first.end(),
                                 [](char c) { return (unsigned char)c < 32 && c != '\t' && c != '\n' && c != '\r'; });
  if (!text || word == std::string::npos || lower(first.substr(word, 5)) != "solid") {
    if (size < 84)
      fail(file, "neither ASCII STL (it does not start with \"solid\") nor binary STL (" + std::to_string(size) +
                     " bytes, shorter than the 84-byte header)");
    fail(file,
         std::string(text ? "neither ASCII STL (it does not start with \"solid\") nor binary STL" : "binary STL") +
             " (its header declares " + std::to_string(count) + " triangles, " +
             std::to_string(84 + 50 * std::uintmax_t(count)) + " bytes, but the file has " + std::to_string(size) +
             ": truncated, or a damaged header)");
  }
  // ASCII: the grammar, line by line (VTK's parser ran out of memory on a
  // file that only looked like it; found by fuzz/fuzz_scan). solid NAME,
  // then facets "facet normal x y z / outer loop / vertex x y z (3 times) /
  // endloop / endfacet", then endsolid; several solids may follow.
  in.clear();
  in.seekg(0);
  enum class Want { Solid, Facet, Outer, Vertex, EndFacet } want = Want::Solid;
  std::string line, key, token;
  std::size_t number = 0, triangles = 0;
  int corners = 0;
  auto at = [&](const std::string& why) { fail(file, "line " + std::to_string(number) + ": " + why); };
  auto numbers = [&](std::istringstream& words, const std::string& what, int expected) {
    int n = 0;
    while (words >> token) {
      if (const std::string problem = number_problem(token); !problem.empty()) at(problem);
      ++n;
    }
    if (n != expected)
      at("\"" + what + "\" with " + std::to_string(n) + " values, expected " + std::to_string(expected));
  };
  while (std::getline(in, line)) {
    ++number;
    if (std::any_of(line.begin(), line.end(), [](char c) { return (unsigned char)c < 32 && c != '\t' && c != '\r'; }))
      at("a control byte in ASCII STL");
    // VTK takes a file with a byte beyond ASCII near its start for binary STL,
    // and read a triangle count from the name (out of memory; found by fuzz/fuzz_scan).
    if (std::any_of(line.begin(), line.end(), [](char c) { return (unsigned char)c >= 128; }))
      at("a byte beyond ASCII (in a name?): ASCII STL is plain ASCII text");
    std::istringstream words(line);
    if (!(words >> key)) continue;
    key = lower(key);
    const std::string where = "\"" + shortened(key) + "\" where ASCII STL has ";
    switch (want) {
      case Want::Solid:
        if (key != "solid") at(where + "\"solid\"");
        want = Want::Facet;
        break;
      case Want::Facet:
        if (key == "endsolid") {
          want = Want::Solid;
          break;
        }
        if (key != "facet") at(where + "\"facet\" or \"endsolid\"");
        if (!(words >> token) || lower(token) != "normal") at("\"facet\" without \"normal\"");
        numbers(words, "facet normal", 3);
        want = Want::Outer;
        break;
      case Want::Outer:
        if (key != "outer" || !(words >> token) || lower(token) != "loop") at(where + "\"outer loop\"");
        want = Want::Vertex;
        corners = 0;
        break;
      case Want::Vertex:
        if (key == "endloop") {
          if (corners != 3) at("a facet ends after " + std::to_string(corners) + " vertices, a triangle needs 3");
          want = Want::EndFacet;
          break;
        }
        if (key != "vertex") at(where + "\"vertex\" or \"endloop\"");
        numbers(words, "vertex", 3);
        if (++corners > 3) at("a facet with more than 3 vertices");
        break;
      case Want::EndFacet:
        if (key != "endfacet") at(where + "\"endfacet\"");
        ++triangles;
        want = Want::Facet;
        break;
    }
  }
  if (want != Want::Solid && want != Want::Facet) fail(file, "ASCII STL that ends inside a facet (truncated?)");
  if (triangles == 0) fail(file, "ASCII STL with no triangles");
}

// VTK's STL reader, corners shared by triangles merged into one vertex.
// (PCL's loadPolygonFileSTL wraps the same reader, but its conversion frees
// with `delete` what it took with malloc: AddressSanitizer stops there.)
void read_stl(const fs::path& file, pcl::PointCloud<pcl::PointXYZ>& points, std::vector<pcl::Vertices>& polygons) {
  const vtkNew<vtkSTLReader> reader;
  reader->SetFileName(file.string().c_str());
  reader->MergingOn();
  reader->Update();
  vtkPolyData* mesh = reader->GetOutput();
  if (reader->GetErrorCode() != 0 || !mesh || !mesh->GetPoints() || mesh->GetNumberOfPolys() == 0)
    fail(file, "VTK could not read the STL file (malformed or truncated)");
  const vtkIdType n = mesh->GetNumberOfPoints();
  points.resize(size_t(n));
  for (vtkIdType i = 0; i < n; ++i) {
    double p[3];
    mesh->GetPoint(i, p);
    points[size_t(i)] = pcl::PointXYZ(float(p[0]), float(p[1]), float(p[2]));
  }
  const auto cells = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell()) {
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    cells->GetCurrentCell(count, ids);
    pcl::Vertices face;
    for (vtkIdType k = 0; k < count; ++k) face.vertices.push_back(std::uint32_t(ids[k]));
    polygons.push_back(std::move(face));
  }
}

// A PCD header says how its points are laid out; PCL's reader trusts it
// (a file of one NUL byte crashed it). Checked here: the keys it needs, one
// SIZE, TYPE (and COUNT) per field, x, y and z among the fields, and points
// that fit in the file.
void check_pcd(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::map<std::string, std::vector<std::string>> header;
  std::string line;
  std::size_t bytes = 0, number = 0;  // number: of the last line read
  while (bytes < (1u << 16) && std::getline(in, line)) {
    bytes += line.size() + 1;
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string key, word;
    words >> key;
    static const std::set<std::string> known{"VERSION", "FIELDS", "SIZE",      "TYPE",   "COUNT",
                                             "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
    if (!known.count(key)) fail(file, "not a PCD header: \"" + shortened(line) + "\"");
    while (words >> word) header[key].push_back(word);
    if (key == "DATA") break;
  }
  for (const char* key : {"FIELDS", "SIZE", "TYPE", "WIDTH", "HEIGHT", "DATA"})
    if (header[key].empty()) fail(file, std::string("the PCD header has no ") + key + " line");
  const auto& fields = header["FIELDS"];
  auto same_count = [&](const char* key) {
    if (!header[key].empty() && header[key].size() != fields.size())
      fail(file, "the PCD header's " + std::string(key) + " has " + std::to_string(header[key].size()) +
                     " entries for " + std::to_string(fields.size()) + " fields");
  };
  for (const char* key : {"SIZE", "TYPE", "COUNT"}) same_count(key);
  auto whole = [&](const std::string& word, const std::string& what, unsigned long long most) {
    if (word.empty() || word.size() > 12 || word.find_first_not_of("0123456789") != std::string::npos ||
        std::stoull(word) > most)
      fail(file, "the PCD header's " + what + " \"" + shortened(word) + "\" is not a whole number up to " +
                     std::to_string(most));
    return std::stoull(word);
  };
  unsigned long long point_bytes = 0, values = 0;
  for (std::size_t f = 0; f < fields.size(); ++f) {
    const unsigned long long size = whole(header["SIZE"][f], "SIZE", 8);
    const unsigned long long count = header["COUNT"].empty() ? 1 : whole(header["COUNT"][f], "COUNT", 1u << 20);
    // PCL read past its list of fields for a field of no values (found by fuzz/fuzz_scan).
    if (count == 0) fail(file, "the PCD header's COUNT for field " + fields[f] + " is 0: every field holds at least one value");
    const std::string& type = header["TYPE"][f];
    if (type != "F" && type != "I" && type != "U")
      fail(file, "the PCD header's TYPE \"" + shortened(type) + "\" is not F, I or U");
    if (size != 1 && size != 2 && size != 4 && size != 8)
      fail(file, "the PCD header's SIZE " + std::to_string(size) + " is not 1, 2, 4 or 8");
    // PCL writes each ASCII value with its TYPE's width: a 2-byte F wrote past
    // the end of the cloud (heap corruption, found by fuzz/fuzz_scan).
    if (type == "F" && size != 4 && size != 8)
      fail(file, "the PCD header's field " + fields[f] + " is TYPE F (floating point) with SIZE " +
                     std::to_string(size) + ", expected 4 or 8");
    point_bytes += size * count;
    values += count;
  }
  for (const char* axis : {"x", "y", "z"})
    if (std::find(fields.begin(), fields.end(), axis) == fields.end())
      fail(file, std::string("the PCD file has no ") + axis + " field (FIELDS " + shortened(fields.front()) + " ...)");
  for (const char* key : {"WIDTH", "HEIGHT", "POINTS", "DATA"})
    if (header[key].size() > 1)
      fail(file, "the PCD header's " + std::string(key) + " line has " + std::to_string(header[key].size()) +
                     " values, expected 1");
  const unsigned long long points =
      whole(header["WIDTH"][0], "WIDTH", 1000000000ULL) * whole(header["HEIGHT"][0], "HEIGHT", 1000000000ULL);
  // PCL bound a reference to the first of no points (UBSan; found by fuzz/fuzz_scan).
  if (points == 0) fail(file, "the PCD header declares no points (WIDTH x HEIGHT is 0)");
  if (!header["POINTS"].empty() && whole(header["POINTS"][0], "POINTS", 1000000000000000000ULL) != points)
    fail(file,
         "the PCD header's POINTS " + header["POINTS"][0] + " is not WIDTH x HEIGHT (" + std::to_string(points) + ")");
  const std::string& data = header["DATA"][0];
  std::error_code ec;
  const unsigned long long size = fs::file_size(file, ec);
  const long double left = ec ? 0.0L : static_cast<long double>(size) - static_cast<long double>(bytes);
  long double needed = 0;
  if (data == "ascii")
    needed = static_cast<long double>(points) * static_cast<long double>(values) * 2;
  else if (data == "binary")
    needed = static_cast<long double>(points) * static_cast<long double>(point_bytes);
  else if (data == "binary_compressed")
    needed = 8;
  else
    fail(file, "the PCD header's DATA \"" + shortened(data) + "\" is not ascii, binary or binary_compressed");
  if (!ec && needed > left)
    fail(file, "its header declares " + std::to_string(points) + " points (" + data + "): at least " +
                   std::to_string(static_cast<unsigned long long>(needed)) +
                   " bytes after the header, but the file has " +
                   std::to_string(static_cast<unsigned long long>(std::max(left, 0.0L))) +
                   " (truncated, or a damaged header)");
  if (data != "ascii") return;
  // PCL drops a line with another number of values without a word, and read
  // past its fields on some (found by fuzz/fuzz_scan): one point per line,
  // as many numbers as the header declares, as many lines as points.
  // `in` stands after the DATA line.
  std::size_t read = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    std::istringstream words(line);
    std::string token;
    unsigned long long n = 0;
    while (words >> token) {
      ++n;
      if (const std::string problem = number_problem(token); !problem.empty())
        fail(file, "line " + std::to_string(number) + ": " + problem);
    }
    if (n != values)
      fail(file, "line " + std::to_string(number) + ": " + std::to_string(n) + " values, but the header declares " +
                     std::to_string(values) + " per point");
    if (++read > points)
      fail(file, "line " + std::to_string(number) + ": more points than its header declares (" +
                     std::to_string(points) + ")");
  }
  if (read < points)
    fail(file, "its header declares " + std::to_string(points) + " points, but it holds " + std::to_string(read));
}

// Faces are checked against the vertices; messages count as the file does
// (OBJ: 1-based vertex indices, with the face's line; PLY: 0-based).
Mesh to_mesh(const fs::path& file, const pcl::PointCloud<pcl::PointXYZ>& vertices,
             const std::vector<pcl::Vertices>& polygons, bool obj) {
  Mesh mesh;
  mesh.vertices.resize(Eigen::Index(vertices.size()), 3);
  for (size_t i = 0; i < vertices.size(); ++i)
    mesh.vertices.row(Eigen::Index(i)) << vertices[i].x, vertices[i].y, vertices[i].z;
  auto face_fail = [&](size_t f, const std::string& why) {
    if (obj)
      fail(file, "line " + std::to_string(obj_face_line(file, f)) + ": face " + std::to_string(f + 1) + " " + why);
    fail(file, "face " + std::to_string(f) + " " + why);
  };
  std::vector<Eigen::Vector3i> triangles;
  for (size_t f = 0; f < polygons.size(); ++f) {
    const auto& idx = polygons[f].vertices;
    if (idx.size() < 3) face_fail(f, "has " + std::to_string(idx.size()) + " vertices, a face needs at least 3");
    for (auto v : idx)
      if (static_cast<long long>(v) < 0 || static_cast<size_t>(v) >= vertices.size())
        face_fail(f, "references vertex " + std::to_string(static_cast<long long>(v) + (obj ? 1 : 0)) +
                         ", but the file has " + std::to_string(vertices.size()) + " vertices" +
                         (obj ? " (numbered from 1)" : " (numbered from 0)"));
    for (size_t k = 1; k + 1 < idx.size(); ++k)  // a fan splits polygons into triangles
      triangles.emplace_back(int(idx[0]), int(idx[k]), int(idx[k + 1]));
  }
  mesh.faces.resize(Eigen::Index(triangles.size()), 3);
  for (size_t t = 0; t < triangles.size(); ++t) mesh.faces.row(Eigen::Index(t)) = triangles[t].transpose();
  return mesh;
}

}  // namespace

const std::vector<std::string>& scan_extensions() {
  static const std::vector<std::string> ext{".ply", ".obj", ".stl", ".pcd", ".xyz", ".txt"};
  return ext;
}

Scan read_scan(const fs::path& file, double to_cm) {
  quiet_pcl();
  std::error_code ec;
  if (const std::string why = missing_reason(file); !why.empty()) fail(file, why);
  if (fs::is_directory(file, ec)) fail(file, "is a folder, expected a scan file");
  const std::string ext = lower(file.extension().string());
  const auto& known = scan_extensions();
  if (std::find(known.begin(), known.end(), ext) == known.end())
    fail(file, "unknown extension '" + ext + "' (supported: " + join(known, " ") + ")");
  if (fs::file_size(file, ec) == 0) fail(file, "file is empty");
  if (!std::ifstream(file).good()) fail(file, "cannot open the file for reading");

  pcl::PointCloud<pcl::PointXYZ> points;
  std::vector<pcl::Vertices> polygons;
  if (ext == ".ply" || ext == ".obj") {
    std::optional<ObjForPcl> copy;
    if (ext == ".ply")
      check_ply(file);
    else if (check_obj(file))
      copy.emplace(file);
    pcl::PolygonMesh poly;
    const int rc = pcl_read(file, [&] {
      return ext == ".ply" ? pcl::io::loadPLYFile(file.string(), poly)
                           : pcl::io::loadOBJFile((copy ? copy->path() : file).string(), poly);
    });
    if (rc < 0) fail(file, "PCL could not read the file (malformed or truncated " + ext.substr(1) + ")");
    points = xyz_of(file, poly.cloud);
    polygons = std::move(poly.polygons);
  } else if (ext == ".stl") {
    check_stl(file);
    read_stl(file, points, polygons);
  } else if (ext == ".pcd") {
    check_pcd(file);
    pcl::PCLPointCloud2 blob;
    if (pcl_read(file, [&] { return pcl::io::loadPCDFile(file.string(), blob); }) < 0)
      fail(file, "PCL could not read the file (malformed or truncated pcd)");
    points = xyz_of(file, blob);
  } else {
    points = read_ascii(file);
  }
  if (points.empty()) fail(file, "holds no points");
  // No garment reaches 100 km from its scanner (1e7 of the file's units when
  // they are not given): such a point is damage, and would overflow later.
  constexpr double kFarthest = 1e7;
  for (size_t i = 0; i < points.size(); ++i) {
    auto& p = points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      std::ostringstream s;
      s << "point " << i << " has a non-finite coordinate (" << p.x << ", " << p.y << ", " << p.z << ")";
      fail(file, s.str());
    }
    const double far = std::max({std::abs(double(p.x)), std::abs(double(p.y)), std::abs(double(p.z))});
    if (far * std::max(to_cm, 1.0) > kFarthest) {
      std::ostringstream s;
      s << "point " << i << " lies at (" << p.x << ", " << p.y << ", " << p.z
        << "), too far from the origin for a garment in any unit: a damaged file?";
      fail(file, s.str());
    }
    p.x = float(p.x * to_cm);
    p.y = float(p.y * to_cm);
    p.z = float(p.z * to_cm);
  }
  Scan scan;
  if (!polygons.empty())
    scan.mesh = to_mesh(file, points, polygons, ext == ".obj");
  else
    scan.cloud = std::make_shared<Cloud>(std::move(points));
  return scan;
}

Eigen::MatrixX3f cloud_points(const Cloud& cloud) {
  Eigen::MatrixX3f m(Eigen::Index(cloud.size()), 3);
  for (size_t i = 0; i < cloud.size(); ++i) m.row(Eigen::Index(i)) << cloud[i].x, cloud[i].y, cloud[i].z;
  return m;
}

std::shared_ptr<Cloud> make_cloud(const Eigen::MatrixX3f& points) {
  auto cloud = std::make_shared<Cloud>();
  cloud->resize(size_t(points.rows()));
  for (Eigen::Index i = 0; i < points.rows(); ++i)
    (*cloud)[size_t(i)] = pcl::PointXYZ(points(i, 0), points(i, 1), points(i, 2));
  return cloud;
}

}  // namespace nt
