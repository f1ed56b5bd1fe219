// Tests of write_vtu: round trip through read_hex_mesh, the arrays VTK and
// meshio see, every compression, and atomic failure without printing.
#include "femesh/io/write_vtu.hpp"

#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "femesh/core/error.hpp"
#include "femesh/io/read_hex_mesh.hpp"
#include "io_test_support.hpp"

namespace femesh {
namespace {

using test::perturbed_grid;
using test::TempDir;

TEST(IoWriteVtu, RoundTripIsExact) {
  for (VtuCompression c : {VtuCompression::zlib, VtuCompression::none, VtuCompression::lz4}) {
    TempDir dir;
    const HexMesh m = perturbed_grid(5, 11, 0.01, Vec3(0.1, -0.2, 0.3));
    const HexQuality q = compute_hex_quality(m.nodes, m.hexes);
    write_vtu(dir / "m.vtu", m, &q, {.compression = c});
    const HexMesh back = read_hex_mesh(dir / "m.vtu");
    EXPECT_EQ(back.nodes, m.nodes);
    EXPECT_EQ(back.hexes, m.hexes);
    EXPECT_EQ(back.node_on_surface, m.node_on_surface);
    EXPECT_EQ(back.hex_block, m.hex_block);
    EXPECT_EQ(back.hex_ijk, m.hex_ijk);
  }
}

TEST(IoWriteVtu, WithoutProvenanceOrQuality) {
  TempDir dir;
  HexMesh m = perturbed_grid(2, 1);
  m.node_on_surface.clear();
  m.hex_block.clear();
  m.hex_ijk.clear();
  write_vtu(dir / "m.vtu", m);
  const HexMesh back = read_hex_mesh(dir / "m.vtu");
  EXPECT_EQ(back.hexes, m.hexes);
  EXPECT_TRUE(back.node_on_surface.empty());
  EXPECT_TRUE(back.hex_block.empty());
  EXPECT_TRUE(back.hex_ijk.empty());
}

TEST(IoWriteVtu, ArraysAsVtkSeesThem) {
  TempDir dir;
  const HexMesh m = perturbed_grid(3, 2);
  const HexQuality q = compute_hex_quality(m.nodes, m.hexes);
  write_vtu(dir / "m.vtu", m, &q);
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((dir / "m.vtu").c_str());
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  ASSERT_EQ(g->GetNumberOfCells(), 27);
  for (HexMetric metric : kHexMetrics) {
    const std::string name(metric_name(metric));
    vtkDataArray* a = g->GetCellData()->GetArray(name.c_str());
    ASSERT_NE(a, nullptr) << name;
    EXPECT_EQ(a->GetDataType(), VTK_DOUBLE);
    for (vtkIdType h = 0; h < 27; ++h)
      EXPECT_EQ(a->GetComponent(h, 0), q[metric][static_cast<size_t>(h)]);
  }
  vtkDataArray* det = g->GetCellData()->GetArray("min_corner_det");
  ASSERT_NE(det, nullptr);
  EXPECT_EQ(det->GetComponent(5, 0), q.min_corner_det[5]);
  vtkDataArray* bound = g->GetCellData()->GetArray("min_jacobian_bound");
  ASSERT_NE(bound, nullptr);
  EXPECT_EQ(bound->GetDataType(), VTK_DOUBLE);
  for (vtkIdType h = 0; h < 27; ++h)
    EXPECT_EQ(bound->GetComponent(h, 0), q.min_jacobian_bound[static_cast<size_t>(h)]);
  // Every metric, the two determinants and the two block arrays: nothing else.
  EXPECT_EQ(g->GetCellData()->GetNumberOfArrays(), static_cast<int>(kHexMetrics.size()) + 4);
  vtkDataArray* block = g->GetCellData()->GetArray("block_id");
  ASSERT_NE(block, nullptr);
  EXPECT_EQ(block->GetDataType(), VTK_INT);
  vtkDataArray* surface = g->GetPointData()->GetArray("on_surface");
  ASSERT_NE(surface, nullptr);
  EXPECT_EQ(surface->GetDataType(), VTK_UNSIGNED_CHAR);
  EXPECT_EQ(g->GetCellType(0), VTK_HEXAHEDRON);
}

TEST(IoWriteVtu, ExtraCellAndPointArrays) {
  TempDir dir;
  const HexMesh m = perturbed_grid(2, 1);  // 8 hexes, 27 nodes
  std::vector<double> density(8);
  std::vector<std::int32_t> material(8), flags(27);
  for (size_t h = 0; h < 8; ++h) {
    density[h] = 0.25 * static_cast<double>(h);
    material[h] = static_cast<std::int32_t>(h % 3);
  }
  for (size_t n = 0; n < 27; ++n) flags[n] = n % 2 == 0 ? 1 : 0;
  VtuWriteOptions options;
  options.cell_arrays = {{"density", 1, &density}, {"material_id", 1, &material}};
  options.point_arrays = {{"nset_fixed", 1, &flags}};
  write_vtu(dir / "m.vtu", m, nullptr, options);
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName((dir / "m.vtu").c_str());
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  vtkDataArray* d = g->GetCellData()->GetArray("density");
  vtkDataArray* id = g->GetCellData()->GetArray("material_id");
  vtkDataArray* f = g->GetPointData()->GetArray("nset_fixed");
  ASSERT_NE(d, nullptr);
  ASSERT_NE(id, nullptr);
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(d->GetDataType(), VTK_DOUBLE);
  EXPECT_EQ(id->GetDataType(), VTK_INT);
  for (vtkIdType h = 0; h < 8; ++h) {
    EXPECT_EQ(d->GetComponent(h, 0), density[static_cast<size_t>(h)]);
    EXPECT_EQ(id->GetComponent(h, 0), material[static_cast<size_t>(h)]);
  }
  for (vtkIdType n = 0; n < 27; ++n) EXPECT_EQ(f->GetComponent(n, 0), flags[static_cast<size_t>(n)]);
}

TEST(IoWriteVtu, BadExtraArraysThrowAndLeaveNoFile) {
  TempDir dir;
  const HexMesh m = perturbed_grid(2, 1);
  std::vector<double> short_array(7);
  VtuWriteOptions options;
  options.cell_arrays = {{"density", 1, &short_array}};
  EXPECT_THROW(write_vtu(dir / "m.vtu", m, nullptr, options), InputError);
  std::vector<std::int32_t> ids(8);
  options.cell_arrays = {{"block_id", 1, &ids}};  // the built-in name
  EXPECT_THROW(write_vtu(dir / "m.vtu", m, nullptr, options), InputError);
  options.cell_arrays = {{"", 1, &ids}};
  EXPECT_THROW(write_vtu(dir / "m.vtu", m, nullptr, options), InputError);
  EXPECT_EQ(dir.num_entries(), 0u);
}

TEST(IoWriteVtu, MeshioReadsIt) {
  if (!test::have_meshio()) GTEST_SKIP() << "python3 with meshio not available";
  TempDir dir;
  const HexMesh m = perturbed_grid(3, 4);
  const HexQuality q = compute_hex_quality(m.nodes, m.hexes);
  for (VtuCompression c : {VtuCompression::zlib, VtuCompression::none}) {
    write_vtu(dir / "m.vtu", m, &q, {.compression = c});
    std::string out;
    const int status = test::run_python(
        "import meshio\n"
        "m = meshio.read('" +
            (dir / "m.vtu").string() +
            "')\n"
            "assert m.points.shape == (64, 3)\n"
            "assert m.cells[0].type == 'hexahedron' and m.cells[0].data.shape == (27, 8)\n"
            "assert list(m.cells[0].data[0]) == [0, 1, 5, 4, 16, 17, 21, 20]\n"
            "names = sorted(m.cell_data)\n"
            "for n in ['volume', 'jacobian', 'scaled_jacobian', 'edge_ratio',\n"
            "          'max_aspect_frobenius', 'mean_aspect_frobenius', 'skew', 'taper',\n"
            "          'oddy', 'distortion', 'relative_size_squared', 'min_corner_det',\n"
            "          'min_jacobian_bound', 'block_id', 'block_ijk']:\n"
            "    assert n in names, (n, names)\n"
            "assert 'on_surface' in m.point_data, list(m.point_data)\n"
            "assert int(m.point_data['on_surface'].sum()) == 56\n"
            "print('ok')\n",
        out);
    EXPECT_EQ(status, 0) << out;
  }
}

TEST(IoWriteVtu, UnwritablePathThrowsAndLeavesNoFile) {
  TempDir dir;
  const HexMesh m = perturbed_grid(1, 1);
  EXPECT_THROW(write_vtu(dir / "no-such-dir" / "m.vtu", m), InputError);
  // The directory check passes but VTK cannot open the file: its error becomes
  // an InputError and nothing is printed.
  testing::internal::CaptureStderr();
  std::string message;
  try {
    write_vtu(dir / (std::string(300, 'x') + ".vtu"), m);
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_NE(message.find("VTK could not write the file"), std::string::npos) << message;
  EXPECT_EQ(dir.num_entries(), 0u);
}

TEST(IoWriteVtu, MismatchedArraysThrow) {
  TempDir dir;
  HexMesh m = perturbed_grid(2, 1);
  HexQuality q = compute_hex_quality(m.nodes, m.hexes);
  q.min_corner_det.pop_back();
  EXPECT_THROW(write_vtu(dir / "m.vtu", m, &q), InputError);
  q = compute_hex_quality(m.nodes, m.hexes);
  q.min_jacobian_bound.pop_back();
  EXPECT_THROW(write_vtu(dir / "m.vtu", m, &q), InputError);
  m.hex_block.pop_back();
  EXPECT_THROW(write_vtu(dir / "m.vtu", m), InputError);
  EXPECT_EQ(dir.num_entries(), 0u);
}

}  // namespace
}  // namespace femesh
