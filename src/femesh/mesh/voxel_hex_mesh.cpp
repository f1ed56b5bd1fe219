#include "femesh/mesh/voxel_hex_mesh.hpp"

#include "femesh/core/element_faces.hpp"

namespace femesh {

HexMesh voxel_hex_mesh(const OverlayGrid& g, const std::vector<std::uint8_t>& keep) {
  const std::int64_t ni = g.cells[0] + 1, nj = g.cells[1] + 1, nk = g.cells[2] + 1;
  auto grid_node = [&](Index i, Index j, Index k) { return i + ni * (j + nj * std::int64_t(k)); };
  std::vector<Index> number(static_cast<size_t>(ni * nj * nk), -1);
  HexMesh mesh;
  for (Index k = 0; k < g.cells[2]; ++k)
    for (Index j = 0; j < g.cells[1]; ++j)
      for (Index i = 0; i < g.cells[0]; ++i) {
        if (!keep[static_cast<size_t>(g.cell(i, j, k))]) continue;
        for (int c = 0; c < 8; ++c) {
          // VTK order: bottom 0-1-2-3 counter-clockwise, then the top.
          const Index di = (c == 1 || c == 2 || c == 5 || c == 6),
                      dj = (c == 2 || c == 3 || c == 6 || c == 7), dk = c >= 4;
          number[static_cast<size_t>(grid_node(i + di, j + dj, k + dk))] = 0;
        }
      }
  Index next = 0;
  for (Index k = 0; k < nk; ++k)
    for (Index j = 0; j < nj; ++j)
      for (Index i = 0; i < ni; ++i) {
        Index& n = number[static_cast<size_t>(grid_node(i, j, k))];
        if (n < 0) continue;
        n = next++;
        mesh.nodes.push_back(g.node_point(i, j, k));
      }
  for (Index k = 0; k < g.cells[2]; ++k)
    for (Index j = 0; j < g.cells[1]; ++j)
      for (Index i = 0; i < g.cells[0]; ++i) {
        if (!keep[static_cast<size_t>(g.cell(i, j, k))]) continue;
        Hex h;
        for (int c = 0; c < 8; ++c) {
          const Index di = (c == 1 || c == 2 || c == 5 || c == 6),
                      dj = (c == 2 || c == 3 || c == 6 || c == 7), dk = c >= 4;
          h[c] = number[static_cast<size_t>(grid_node(i + di, j + dj, k + dk))];
        }
        mesh.hexes.push_back(h);
        mesh.hex_block.push_back(0);
        mesh.hex_ijk.push_back({i, j, k});
      }
  mesh.node_on_surface.assign(mesh.nodes.size(), 0);
  for (const auto& q : boundary_quads(mesh.hexes))
    for (Index n : q) mesh.node_on_surface[n] = 1;
  return mesh;
}

std::vector<std::array<Index, 4>> boundary_quads(const std::vector<Hex>& hexes) {
  std::vector<std::array<Index, 4>> quads;
  for (const ElementFace& f : boundary_element_faces(hexes)) {
    const Hex& h = hexes[f.element];
    std::array<Index, 4> q;
    for (int c = 0; c < 4; ++c) q[c] = h[kFaceCorners[f.face][c]];
    quads.push_back(q);
  }
  return quads;
}

}  // namespace femesh
