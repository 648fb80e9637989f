// SPDX-License-Identifier: BSD-3-Clause
#include "garment/cutting.hpp"

#include "garment/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace nt {
namespace {

// A miter longer than this many allowances is cut off square (a bevel), so a
// sharp corner does not throw a spike.
constexpr double kMiterLimit = 4.0;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Points of a quadratic Bezier edge, its start included and its end left to
// the next edge: the second difference of a quadratic is constant, so n
// uniform chords lie within |p0 - 2 p1 + p2| / (4 n^2) of the curve.
void flatten(const Panel& panel, int e, double tolerance, std::vector<OutlinePoint>& out,
             std::vector<int>& edge_of) {
  const Edge& edge = panel.edges[size_t(e)];
  out.push_back({panel.vertices[size_t(edge.start)], true});
  edge_of.push_back(e);
  if (!edge.curved) return;
  const Eigen::Vector2d bend = panel.vertices[size_t(edge.start)] - 2 * control_point(panel, e) +
                               panel.vertices[size_t(edge.end)];
  const int n = std::max(1, int(std::ceil(std::sqrt(bend.norm() / (4 * tolerance)))));
  for (int i = 1; i < n; ++i) {
    out.push_back({edge_point(panel, e, double(i) / n), false});
    edge_of.push_back(e);
  }
}

struct Segment {
  Eigen::Vector2d from, direction, outward;  // unit direction and outward normal
  double length = 0, allowance = 0;
  int edge = 0;
  bool turn_at_start = false;
};

// The sew line's segments, zero-length ones dropped; `orientation` is +1 for a
// counter-clockwise outline.
std::vector<Segment> segments_of(const std::vector<OutlinePoint>& line, const std::vector<int>& edge_of,
                                 const std::vector<double>& allowance) {
  std::vector<Segment> segments;
  for (size_t i = 0; i < line.size(); ++i) {
    const Eigen::Vector2d d = line[(i + 1) % line.size()].at - line[i].at;
    if (d.norm() < 1e-9) continue;
    Segment s;
    s.from = line[i].at;
    s.length = d.norm();
    s.direction = d / s.length;
    s.outward = Eigen::Vector2d(s.direction.y(), -s.direction.x());  // right of travel: outside when CCW
    s.edge = edge_of[i];
    s.allowance = allowance[size_t(edge_of[i])];
    s.turn_at_start = line[i].turn;
    segments.push_back(s);
  }
  return segments;
}

// The outline offset outward segment by segment: each vertex where the
// offset lines of its two segments meet (a miter), or two points (a bevel)
// where the miter would be too long or the lines are parallel at different widths.
std::vector<OutlinePoint> offset_outline(const std::vector<Segment>& segments) {
  std::vector<OutlinePoint> out;
  const size_t n = segments.size();
  for (size_t i = 0; i < n; ++i) {
    const Segment& before = segments[(i + n - 1) % n];
    const Segment& after = segments[i];
    const Eigen::Vector2d corner = after.from;
    const Eigen::Vector2d a = corner + before.outward * before.allowance;
    const Eigen::Vector2d b = corner + after.outward * after.allowance;
    const double sine = cross(before.direction, after.direction);
    const double widest = std::max(before.allowance, after.allowance);
    if (std::abs(sine) < 1e-9) {
      if ((a - b).norm() < 1e-9) {
        out.push_back({b, after.turn_at_start});
      } else {
        out.push_back({a, after.turn_at_start});
        out.push_back({b, after.turn_at_start});
      }
      continue;
    }
    // a + s * before.direction = b + u * after.direction
    const double s = cross(b - a, after.direction) / sine;
    const Eigen::Vector2d miter = a + s * before.direction;
    if ((miter - corner).norm() <= kMiterLimit * std::max(widest, 1e-12) || widest == 0) {
      out.push_back({miter, after.turn_at_start});
    } else {
      out.push_back({a, after.turn_at_start});
      out.push_back({b, after.turn_at_start});
    }
  }
  return out;
}

double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

double distance_to(const Eigen::Vector2d& p, const std::vector<OutlinePoint>& to) {
  double best = INFINITY;
  for (size_t i = 0; i < to.size(); ++i) best = std::min(best, segment_distance(p, to[i].at, to[(i + 1) % to.size()].at));
  return best;
}

double polygon_area(const std::vector<OutlinePoint>& line) {
  double area = 0;
  for (size_t i = 0; i < line.size(); ++i) area += cross(line[i].at, line[(i + 1) % line.size()].at);
  return area / 2;
}

Eigen::Vector2d polygon_centroid(const std::vector<OutlinePoint>& line) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double area = 0;
  for (size_t i = 0; i < line.size(); ++i) {
    const Eigen::Vector2d& p = line[i].at;
    const Eigen::Vector2d& q = line[(i + 1) % line.size()].at;
    const double w = cross(p, q);
    sum += (p + q) * w;
    area += w;
  }
  if (std::abs(area) < 1e-12) {
    sum.setZero();
    for (const auto& p : line) sum += p.at;
    return sum / double(std::max<size_t>(line.size(), 1));
  }
  return sum / (3 * area);
}

// A notch where the sew line is `arc` along the edge's segments: on the
// edge's offset line, pointing into the piece.
Notch notch_at(const std::vector<Segment>& segments, int edge, double arc) {
  const Segment* last = nullptr;
  for (const Segment& s : segments) {
    if (s.edge != edge) continue;
    last = &s;
    if (arc <= s.length) return {s.from + s.direction * arc + s.outward * s.allowance, -s.outward, edge};
    arc -= s.length;
  }
  return {last->from + last->direction * last->length + last->outward * last->allowance, -last->outward, edge};
}

}  // namespace

std::vector<CuttingPiece> cutting_pieces(const Pattern& pattern, const CuttingOptions& options) {
  if (!(options.seam_allowance_cm >= 0) || !(options.hem_allowance_cm >= 0) || !(options.notch_depth_cm >= 0))
    throw std::invalid_argument("seam and hem allowances and the notch depth must be 0 or more");
  if (!(options.chord_tolerance_cm > 0)) throw std::invalid_argument("the chord tolerance must be more than 0");
  std::set<std::pair<std::string, int>> stitched;
  for (const Stitch& s : pattern.stitches) {
    stitched.insert({s.a.panel, s.a.edge});
    stitched.insert({s.b.panel, s.b.edge});
  }
  std::vector<CuttingPiece> pieces;
  for (const Panel& panel : pattern.panels) {
    const int edges = int(panel.edges.size());
    if (edges < 2) throw std::invalid_argument("panel " + panel.name + ": fewer than 2 edges, no outline");
    for (int e = 0; e < edges; ++e) {
      const Edge& edge = panel.edges[size_t(e)];
      const int vertices = int(panel.vertices.size());
      if (edge.start < 0 || edge.start >= vertices || edge.end < 0 || edge.end >= vertices)
        throw std::invalid_argument("panel " + panel.name + ": edge " + std::to_string(e) +
                                    " refers to a vertex it does not have");
      const int next = panel.edges[size_t((e + 1) % edges)].start;
      if (edge.end != next)
        throw std::invalid_argument("panel " + panel.name + ": edge " + std::to_string(e) + " ends at vertex " +
                                    std::to_string(edge.end) + " but the next edge starts at " +
                                    std::to_string(next) + ": the outline is not closed");
    }
    CuttingPiece piece;
    piece.name = panel.name;
    std::vector<int> edge_of;
    for (int e = 0; e < edges; ++e) flatten(panel, e, options.chord_tolerance_cm, piece.sew_line, edge_of);
    if (polygon_area(piece.sew_line) < 0) {
      // Clockwise: walk it the other way. Point j is old point m - j; the
      // segment from it is the old segment ending there, of edge_of[m - 1 - j].
      const size_t m = piece.sew_line.size();
      std::vector<OutlinePoint> line(m);
      std::vector<int> of(m);
      for (size_t j = 0; j < m; ++j) {
        line[j] = piece.sew_line[(m - j) % m];
        of[j] = edge_of[m - 1 - j];
      }
      piece.sew_line = std::move(line);
      edge_of = std::move(of);
    }
    std::vector<double> allowance(static_cast<size_t>(edges));
    for (int e = 0; e < edges; ++e)
      allowance[size_t(e)] = stitched.count({panel.name, e}) ? options.seam_allowance_cm : options.hem_allowance_cm;
    const std::vector<Segment> segments = segments_of(piece.sew_line, edge_of, allowance);
    if (segments.size() < 3) throw std::invalid_argument("panel " + panel.name + ": its outline encloses no area");
    piece.cut_line = offset_outline(segments);
    if (options.notches)
      for (int e = 0; e < edges; ++e) {
        if (!stitched.count({panel.name, e})) continue;
        double length = 0;
        for (const Segment& s : segments)
          if (s.edge == e) length += s.length;
        if (length == 0) continue;
        piece.notches.push_back(notch_at(segments, e, 0));
        if (length > options.long_edge_cm) piece.notches.push_back(notch_at(segments, e, length / 2));
        piece.notches.push_back(notch_at(segments, e, length));
      }
    double low = INFINITY, high = -INFINITY;
    for (const auto& p : piece.sew_line) low = std::min(low, p.at.y()), high = std::max(high, p.at.y());
    const Eigen::Vector2d centre = polygon_centroid(piece.sew_line);
    piece.grain_start = {centre.x(), centre.y() - 0.35 * (high - low)};
    piece.grain_end = {centre.x(), centre.y() + 0.35 * (high - low)};
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

double outline_length(const std::vector<OutlinePoint>& outline) {
  double length = 0;
  for (size_t i = 0; i < outline.size(); ++i) length += (outline[(i + 1) % outline.size()].at - outline[i].at).norm();
  return length;
}

double farthest_distance(const std::vector<OutlinePoint>& from, const std::vector<OutlinePoint>& to) {
  double worst = 0;
  for (const auto& p : from) worst = std::max(worst, distance_to(p.at, to));
  return worst;
}

double nearest_distance(const std::vector<OutlinePoint>& from, const std::vector<OutlinePoint>& to) {
  double best = INFINITY;
  for (const auto& p : from) best = std::min(best, distance_to(p.at, to));
  return best;
}

}  // namespace nt
