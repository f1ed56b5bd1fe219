#include "femesh/surface/read_surface.hpp"

#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkOBJWriter.h>
#include <vtkPLYWriter.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkSTLWriter.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridWriter.h>
#include <vtkXMLPolyDataWriter.h>

#include <fstream>
#include <functional>
#include <limits>

#include "femesh/core/error.hpp"
#include "femesh/surface/diagnose_surface.hpp"
#include "surface_test_util.hpp"

namespace femesh {
namespace {

using testing_util::make_cube;
using testing_util::shared_data;
using testing_util::TempDir;

vtkNew<vtkPolyData> to_polydata(const TriangleSurface& s) {
  vtkNew<vtkPolyData> data;
  vtkNew<vtkPoints> points;
  for (const auto& p : s.points) points->InsertNextPoint(p.data());
  vtkNew<vtkCellArray> cells;
  for (const auto& t : s.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    cells->InsertNextCell(3, ids);
  }
  data->SetPoints(points);
  data->SetPolys(cells);
  return data;
}

template <class Writer>
void write_with(const std::filesystem::path& path, vtkDataObject* data,
                const std::function<void(Writer*)>& configure = {}) {
  vtkNew<Writer> writer;
  writer->SetFileName(path.string().c_str());
  writer->SetInputData(data);
  if (configure) configure(writer);
  ASSERT_EQ(writer->Write(), 1) << path;
}

void expect_unit_cube(const LoadedSurface& loaded, double scale = 1.0) {
  EXPECT_EQ(loaded.surface.num_points(), 8);
  EXPECT_EQ(loaded.surface.num_triangles(), 12);
  const SurfaceDiagnosis d = diagnose_surface(loaded.surface);
  EXPECT_TRUE(d.closed());
  EXPECT_TRUE(d.manifold());
  EXPECT_TRUE(d.orientation_consistent);
  EXPECT_NEAR(d.signed_volume, scale * scale * scale, 1e-6 * scale * scale * scale);
}

// The InputError thrown by f, whose message must name `path`.
template <class F>
std::string error_of(const std::filesystem::path& path, F&& f) {
  ::testing::internal::CaptureStderr();
  std::string message;
  try {
    f();
    ADD_FAILURE() << "no InputError for " << path;
  } catch (const InputError& e) {
    message = e.what();
    EXPECT_EQ(e.where(), path.string());
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << "the library printed";
  return message;
}

std::string read_error(const std::filesystem::path& path) {
  return error_of(path, [&] { read_surface(path); });
}

// Writes the unit cube to `name` with Writer's defaults, reads it back, checks it.
template <class Writer>
void expect_cube_read_back(const std::string& name) {
  TempDir dir;
  const auto path = dir.file(name);
  write_with<Writer>(path, to_polydata(make_cube()));
  expect_unit_cube(read_surface(path));
}

// The unit cube as a binary STL `name` in `dir`.
std::filesystem::path write_binary_cube_stl(const TempDir& dir, const std::string& name) {
  const auto path = dir.file(name);
  write_with<vtkSTLWriter>(path, to_polydata(make_cube()),
                           [](vtkSTLWriter* w) { w->SetFileTypeToBinary(); });
  return path;
}

// The error of reading a file `name` that holds `content`.
std::string file_error(const std::string& name, const std::string& content) {
  TempDir dir;
  const auto path = dir.file(name);
  std::ofstream(path, std::ios::binary) << content;
  return read_error(path);
}

// The error of reading `surface` written as the VTK XML polydata file `name`.
std::string vtp_error(const std::string& name, const TriangleSurface& surface) {
  TempDir dir;
  const auto path = dir.file(name);
  write_with<vtkXMLPolyDataWriter>(path, to_polydata(surface));
  return read_error(path);
}

// ---- formats ---------------------------------------------------------------

TEST(SurfaceRead, StlAscii) {
  TempDir dir;
  const auto path = dir.file("cube.stl");
  write_with<vtkSTLWriter>(path, to_polydata(make_cube()),
                           [](vtkSTLWriter* w) { w->SetFileTypeToASCII(); });
  const LoadedSurface loaded = read_surface(path);
  expect_unit_cube(loaded);
  EXPECT_EQ(loaded.clean.num_input_points, 36);  // STL repeats corners: welded here
  EXPECT_EQ(loaded.clean.num_welded_points, 28);
}

TEST(SurfaceRead, StlBinaryWithUpperCaseExtensionAndScale) {
  TempDir dir;
  const auto path = dir.file("CUBE.STL");
  write_with<vtkSTLWriter>(path, to_polydata(make_cube()),
                           [](vtkSTLWriter* w) { w->SetFileTypeToBinary(); });
  expect_unit_cube(read_surface(path, {.scale = 1000.0}), 1000.0);
}

TEST(SurfaceRead, BinaryStlWhoseHeaderStartsWithSolid) {
  TempDir dir;
  const auto path = dir.file("solid.stl");
  write_with<vtkSTLWriter>(path, to_polydata(make_cube()), [](vtkSTLWriter* w) {
    w->SetFileTypeToBinary();
    w->SetHeader("solid cube written as binary");
  });
  expect_unit_cube(read_surface(path));
}

TEST(SurfaceRead, Obj) { expect_cube_read_back<vtkOBJWriter>("cube.obj"); }

TEST(SurfaceRead, Ply) { expect_cube_read_back<vtkPLYWriter>("cube.ply"); }

TEST(SurfaceRead, LegacyVtkPolyData) { expect_cube_read_back<vtkPolyDataWriter>("cube.vtk"); }

TEST(SurfaceRead, LegacyVtkUnstructuredGridOfTrianglesAndQuads) {
  TempDir dir;
  const auto path = dir.file("cube_grid.vtk");
  const TriangleSurface cube = make_cube();
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  for (const auto& p : cube.points) points->InsertNextPoint(p.data());
  grid->SetPoints(points);
  // The first face as a quad, the others as triangles.
  const vtkIdType quad[4] = {cube.triangles[0][0], cube.triangles[0][1], cube.triangles[0][2],
                             cube.triangles[1][2]};
  grid->InsertNextCell(VTK_QUAD, 4, quad);
  for (std::size_t t = 2; t < cube.triangles.size(); ++t) {
    const vtkIdType ids[3] = {cube.triangles[t][0], cube.triangles[t][1], cube.triangles[t][2]};
    grid->InsertNextCell(VTK_TRIANGLE, 3, ids);
  }
  write_with<vtkUnstructuredGridWriter>(
      path, grid, [](vtkUnstructuredGridWriter* w) { w->SetFileTypeToBinary(); });
  const LoadedSurface loaded = read_surface(path);
  expect_unit_cube(loaded);
  EXPECT_EQ(loaded.clean.num_split_polygons, 1);
}

TEST(SurfaceRead, Vtp) { expect_cube_read_back<vtkXMLPolyDataWriter>("cube.vtp"); }

// ---- shared files ------------------------------------------------------------

TEST(SurfaceRead, SharedPhalanxCleansToClosedManifoldSurface) {
  const auto path = shared_data("surfaces/phalanx_index_proximal.vtp");
  FEMESH_SKIP_IF_MISSING(path);
  const LoadedSurface loaded = read_surface(path);
  EXPECT_EQ(loaded.clean.num_input_cells, 5178);
  EXPECT_EQ(loaded.clean.num_welded_points, 28);
  EXPECT_EQ(loaded.clean.num_dropped_triangles, 56);
  const SurfaceDiagnosis d = diagnose_surface(loaded.surface);
  EXPECT_TRUE(d.closed());
  EXPECT_TRUE(d.manifold());
  EXPECT_TRUE(d.orientation_consistent);
  EXPECT_FALSE(d.inside_out);
  EXPECT_EQ(d.num_components, 1);
  EXPECT_EQ(d.euler_characteristic, 2);  // genus 0
  EXPECT_EQ(d.num_degenerate_triangles, 0);
  EXPECT_TRUE(d.defects().empty()) << d.defects().front();
  EXPECT_EQ(d.units_guess, "m");
}

TEST(SurfaceRead, SharedLunateQuadsAreSplit) {
  const auto path = shared_data("surfaces/lunate.vtp");
  FEMESH_SKIP_IF_MISSING(path);
  const LoadedSurface loaded = read_surface(path);
  EXPECT_EQ(loaded.clean.num_split_polygons, 32);
  const SurfaceDiagnosis d = diagnose_surface(loaded.surface);
  EXPECT_TRUE(d.closed());
  EXPECT_TRUE(d.manifold());
  EXPECT_TRUE(d.orientation_consistent);
}

TEST(SurfaceRead, SharedOpenPhalanxHasOneThreeEdgeHole) {
  const auto path = shared_data("surfaces/phalanx_index_proximal_lowres_open.vtp");
  FEMESH_SKIP_IF_MISSING(path);
  const SurfaceDiagnosis d = diagnose_surface(read_surface(path).surface);
  EXPECT_FALSE(d.closed());
  EXPECT_EQ(d.num_boundary_edges, 3);
  EXPECT_EQ(d.num_boundary_loops, 1);
  ASSERT_FALSE(d.defects().empty());
  EXPECT_EQ(d.defects().front(), "open surface: 3 boundary edges in 1 loop");
}

TEST(SurfaceRead, SharedUnstructuredGridOfTriangles) {
  const auto path = shared_data("surfaces/iafemesh_surface2.vtk");
  FEMESH_SKIP_IF_MISSING(path);
  const LoadedSurface loaded = read_surface(path);
  EXPECT_EQ(loaded.clean.num_input_cells, 53829);
  EXPECT_GT(loaded.surface.num_triangles(), 53000);
  EXPECT_EQ(diagnose_surface(loaded.surface).units_guess, "mm");
}

TEST(SurfaceRead, SharedBinaryStlFemur) {
  const auto path = shared_data("surfaces/ct_femur_right.stl");
  FEMESH_SKIP_IF_MISSING(path);
  const LoadedSurface loaded = read_surface(path);
  EXPECT_EQ(loaded.clean.num_input_cells, 14964);
  const SurfaceDiagnosis d = diagnose_surface(loaded.surface);
  EXPECT_TRUE(d.closed());
  EXPECT_TRUE(d.manifold());
}

TEST(SurfaceRead, SharedFemurScaledToMillimetres) {
  const auto path = shared_data("surfaces/femur_r.vtp");
  FEMESH_SKIP_IF_MISSING(path);
  const SurfaceDiagnosis metres = diagnose_surface(read_surface(path).surface);
  const SurfaceDiagnosis mm = diagnose_surface(read_surface(path, {.scale = 1000.0}).surface);
  EXPECT_EQ(metres.units_guess, "m");
  EXPECT_EQ(mm.units_guess, "mm");
  EXPECT_TRUE(mm.closed());
  EXPECT_NEAR(mm.enclosed_volume, 1e9 * metres.enclosed_volume, 1e-6 * mm.enclosed_volume);
}

// ---- bad input -------------------------------------------------------------

TEST(SurfaceReadError, MissingFile) {
  TempDir dir;
  const auto path = dir.file("absent.stl");
  EXPECT_NE(read_error(path).find("no such file"), std::string::npos);
}

TEST(SurfaceReadError, UnknownExtensionListsTheSupportedOnes) {
  const std::string message = file_error("cube.xyz", "1 2 3\n");
  EXPECT_NE(message.find(".xyz"), std::string::npos) << message;
  EXPECT_NE(message.find(".stl, .obj, .ply, .vtk, .vtp"), std::string::npos) << message;
}

TEST(SurfaceReadError, TruncatedBinaryStl) {
  TempDir dir;
  const auto path = write_binary_cube_stl(dir, "truncated.stl");
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 30);
  const std::string message = read_error(path);
  EXPECT_NE(message.find("12 triangles"), std::string::npos) << message;
}

TEST(SurfaceReadError, CorruptStlCount) {
  TempDir dir;
  const auto path = write_binary_cube_stl(dir, "count.stl");
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(80);
    const unsigned char count[4] = {0x10, 0x27, 0, 0};  // 10000
    f.write(reinterpret_cast<const char*>(count), 4);
  }
  const std::string message = read_error(path);
  EXPECT_NE(message.find("10000 triangles"), std::string::npos) << message;
}

TEST(SurfaceReadError, TooShortForAnStl) { file_error("short.stl", "\x01\x02\x03"); }

TEST(SurfaceReadError, NanCoordinateInAsciiStl) {
  file_error("nan.stl",
             "solid bad\n"
             " facet normal 0 0 1\n  outer loop\n"
             "   vertex 0 0 0\n   vertex 1 0 0\n   vertex nan 1 0\n"
             "  endloop\n endfacet\n"
             "endsolid bad\n");
}

TEST(SurfaceReadError, InfiniteCoordinateInVtp) {
  TriangleSurface cube = make_cube();
  cube.points[3].x() = std::numeric_limits<double>::infinity();
  const std::string message = vtp_error("inf.vtp", cube);
  EXPECT_NE(message.find("non-finite"), std::string::npos) << message;
}

TEST(SurfaceReadError, EmptyAsciiStl) { file_error("empty.stl", "solid empty\nendsolid empty\n"); }

TEST(SurfaceReadError, PointsWithoutTriangles) {
  TriangleSurface cube = make_cube();
  cube.triangles.clear();
  const std::string message = vtp_error("points.vtp", cube);
  EXPECT_NE(message.find("no triangles"), std::string::npos) << message;
}

TEST(SurfaceReadError, OnlyDegenerateTriangles) {
  TriangleSurface s;
  s.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  s.triangles = {{0, 1, 2}};
  const std::string message = vtp_error("flat.vtp", s);
  EXPECT_NE(message.find("no triangles left"), std::string::npos) << message;
}

TEST(SurfaceReadError, GarbageFilesAreReaderErrors) {
  TempDir dir;
  for (const char* name : {"garbage.vtk", "garbage.vtp", "garbage.ply", "garbage.obj"}) {
    const auto path = dir.file(name);
    std::ofstream(path) << "this is not a surface file\n\x01\x02\x03 at all\n";
    read_error(path);
  }
}

TEST(SurfaceReadError, TruncatedVtkFilesAreReaderErrorsWithoutVtkNoise) {
  TempDir dir;
  const TriangleSurface sphere = testing_util::make_icosphere(1.0, 3);
  const auto legacy = dir.file("truncated.vtk");
  write_with<vtkPolyDataWriter>(legacy, to_polydata(sphere),
                                [](vtkPolyDataWriter* w) { w->SetFileTypeToBinary(); });
  const auto xml = dir.file("truncated.vtp");
  write_with<vtkXMLPolyDataWriter>(xml, to_polydata(sphere));
  for (const auto& path : {legacy, xml}) {
    std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
    const std::string message = read_error(path);
    // Legacy VTK: check_legacy_vtk names the section the bytes cannot hold.
    const bool named = message.find("cannot be read") != std::string::npos ||
                       message.find("more than the rest of the file") != std::string::npos;
    EXPECT_TRUE(named) << message;
    EXPECT_EQ(message.find("0x"), std::string::npos) << "VTK's pointers left in: " << message;
    EXPECT_EQ(message.find(".cxx"), std::string::npos) << "VTK's sources left in: " << message;
  }
}

TEST(SurfaceReadError, Directory) {
  TempDir dir;
  const auto path = dir.file("folder.stl");
  std::filesystem::create_directory(path);
  read_error(path);
}

TEST(SurfaceReadError, BadScale) {
  TempDir dir;
  const auto path = dir.file("cube.stl");
  write_with<vtkSTLWriter>(path, to_polydata(make_cube()));
  for (const double scale : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity()}) {
    try {
      read_surface(path, {.scale = scale});
      ADD_FAILURE() << "scale " << scale << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), "--scale");
    }
  }
}

}  // namespace
}  // namespace femesh
