// A label's smoothed, manifold voxel surface; see label_surface.hpp.
//
// Faces: face f of mask voxel v towards direction d (one of +-x, +-y, +-z)
// exists where v is label and v + d background. Keys v * 6 + dir are made in
// increasing order, so a face is found by binary search.
//
// Manifold by construction: at each grid edge of a face, the face is paired
// with exactly one other face (the label 6-connected; u is the in-plane step
// from the face towards that edge):
//   v + u background                  -> (v, u)          the surface turns around v
//   v + u label, v + u + d label      -> (v + u + d, -u) it turns into the corner
//   v + u label, v + u + d background -> (v + u, d)      it goes on flat
// The rule is symmetric (the partner's rule gives f back), so every edge has
// two faces. Each (face, corner) is then joined to its partner's same corner
// through the edges; a class of joined (face, corner)s is one vertex, the
// faces around it a single cycle: a vertex where two sheets touch becomes two.
// Where two sheets meet along a grid edge (four faces) but each end is one
// vertex (the sheets join around both ends), the two sheets would share the
// edge's end points, an edge of four triangles: each sheet gets a vertex of
// its own at the edge's midpoint, and its faces become polygons of 5 to 8
// points, fanned from their centre once smoothed.
#include "femesh/image/label_surface.hpp"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <algorithm>
#include <numeric>
#include <tuple>

#include "femesh/core/error.hpp"
#include "femesh/core/vtk_messages.hpp"
#include "femesh/surface/signed_volume.hpp"

namespace femesh {
namespace {

using Ijk = std::array<Index, 3>;

// dir = 2 * axis + (negative ? 1 : 0).
constexpr int dir_axis(int dir) { return dir / 2; }
constexpr int dir_sign(int dir) { return dir % 2 == 0 ? 1 : -1; }
constexpr int make_dir(int axis, int sign) { return 2 * axis + (sign > 0 ? 0 : 1); }

struct Face {
  Ijk voxel;
  int dir;
};

// The face's corners (grid corner (I, J, K) is the corner of voxels
// (I-1..I, J-1..J, K-1..K)), wound so that their right-hand normal is +d.
std::array<Ijk, 4> face_corners(const Face& f) {
  const int a = dir_axis(f.dir), b = (a + 1) % 3, c = (a + 2) % 3;
  static constexpr int kOffsets[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  std::array<Ijk, 4> out;
  for (int q = 0; q < 4; ++q) {
    const int s = dir_sign(f.dir) > 0 ? q : 3 - q;
    Ijk p = f.voxel;
    p[a] += dir_sign(f.dir) > 0 ? 1 : 0;
    p[b] += kOffsets[s][0];
    p[c] += kOffsets[s][1];
    out[q] = p;
  }
  return out;
}

class UnionFind {
 public:
  explicit UnionFind(size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::int64_t find(std::int64_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  void join(std::int64_t a, std::int64_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<std::int64_t> parent_;
};

struct Staircase {
  std::vector<Vec3> points;                 // continuous mask index of each vertex
  std::vector<std::array<Index, 4>> quads;  // the faces' corners, outward
  // Per face and edge q (corner q to q + 1): the vertex at the edge's midpoint, or -1.
  std::vector<std::array<Index, 4>> midpoints;
  std::int64_t split_vertices = 0;
  std::int64_t split_edges = 0;

  // Face f's points in order: corners, and midpoints where there are.
  void polygon(size_t f, std::vector<Index>& out) const {
    out.clear();
    for (int q = 0; q < 4; ++q) {
      out.push_back(quads[f][q]);
      if (midpoints[f][q] >= 0) out.push_back(midpoints[f][q]);
    }
  }
};

Staircase voxel_faces(const LabelMask& m) {
  auto inside = [&](const Ijk& v) { return m.inside[m.linear_index(v[0], v[1], v[2])] != 0; };
  auto step = [](Ijk v, int axis, int sign) {
    v[axis] += sign;
    return v;
  };
  std::vector<std::int64_t> keys;
  for (Index k = 1; k + 1 < m.dims[2]; ++k) {
    for (Index j = 1; j + 1 < m.dims[1]; ++j) {
      for (Index i = 1; i + 1 < m.dims[0]; ++i) {
        const std::int64_t v = m.linear_index(i, j, k);
        if (m.inside[v] == 0) continue;
        for (int dir = 0; dir < 6; ++dir) {
          if (!inside(step({i, j, k}, dir_axis(dir), dir_sign(dir)))) keys.push_back(v * 6 + dir);
        }
      }
    }
  }
  const std::int64_t nx = m.dims[0], nxy = nx * m.dims[1];
  auto face_of_key = [&](std::int64_t key) {
    const std::int64_t v = key / 6;
    return Face{{static_cast<Index>(v % nx), static_cast<Index>((v / nx) % m.dims[1]),
                 static_cast<Index>(v / nxy)},
                static_cast<int>(key % 6)};
  };
  auto face_index = [&](const Face& f) {
    const std::int64_t key = m.linear_index(f.voxel[0], f.voxel[1], f.voxel[2]) * 6 + f.dir;
    const auto it = std::lower_bound(keys.begin(), keys.end(), key);
    return static_cast<std::int64_t>(it - keys.begin());  // exists by the pairing rule
  };

  const auto num_faces = static_cast<std::int64_t>(keys.size());
  UnionFind corners(static_cast<size_t>(num_faces) * 4);
  // Per face and edge q: the paired face.
  std::vector<std::int64_t> partner(static_cast<size_t>(num_faces) * 4, -1);
  for (std::int64_t fi = 0; fi < num_faces; ++fi) {
    const Face f = face_of_key(keys[fi]);
    const std::array<Ijk, 4> fc = face_corners(f);
    const int a = dir_axis(f.dir), d_sign = dir_sign(f.dir);
    for (const int u_axis : {(a + 1) % 3, (a + 2) % 3}) {
      for (const int u_sign : {1, -1}) {
        const Ijk vu = step(f.voxel, u_axis, u_sign);
        Face g;
        if (!inside(vu)) {
          g = {f.voxel, make_dir(u_axis, u_sign)};
        } else if (const Ijk vud = step(vu, a, d_sign); inside(vud)) {
          g = {vud, make_dir(u_axis, -u_sign)};
        } else {
          g = {vu, f.dir};
        }
        const std::int64_t gi = face_index(g);
        const std::array<Ijk, 4> gc = face_corners(g);
        // The edge's two corners: those of f on the u side.
        const Index edge_coord = f.voxel[u_axis] + (u_sign > 0 ? 1 : 0);
        for (int q = 0; q < 4; ++q) {
          if (fc[q][u_axis] == edge_coord && fc[(q + 1) % 4][u_axis] == edge_coord) {
            partner[fi * 4 + q] = gi;
          }
          if (fc[q][u_axis] != edge_coord) continue;
          for (int r = 0; r < 4; ++r) {
            if (gc[r] == fc[q]) corners.join(fi * 4 + q, gi * 4 + r);
          }
        }
      }
    }
  }

  Staircase s;
  std::vector<Index> vertex_of_root(static_cast<size_t>(num_faces) * 4, -1);
  s.quads.resize(static_cast<size_t>(num_faces));
  std::vector<Ijk> corner_of_vertex;
  for (std::int64_t fi = 0; fi < num_faces; ++fi) {
    const std::array<Ijk, 4> fc = face_corners(face_of_key(keys[fi]));
    for (int q = 0; q < 4; ++q) {
      const std::int64_t root = corners.find(fi * 4 + q);
      if (vertex_of_root[root] < 0) {
        vertex_of_root[root] = static_cast<Index>(s.points.size());
        // Grid corner (I, J, K) is at continuous mask index (I, J, K) - 1/2.
        s.points.emplace_back(fc[q][0] - 0.5, fc[q][1] - 0.5, fc[q][2] - 0.5);
        corner_of_vertex.push_back(fc[q]);
      }
      s.quads[fi][q] = vertex_of_root[root];
    }
  }
  // Vertices beyond one per grid corner: where sheets touch.
  std::sort(corner_of_vertex.begin(), corner_of_vertex.end());
  const auto unique_corners =
      std::unique(corner_of_vertex.begin(), corner_of_vertex.end()) - corner_of_vertex.begin();
  s.split_vertices = static_cast<std::int64_t>(s.points.size()) - unique_corners;

  // Edges (as pairs of vertices) of more than two faces: give each pair of
  // faces a midpoint vertex of its own.
  struct FaceEdge {
    Index low, high;
    std::int64_t slot;  // face * 4 + q
  };
  std::vector<FaceEdge> edges;
  edges.reserve(static_cast<size_t>(num_faces) * 4);
  for (std::int64_t fi = 0; fi < num_faces; ++fi) {
    for (int q = 0; q < 4; ++q) {
      const Index a = s.quads[fi][q], b = s.quads[fi][(q + 1) % 4];
      edges.push_back({std::min(a, b), std::max(a, b), fi * 4 + q});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const FaceEdge& x, const FaceEdge& y) {
    return std::tie(x.low, x.high, x.slot) < std::tie(y.low, y.high, y.slot);
  });
  s.midpoints.assign(static_cast<size_t>(num_faces), {-1, -1, -1, -1});
  for (size_t first = 0, last; first < edges.size(); first = last) {
    last = first + 1;
    while (last < edges.size() && edges[last].low == edges[first].low &&
           edges[last].high == edges[first].high)
      ++last;
    if (last - first <= 2) continue;
    ++s.split_edges;
    const Vec3 middle = 0.5 * (s.points[edges[first].low] + s.points[edges[first].high]);
    for (size_t e = first; e < last; ++e) {
      const std::int64_t fi = edges[e].slot / 4;
      const int q = static_cast<int>(edges[e].slot % 4);
      if (s.midpoints[fi][q] >= 0) continue;
      const auto m = static_cast<Index>(s.points.size());
      s.points.push_back(middle);
      s.midpoints[fi][q] = m;
      // The partner's slot on the same edge.
      const std::int64_t gi = partner[fi * 4 + q];
      for (size_t o = first; o < last; ++o) {
        if (edges[o].slot / 4 == gi) s.midpoints[gi][edges[o].slot % 4] = m;
      }
    }
  }
  return s;
}

// Windowed-sinc smoothing of the quads' points (same points, same order).
void smooth_points(std::vector<Vec3>& points, const Staircase& stairs,
                   const LabelSurfaceOptions& options) {
  vtkNew<vtkPoints> vtk_points;
  vtk_points->SetDataTypeToDouble();
  vtk_points->SetNumberOfPoints(static_cast<vtkIdType>(points.size()));
  for (size_t p = 0; p < points.size(); ++p) {
    vtk_points->SetPoint(static_cast<vtkIdType>(p), points[p].data());
  }
  vtkNew<vtkCellArray> polys;
  const auto num_faces = static_cast<vtkIdType>(stairs.quads.size());
  polys->AllocateEstimate(num_faces, 4);
  std::vector<Index> polygon;
  std::vector<vtkIdType> ids;
  for (vtkIdType f = 0; f < num_faces; ++f) {
    stairs.polygon(static_cast<size_t>(f), polygon);
    ids.assign(polygon.begin(), polygon.end());
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(vtk_points);
  poly->SetPolys(polys);
  VtkMessages messages;
  vtkNew<vtkWindowedSincPolyDataFilter> smoother;
  messages.watch(smoother);
  smoother->SetInputData(poly);
  smoother->SetNumberOfIterations(options.smoothing_iterations);
  smoother->SetPassBand(options.pass_band);
  smoother->BoundarySmoothingOff();  // a closed surface has none
  smoother->FeatureEdgeSmoothingOff();
  smoother->NonManifoldSmoothingOn();
  smoother->NormalizeCoordinatesOn();  // the filter's advice for stability
  smoother->Update();
  vtkPoints* out = smoother->GetOutput()->GetPoints();
  if (messages.has_errors() || out == nullptr ||
      out->GetNumberOfPoints() != static_cast<vtkIdType>(points.size())) {
    throw InputError("label surface", "VTK's smoothing failed: " + messages.error_summary());
  }
  for (size_t p = 0; p < points.size(); ++p)
    out->GetPoint(static_cast<vtkIdType>(p), points[p].data());
}

}  // namespace

LabelSurface extract_label_surface(const CtImage& image, std::int32_t label,
                                   const LabelSurfaceOptions& options) {
  if (options.smoothing_iterations < 0) {
    throw InputError("label smoothing", "the number of iterations must be >= 0");
  }
  if (options.smoothing_iterations > 0 && !(options.pass_band > 0 && options.pass_band < 2)) {
    throw InputError("label smoothing", "the pass band must be in (0, 2)");
  }
  const LabelMask mask = make_label_mask(image, label, options.mask);
  Staircase stairs = voxel_faces(mask);

  LabelSurface out;
  LabelSurfaceReport& r = out.report;
  r.label = label;
  r.label_voxels = mask.label_voxels;
  r.num_components = mask.num_components;
  r.dropped_voxels = mask.dropped_voxels;
  r.filled_voxels = mask.filled_voxels;
  r.mask_voxels = mask.inside_voxels;
  r.mask_volume = static_cast<double>(mask.inside_voxels) * image.spacing.prod();
  r.num_faces = static_cast<std::int64_t>(stairs.quads.size());
  r.split_vertices = stairs.split_vertices;
  r.split_edges = stairs.split_edges;

  // Mask index -> image index -> LPS mm.
  const Vec3 first(mask.first[0], mask.first[1], mask.first[2]);
  for (Vec3& p : stairs.points) p = image.index_to_physical(p + first);
  if (options.smoothing_iterations > 0) smooth_points(stairs.points, stairs, options);

  // A left-handed index frame (det < 0) mirrors the outward winding.
  const bool mirrored = image.direction.determinant() < 0;
  TriangleSurface& s = out.surface;
  s.points = std::move(stairs.points);
  s.triangles.reserve(2 * stairs.quads.size());
  auto add = [&](Tri t) {
    if (mirrored) std::swap(t[1], t[2]);
    s.triangles.push_back(t);
  };
  std::vector<Index> polygon;
  for (size_t f = 0; f < stairs.quads.size(); ++f) {
    const auto& q = stairs.quads[f];
    stairs.polygon(f, polygon);
    if (polygon.size() > 4) {  // split edges: a fan from the centre
      Vec3 centre = Vec3::Zero();
      for (Index p : polygon) centre += s.points[p];
      const auto c = static_cast<Index>(s.points.size());
      s.points.push_back(centre / static_cast<double>(polygon.size()));
      for (size_t k = 0; k < polygon.size(); ++k)
        add({c, polygon[k], polygon[(k + 1) % polygon.size()]});
      continue;
    }
    const bool diagonal02 = (s.points[q[0]] - s.points[q[2]]).squaredNorm() <=
                            (s.points[q[1]] - s.points[q[3]]).squaredNorm();
    if (diagonal02) {
      add({q[0], q[1], q[2]});
      add({q[0], q[2], q[3]});
    } else {
      add({q[0], q[1], q[3]});
      add({q[1], q[2], q[3]});
    }
  }
  r.surface_volume = signed_volume(s);
  return out;
}

}  // namespace femesh
