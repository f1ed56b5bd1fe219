#include "femesh/surface/diagnose_surface.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numeric>

#include "femesh/surface/signed_volume.hpp"

namespace femesh {
namespace {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), Index{0});
  }
  Index find(Index i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void join(Index a, Index b) { parent_[find(a)] = find(b); }

 private:
  std::vector<Index> parent_;
};

struct HalfEdge {
  Index low, high;  // the edge's end points, sorted
  Index triangle;
  bool forward;  // the triangle goes low -> high
  auto key() const { return std::pair{low, high}; }
};

std::string count_of(Index n, const char* noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

std::string format_number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", x);
  return buffer;
}

int corner_of(const Tri& t, Index vertex) { return t[0] == vertex ? 0 : t[1] == vertex ? 1 : 2; }

}  // namespace

SurfaceDiagnosis diagnose_surface(const TriangleSurface& surface) {
  SurfaceDiagnosis d;
  const auto& points = surface.points;
  const auto& triangles = surface.triangles;
  const Index num_triangles = surface.num_triangles();
  d.num_triangles = num_triangles;

  std::vector<char> used(points.size(), 0);
  for (const Tri& t : triangles)
    for (const Index i : t) used[i] = 1;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!used[i]) continue;
    ++d.num_points;
    d.bounds.add(points[i]);
  }
  const double diagonal = d.bounds.diagonal();
  const double min_double_area = 2e-14 * diagonal * diagonal;

  std::vector<HalfEdge> half_edges;
  half_edges.reserve(3 * triangles.size());
  for (Index t = 0; t < num_triangles; ++t) {
    const Tri& tri = triangles[t];
    const Vec3 twice_area =
        (points[tri[1]] - points[tri[0]]).cross(points[tri[2]] - points[tri[0]]);
    d.area += 0.5 * twice_area.norm();
    const bool repeated = tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0];
    if (repeated || twice_area.norm() <= min_double_area) ++d.num_degenerate_triangles;
    for (int k = 0; k < 3; ++k) {
      const Index a = tri[k];
      const Index b = tri[(k + 1) % 3];
      if (a == b) continue;
      half_edges.push_back({std::min(a, b), std::max(a, b), t, a < b});
    }
  }
  std::sort(half_edges.begin(), half_edges.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.key() < y.key() || (x.key() == y.key() && x.triangle < y.triangle);
  });

  UnionFind components(triangles.size());
  UnionFind boundary_chains(points.size());
  UnionFind fans(3 * triangles.size());  // corners joined across shared edges
  std::vector<char> on_boundary(points.size(), 0);
  for (std::size_t first = 0, last; first < half_edges.size(); first = last) {
    last = first + 1;
    while (last < half_edges.size() && half_edges[last].key() == half_edges[first].key()) ++last;
    const HalfEdge& e = half_edges[first];
    const std::size_t count = last - first;
    ++d.num_edges;
    if (count == 1) {
      ++d.num_boundary_edges;
      boundary_chains.join(e.low, e.high);
      on_boundary[e.low] = on_boundary[e.high] = 1;
    } else if (count == 2) {
      if (half_edges[first].forward == half_edges[first + 1].forward) ++d.num_inconsistent_edges;
    } else {
      ++d.num_nonmanifold_edges;
    }
    for (std::size_t k = first + 1; k < last; ++k) {
      const Index t0 = e.triangle;
      const Index t1 = half_edges[k].triangle;
      components.join(t0, t1);
      for (const Index v : {e.low, e.high}) {
        fans.join(3 * t0 + corner_of(triangles[t0], v), 3 * t1 + corner_of(triangles[t1], v));
      }
    }
  }

  std::vector<Index> first_fan(points.size(), -1);
  std::vector<char> nonmanifold_vertex(points.size(), 0);
  for (Index t = 0; t < num_triangles; ++t) {
    for (int k = 0; k < 3; ++k) {
      const Index v = triangles[t][k];
      const Index fan = fans.find(3 * t + k);
      if (first_fan[v] < 0) {
        first_fan[v] = fan;
      } else if (first_fan[v] != fan) {
        nonmanifold_vertex[v] = 1;
      }
    }
  }
  d.num_nonmanifold_vertices =
      static_cast<Index>(std::count(nonmanifold_vertex.begin(), nonmanifold_vertex.end(), 1));
  for (Index t = 0; t < num_triangles; ++t) d.num_components += components.find(t) == t;
  for (std::size_t v = 0; v < points.size(); ++v) {
    const Index i = static_cast<Index>(v);
    d.num_boundary_loops += on_boundary[v] && boundary_chains.find(i) == i;
  }

  d.euler_characteristic = d.num_points - d.num_edges + d.num_triangles;
  d.orientation_consistent = d.num_inconsistent_edges == 0;
  d.signed_volume = signed_volume(surface);
  d.enclosed_volume = std::abs(d.signed_volume);
  d.inside_out = d.closed() && d.manifold() && d.orientation_consistent && d.signed_volume < 0.0;

  if (!d.bounds.empty()) {
    const double extent = d.bounds.size().maxCoeff();
    if (extent < 2.0) {
      d.units_guess = "m";
      d.units_reason = "largest extent " + format_number(extent) +
                       " < 2: in mm the bone would be under 2 mm long, so metres are likely";
    } else {
      d.units_guess = "mm";
      d.units_reason =
          "largest extent " + format_number(extent) +
          " >= 2: in metres the bone would be over 2 m long, so millimetres are likely";
    }
  }
  return d;
}

std::vector<std::string> SurfaceDiagnosis::defects() const {
  std::vector<std::string> out;
  if (num_triangles == 0) {
    out.push_back("empty surface: no triangles");
    return out;
  }
  if (num_boundary_edges > 0) {
    out.push_back("open surface: " + count_of(num_boundary_edges, "boundary edge") + " in " +
                  count_of(num_boundary_loops, "loop"));
  }
  if (num_nonmanifold_edges > 0) {
    out.push_back("non-manifold edges: " + count_of(num_nonmanifold_edges, "edge") +
                  " shared by more than two triangles");
  }
  if (num_nonmanifold_vertices > 0) {
    out.push_back("non-manifold vertices: " + count_of(num_nonmanifold_vertices, "vertex") +
                  " where fans of triangles sharing no edge touch");
  }
  if (num_inconsistent_edges > 0) {
    out.push_back("inconsistent orientation: " + count_of(num_inconsistent_edges, "edge") +
                  " traversed in the same direction by both of its triangles");
  }
  if (inside_out) {
    out.push_back("inside-out: the triangles face inwards (signed volume " +
                  format_number(signed_volume) + ")");
  }
  if (num_degenerate_triangles > 0) {
    out.push_back("degenerate triangles: " + count_of(num_degenerate_triangles, "triangle") +
                  " of zero area or with a repeated corner");
  }
  if (num_components > 1) {
    out.push_back("several components: " + std::to_string(num_components) +
                  " separate pieces instead of one surface");
  }
  return out;
}

nlohmann::json to_json(const SurfaceDiagnosis& d) {
  nlohmann::json j = {
      {"num_points", d.num_points},
      {"num_triangles", d.num_triangles},
      {"num_edges", d.num_edges},
      {"num_boundary_edges", d.num_boundary_edges},
      {"num_boundary_loops", d.num_boundary_loops},
      {"num_nonmanifold_edges", d.num_nonmanifold_edges},
      {"num_nonmanifold_vertices", d.num_nonmanifold_vertices},
      {"num_inconsistent_edges", d.num_inconsistent_edges},
      {"num_degenerate_triangles", d.num_degenerate_triangles},
      {"num_components", d.num_components},
      {"euler_characteristic", d.euler_characteristic},
      {"orientation_consistent", d.orientation_consistent},
      {"inside_out", d.inside_out},
      {"signed_volume", d.signed_volume},
      {"enclosed_volume", d.enclosed_volume},
      {"area", d.area},
      {"units_guess", d.units_guess},
      {"units_reason", d.units_reason},
      {"closed", d.closed()},
      {"manifold", d.manifold()},
      {"defects", d.defects()},
  };
  if (d.bounds.empty()) {
    j["bounds"] = nullptr;
  } else {
    const auto& lo = d.bounds.min;
    const auto& hi = d.bounds.max;
    j["bounds"] = {{"min", {lo.x(), lo.y(), lo.z()}}, {"max", {hi.x(), hi.y(), hi.z()}}};
  }
  return j;
}

}  // namespace femesh
