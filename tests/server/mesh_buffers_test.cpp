// The binary buffers' pieces: boundary quads against the sorting reference
// (model/element_faces.hpp), empty and malformed meshes, buffer sizes.
#include "femesh/server/mesh_buffers.hpp"

#include <gtest/gtest.h>

#include "femesh/core/error.hpp"
#include "femesh/core/element_faces.hpp"
#include "support/structured_hex_grid.hpp"

namespace femesh {
namespace {

void expect_same_as_reference(const HexMesh& mesh) {
  const BoundaryQuads b = mesh_boundary_quads(mesh);
  const std::vector<ElementFace> reference = boundary_element_faces(mesh.hexes);
  ASSERT_EQ(b.quads.size(), reference.size());
  ASSERT_EQ(b.hex.size(), reference.size());
  for (std::size_t i = 0; i < reference.size(); ++i) {
    EXPECT_EQ(b.hex[i], reference[i].element);
    const Hex& hex = mesh.hexes[static_cast<std::size_t>(reference[i].element)];
    for (int c = 0; c < 4; ++c) {
      EXPECT_EQ(b.quads[i][c], hex[kFaceCorners[reference[i].face][c]]);
    }
  }
}

TEST(ServerMeshBuffers, BoundaryQuadsEqualTheSortingReference) {
  expect_same_as_reference(test::structured_hex_grid(1, 1, 1));
  expect_same_as_reference(test::structured_hex_grid(5, 3, 4, {.jitter = 0.2}));
  HexMesh m = test::structured_hex_grid(3, 3, 3);
  m.hexes.push_back(m.hexes[13]);  // a face shared 3 times, a hex duplicated
  expect_same_as_reference(m);
  EXPECT_EQ(mesh_boundary_quads(test::structured_hex_grid(4, 4, 4)).quads.size(), 6u * 16);
}

TEST(ServerMeshBuffers, EmptyAndMalformedMeshes) {
  EXPECT_TRUE(mesh_boundary_quads(HexMesh{}).quads.empty());
  HexMesh m = test::structured_hex_grid(1, 1, 1);
  m.hexes[0][3] = 99;
  EXPECT_THROW(mesh_boundary_quads(m), InputError);
}

TEST(ServerMeshBuffers, SizesAndHeaders) {
  const HexMesh m = test::structured_hex_grid(2, 1, 1);
  const BoundaryQuads b = mesh_boundary_quads(m);
  const std::string buffer = encode_mesh_buffer(m, b.quads, b.hex, true);
  EXPECT_EQ(buffer.size(), 32 + 4 * (3 * m.nodes.size() + 9 * m.hexes.size() + 5 * b.quads.size()));
  EXPECT_EQ(buffer.substr(0, 4), "FMSH");
  EXPECT_EQ(buffer_magic("FMSH"), 0x48534d46u);
  EXPECT_EQ(encode_quality_buffer({1.0, 2.0}, 2).size(), 32u + 8);
  EXPECT_EQ(encode_surface_buffer(TriangleSurface{}).size(), 32u);
}

}  // namespace
}  // namespace femesh
