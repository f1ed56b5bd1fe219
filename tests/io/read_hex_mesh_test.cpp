// Tests of read_hex_mesh: IA-FEMesh's meshes, VTK cell types, and bad input.
#include "femesh/io/read_hex_mesh.hpp"

#include <gtest/gtest.h>

#include <cstdio>

#include "femesh/core/error.hpp"
#include "io_test_support.hpp"

namespace femesh {
namespace {

using test::shared_mesh;
using test::TempDir;
using test::write_text;

std::string read_error(const std::filesystem::path& path) {
  try {
    read_hex_mesh(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(IoReadHexMesh, IafemeshFingerVtk) {
  const auto path = shared_mesh("iafemesh_finger_hex.vtk");
  FEMESH_SKIP_IF_MISSING(path);
  const HexMeshReadResult r = read_hex_mesh_with_report(path);
  EXPECT_EQ(r.mesh.num_hexes(), 980);
  EXPECT_EQ(r.mesh.num_nodes(), 1344);
  EXPECT_EQ(r.num_skipped_cells, 0);
  EXPECT_TRUE(r.mesh.node_on_surface.empty());
  EXPECT_NEAR(r.mesh.nodes[0][0], -5.87, 1e-6);  // float in the file
}

// The .inp beside the .vtk is a different (smaller) mesh: 882 hexes on 1232
// nodes, as meshio also reads it.
TEST(IoReadHexMesh, IafemeshFingerInp) {
  const auto path = shared_mesh("iafemesh_finger_hex.inp");
  FEMESH_SKIP_IF_MISSING(path);
  const HexMeshReadResult r = read_hex_mesh_with_report(path);
  EXPECT_EQ(r.mesh.num_hexes(), 882);
  EXPECT_EQ(r.mesh.num_nodes(), 1232);
  EXPECT_EQ(r.num_skipped_cells, 0);
  EXPECT_EQ(r.mesh.nodes[0], Vec3(-6.33286, 1.43994, 1.70266));
  EXPECT_EQ(r.mesh.hexes[0], (Hex{0, 1, 8, 7, 56, 57, 64, 63}));
}

TEST(IoReadHexMesh, IafemeshFullMeshVtk) {
  const auto path = shared_mesh("iafemesh_FullMesh.vtk");
  FEMESH_SKIP_IF_MISSING(path);
  const HexMesh m = read_hex_mesh(path);
  EXPECT_EQ(m.num_hexes(), 3500);
  EXPECT_EQ(m.num_nodes(), 4356);
}

// A legacy VTK grid with a hexahedron, a voxel (renumbered to hex order), a
// tetrahedron (skipped) and a quadratic hexahedron (its 8 corners).
TEST(IoReadHexMesh, LegacyVtkCellTypes) {
  std::string vtk =
      "# vtk DataFile Version 3.0\nmixed cells\nASCII\nDATASET UNSTRUCTURED_GRID\n"
      "POINTS 20 double\n"
      "0 0 0 1 0 0 1 1 0 0 1 0 0 0 1 1 0 1 1 1 1 0 1 1\n";
  for (int i = 8; i < 20; ++i) vtk += "0.5 0.5 0.5\n";
  vtk +=
      "CELLS 4 44\n"
      "8 0 1 2 3 4 5 6 7\n"
      "8 0 1 3 2 4 5 7 6\n"
      "4 0 1 3 4\n"
      "20 0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19\n"
      "CELL_TYPES 4\n12\n11\n10\n25\n"
      "CELL_DATA 4\nSCALARS block_id int 1\nLOOKUP_TABLE default\n3\n4\n5\n6\n"
      "POINT_DATA 20\nSCALARS on_surface unsigned_char 1\nLOOKUP_TABLE default\n";
  for (int i = 0; i < 20; ++i) vtk += i < 8 ? "1\n" : "0\n";
  TempDir dir;
  write_text(dir / "mixed.vtk", vtk);
  const HexMeshReadResult r = read_hex_mesh_with_report(dir / "mixed.vtk");
  ASSERT_EQ(r.mesh.num_hexes(), 3);
  EXPECT_EQ(r.num_skipped_cells, 1);
  const Hex expected = {0, 1, 2, 3, 4, 5, 6, 7};
  for (const Hex& h : r.mesh.hexes) EXPECT_EQ(h, expected);
  EXPECT_EQ(r.mesh.hex_block, (std::vector<Index>{3, 4, 6}));
  ASSERT_EQ(r.mesh.node_on_surface.size(), 20u);
  EXPECT_EQ(r.mesh.node_on_surface[0], 1);
  EXPECT_EQ(r.mesh.node_on_surface[19], 0);
}

TEST(IoReadHexMesh, BadInputNamesTheFile) {
  TempDir dir;
  EXPECT_NE(read_error(dir / "missing.vtu").find("missing.vtu: file does not exist"),
            std::string::npos);
  write_text(dir / "mesh.stl", "solid x\nendsolid x\n");
  EXPECT_NE(read_error(dir / "mesh.stl").find("mesh.stl: unknown mesh extension '.stl'"),
            std::string::npos);
  EXPECT_NE(read_error(dir.path()).find("is a directory"), std::string::npos);

  write_text(dir / "tets.vtk",
             "# vtk DataFile Version 3.0\ntets\nASCII\nDATASET UNSTRUCTURED_GRID\n"
             "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n10\n");
  EXPECT_NE(
      read_error(dir / "tets.vtk").find("tets.vtk: contains no hexahedra (1 other cells skipped)"),
      std::string::npos);

  write_text(dir / "poly.vtk",
             "# vtk DataFile Version 3.0\npoly\nASCII\nDATASET POLYDATA\nPOINTS 1 float\n0 0 0\n");
  EXPECT_NE(read_error(dir / "poly.vtk").find("poly.vtk: not a legacy VTK unstructured grid"),
            std::string::npos);
}

// Corrupt VTK files become InputErrors, and VTK prints nothing.
TEST(IoReadHexMesh, CorruptVtkFilesThrowWithoutPrinting) {
  TempDir dir;
  write_text(dir / "garbage.vtu", "this is not XML at all\n");
  write_text(dir / "truncated.vtu",
             "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\">\n"
             "<UnstructuredGrid><Piece NumberOfPoints=\"8\" NumberOfCells=\"1\">\n");
  write_text(dir / "garbage.vtk",
             "# vtk DataFile Version 3.0\nbad\nASCII\nDATASET UNSTRUCTURED_GRID\n"
             "POINTS 8 float\n0 0 0 1\n");
  for (const char* name : {"garbage.vtu", "truncated.vtu", "garbage.vtk"}) {
    testing::internal::CaptureStderr();
    testing::internal::CaptureStdout();
    const std::string message = read_error(dir / name);
    const std::string err = testing::internal::GetCapturedStderr();
    const std::string out = testing::internal::GetCapturedStdout();
    EXPECT_NE(message.find(name), std::string::npos) << name << ": '" << message << "'";
    EXPECT_EQ(err, "") << name;
    EXPECT_EQ(out, "") << name;
    std::printf("%s\n", message.c_str());
  }
}

}  // namespace
}  // namespace femesh
