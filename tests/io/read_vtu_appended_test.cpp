// Tests of the raw-appended .vtu reader: it takes femesh's and VTK's own
// files, gives what VTK's reader gives (the same file compressed is read by
// VTK, since the fast path leaves compressed files to it), and corrupt or
// truncated files never crash it nor yield a mesh with an index outside it.
#include "femesh/io/read_vtu_appended.hpp"

#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cstring>
#include <random>
#include <string>

#include "femesh/core/error.hpp"
#include "femesh/io/read_hex_mesh.hpp"
#include "femesh/io/vtu_appended_layout.hpp"
#include "femesh/io/write_vtu.hpp"
#include "io_test_support.hpp"

namespace femesh {
namespace {

using test::TempDir;

void expect_same(const HexMeshReadResult& a, const HexMeshReadResult& b) {
  EXPECT_EQ(a.num_skipped_cells, b.num_skipped_cells);
  ASSERT_EQ(a.mesh.nodes.size(), b.mesh.nodes.size());
  for (size_t i = 0; i < a.mesh.nodes.size(); ++i) EXPECT_EQ(a.mesh.nodes[i], b.mesh.nodes[i]);
  EXPECT_EQ(a.mesh.hexes, b.mesh.hexes);
  EXPECT_EQ(a.mesh.hex_block, b.mesh.hex_block);
  EXPECT_EQ(a.mesh.hex_ijk, b.mesh.hex_ijk);
  EXPECT_EQ(a.mesh.node_on_surface, b.mesh.node_on_surface);
}

// femesh's own .vtu (int32 ids, 64-bit headers, provenance arrays): the fast
// path reads it, and exactly as VTK reads the zlib-compressed copy.
TEST(IoReadVtuAppended, FemeshFileAsVtkReadsIt) {
  TempDir dir;
  const HexMesh m = test::perturbed_grid(5, 7);
  ASSERT_FALSE(m.hex_block.empty());
  ASSERT_FALSE(m.node_on_surface.empty());
  write_vtu(dir / "raw.vtu", m, nullptr, {.compression = VtuCompression::none});
  write_vtu(dir / "zlib.vtu", m, nullptr, {.compression = VtuCompression::zlib});
  const std::optional<HexMeshReadResult> fast = read_vtu_appended(dir / "raw.vtu");
  ASSERT_TRUE(fast.has_value());
  EXPECT_FALSE(read_vtu_appended(dir / "zlib.vtu").has_value());  // left to VTK
  const HexMeshReadResult by_vtk = read_hex_mesh_with_report(dir / "zlib.vtu");
  expect_same(*fast, by_vtk);
  expect_same(read_hex_mesh_with_report(dir / "raw.vtu"), by_vtk);
  EXPECT_EQ(fast->mesh.hexes, m.hexes);
  EXPECT_EQ(fast->mesh.hex_block, m.hex_block);
}

// A grid as VTK writes it by default (int64 ids, 32-bit headers, float32
// points) with a hexahedron, a voxel, a tetrahedron and a quadratic
// hexahedron, cell data block_id as double and point data on_surface as int.
void write_mixed(const std::filesystem::path& path, bool compress) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  const double corners[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (const auto& c : corners) points->InsertNextPoint(c);
  for (int i = 8; i < 20; ++i) points->InsertNextPoint(0.5 + 0.01 * i, 0.5, 0.5);
  vtkNew<vtkUnstructuredGrid> g;
  g->SetPoints(points);
  const vtkIdType hex[8] = {0, 1, 2, 3, 4, 5, 6, 7}, voxel[8] = {0, 1, 3, 2, 4, 5, 7, 6};
  const vtkIdType tet[4] = {0, 1, 3, 4};
  vtkIdType quadratic[20];
  for (vtkIdType i = 0; i < 20; ++i) quadratic[i] = (i + 3) % 20;
  g->InsertNextCell(VTK_HEXAHEDRON, 8, hex);
  g->InsertNextCell(VTK_VOXEL, 8, voxel);
  g->InsertNextCell(VTK_TETRA, 4, tet);
  g->InsertNextCell(VTK_QUADRATIC_HEXAHEDRON, 20, quadratic);
  vtkNew<vtkDoubleArray> block;
  block->SetName("block_id");
  for (double b : {3.0, 4.2, 5.0, 6.7}) block->InsertNextValue(b);
  g->GetCellData()->AddArray(block);
  vtkNew<vtkIntArray> on_surface;
  on_surface->SetName("on_surface");
  for (int i = 0; i < 20; ++i) on_surface->InsertNextValue(i % 3 == 0 ? 2 : 0);
  g->GetPointData()->AddArray(on_surface);
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetFileName(path.c_str());
  w->SetInputData(g);
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  if (compress) {
    w->SetCompressorTypeToZLib();
  } else {
    w->SetCompressorTypeToNone();
  }
  ASSERT_EQ(w->Write(), 1);
}

TEST(IoReadVtuAppended, VtkFileWithMixedCellsAsVtkReadsIt) {
  TempDir dir;
  write_mixed(dir / "raw.vtu", false);
  write_mixed(dir / "zlib.vtu", true);
  const std::optional<HexMeshReadResult> fast = read_vtu_appended(dir / "raw.vtu");
  ASSERT_TRUE(fast.has_value());
  const HexMeshReadResult by_vtk = read_hex_mesh_with_report(dir / "zlib.vtu");
  expect_same(*fast, by_vtk);
  ASSERT_EQ(fast->mesh.hexes.size(), 3u);
  EXPECT_EQ(fast->num_skipped_cells, 1);
  EXPECT_EQ(fast->mesh.hexes[1], fast->mesh.hexes[0]);  // the voxel renumbered
  EXPECT_EQ(fast->mesh.hexes[2], (Hex{3, 4, 5, 6, 7, 8, 9, 10}));
  EXPECT_EQ(fast->mesh.hex_block, (std::vector<Index>{3, 4, 7}));
  EXPECT_EQ(fast->mesh.node_on_surface[3], 1);
  EXPECT_EQ(fast->mesh.node_on_surface[4], 0);
}

TEST(IoReadVtuAppended, OtherLayoutsAreLeftToVtk) {
  const std::string head =
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n<UnstructuredGrid>\n";
  const std::string piece = "<Piece NumberOfPoints=\"8\" NumberOfCells=\"1\">\n";
  const std::string arrays =
      "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\" "
      "offset=\"0\"/></Points>\n<Cells>\n"
      "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"appended\" offset=\"200\"/>\n"
      "<DataArray type=\"Int32\" Name=\"offsets\" format=\"appended\" offset=\"240\"/>\n"
      "<DataArray type=\"UInt8\" Name=\"types\" format=\"appended\" offset=\"260\"/>\n"
      "</Cells>\n</Piece>\n";
  const std::string tail = "</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n _";
  const auto good = parse_vtu_appended_layout(head + piece + arrays + tail);
  ASSERT_TRUE(good.has_value());
  EXPECT_TRUE(good->header_uint64);
  EXPECT_EQ(good->num_points, 8);
  EXPECT_EQ(good->connectivity.offset, 200u);
  EXPECT_EQ(good->types.type, VtuScalar::uint8);
  EXPECT_EQ(good->data_start, (head + piece + arrays + tail).size());

  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = head + piece + arrays + tail;
    s.replace(s.find(from), from.size(), to);
    return parse_vtu_appended_layout(s);
  };
  EXPECT_FALSE(replaced("LittleEndian", "BigEndian"));
  EXPECT_FALSE(replaced("header_type", "compressor=\"vtkZLibDataCompressor\" header_type"));
  EXPECT_FALSE(replaced("encoding=\"raw\"", "encoding=\"base64\""));
  EXPECT_FALSE(
      replaced("format=\"appended\" offset=\"0\"/>", "format=\"ascii\">0 0 0</DataArray>"));
  EXPECT_FALSE(replaced("</Piece>\n", "</Piece>\n" + piece + "</Piece>\n"));  // two pieces
  EXPECT_FALSE(replaced("<Cells>", "<!-- a comment --><Cells>"));
  EXPECT_FALSE(replaced("NumberOfCells=\"1\"", "NumberOfCells=\"1x\""));
  EXPECT_FALSE(replaced("UnstructuredGrid\" version", "PolyData\" version"));
  EXPECT_FALSE(replaced(" _", ""));  // no appended data
}

// Every truncation of a file, and every file with one byte of its appended
// data or XML changed, is read (by the fast path or VTK) into a mesh whose
// indices lie inside it, or refused with an InputError naming the file.
TEST(IoReadVtuAppended, TruncatedOrCorruptFilesAreRefusedOrReadSoundly) {
  TempDir dir;
  const HexMesh m = test::perturbed_grid(2, 3);
  write_vtu(dir / "m.vtu", m);
  const std::string bytes = test::read_text(dir / "m.vtu");
  const size_t data_start = bytes.find("_", bytes.find("<AppendedData")) + 1;
  auto check = [&](const std::string& content, const std::string& what) {
    const auto path = dir / "bad.vtu";
    test::write_text(path, content);
    testing::internal::CaptureStderr();
    try {
      const HexMeshReadResult r = read_hex_mesh_with_report(path);
      for (const Hex& h : r.mesh.hexes)
        for (Index n : h) ASSERT_TRUE(n >= 0 && n < r.mesh.num_nodes()) << what;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("bad.vtu"), std::string::npos) << what;
    }
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "") << what;
  };
  for (size_t n = 0; n < bytes.size(); n += 1 + n / 16) {
    check(bytes.substr(0, n), "truncated at " + std::to_string(n));
  }
  std::mt19937 rng(5);
  std::uniform_int_distribution<size_t> anywhere(0, bytes.size() - 1);
  std::uniform_int_distribution<int> any_byte(0, 255);
  for (int trial = 0; trial < 300; ++trial) {
    std::string s = bytes;
    // Half the changes in the appended data's first kilobytes (headers, ids).
    const size_t at = trial % 2 == 0
                          ? anywhere(rng)
                          : std::min(bytes.size() - 1, data_start + anywhere(rng) % 2048);
    s[at] = static_cast<char>(any_byte(rng));
    check(s, "byte " + std::to_string(at) + " changed");
  }
}

TEST(IoReadVtuAppended, PointOutsideIsAnError) {
  TempDir dir;
  HexMesh m = test::perturbed_grid(1, 1);
  write_vtu(dir / "m.vtu", m);
  std::string bytes = test::read_text(dir / "m.vtu");
  const auto layout = parse_vtu_appended_layout(bytes);
  ASSERT_TRUE(layout.has_value());
  ASSERT_EQ(layout->connectivity.type, VtuScalar::int32);
  const size_t ids = layout->data_start + layout->connectivity.offset + 8;  // after its header
  const Index outside = 99;
  std::memcpy(bytes.data() + ids + 4 * 5, &outside, sizeof(outside));
  test::write_text(dir / "m.vtu", bytes);
  try {
    read_hex_mesh(dir / "m.vtu");
    FAIL() << "read a point outside";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cell 0 refers to point 99 outside the 8 points"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace femesh
