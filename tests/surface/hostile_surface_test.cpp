// Surfaces made to break readers (issue 20): PLY and legacy VTK files whose
// declared counts exceed their bytes are refused before allocating (VTK's PLY
// reader used to double-free), and the PLY reader reads every encoding.
#include <gtest/gtest.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPLYWriter.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <fstream>

#include "femesh/core/error.hpp"
#include "femesh/surface/diagnose_surface.hpp"
#include "femesh/surface/read_ascii_stl.hpp"
#include "femesh/surface/read_obj.hpp"
#include "femesh/surface/read_ply.hpp"
#include "femesh/surface/read_surface.hpp"
#include "surface_test_util.hpp"

namespace femesh {
namespace {

using testing_util::make_cube;
using testing_util::shared_data;
using testing_util::TempDir;

std::string error_reading(const std::filesystem::path& path) {
  try {
    read_surface(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), path.string());
    return e.reason();
  }
  ADD_FAILURE() << "read " << path;
  return {};
}

std::filesystem::path write(const TempDir& dir, const std::string& name, const std::string& bytes) {
  const auto path = dir.file(name);
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

// The unit cube as PLY in `format`, written here byte by byte.
std::string cube_ply(const std::string& format) {
  const TriangleSurface cube = make_cube();
  std::string s = "ply\nformat " + format + " 1.0\ncomment made by a test\nelement vertex " +
                  std::to_string(cube.points.size()) +
                  "\nproperty double x\nproperty double y\nproperty double z\n"
                  "property uchar red\nelement face " +
                  std::to_string(cube.triangles.size()) +
                  "\nproperty list uchar uint vertex_indices\nproperty short flags\nend_header\n";
  const bool big = format == "binary_big_endian";
  auto put = [&](const void* p, int n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (int i = 0; i < n; ++i) s += static_cast<char>(b[big ? n - 1 - i : i]);
  };
  for (const Vec3& p : cube.points) {
    if (format == "ascii") {
      s += std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) +
           " 255\n";
      continue;
    }
    for (int c = 0; c < 3; ++c) put(&p[c], 8);
    const unsigned char red = 255;
    put(&red, 1);
  }
  for (const Tri& t : cube.triangles) {
    if (format == "ascii") {
      s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) +
           " -1\n";
      continue;
    }
    const unsigned char three = 3;
    put(&three, 1);
    for (Index i : t) {
      const auto u = static_cast<std::uint32_t>(i);
      put(&u, 4);
    }
    const std::int16_t flags = -1;
    put(&flags, 2);
  }
  return s;
}

TEST(HostileSurface, PlyIsReadInEveryEncoding) {
  TempDir dir;
  for (const char* format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    const LoadedSurface s =
        read_surface(write(dir, std::string(format) + ".ply", cube_ply(format)));
    EXPECT_EQ(s.surface.num_triangles(), 12) << format;
    const SurfaceDiagnosis d = diagnose_surface(s.surface);
    EXPECT_TRUE(d.closed()) << format;
    EXPECT_NEAR(d.signed_volume, 1.0, 1e-9) << format;
  }
  // And VTK's own writer's ASCII form.
  vtkNew<vtkPolyData> data;
  vtkNew<vtkPoints> points;
  const TriangleSurface cube = make_cube();
  for (const auto& p : cube.points) points->InsertNextPoint(p.data());
  vtkNew<vtkCellArray> cells;
  for (const auto& t : cube.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    cells->InsertNextCell(3, ids);
  }
  data->SetPoints(points);
  data->SetPolys(cells);
  vtkNew<vtkPLYWriter> writer;
  writer->SetFileName(dir.file("vtk_ascii.ply").c_str());
  writer->SetInputData(data);
  writer->SetFileTypeToASCII();
  ASSERT_EQ(writer->Write(), 1);
  EXPECT_EQ(read_surface(dir.file("vtk_ascii.ply")).surface.num_triangles(), 12);
}

TEST(HostileSurface, APlyFaceCountBeyondTheFileIsRefused) {
  TempDir dir;
  // The file of the issue: 50 faces declared, one present (VTK: double free).
  const std::string m = error_reading(write(
      dir, "t.ply",
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 50\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  EXPECT_NE(m.find("face"), std::string::npos) << m;
  // 4e9 vertices in a few bytes: refused before any allocation.
  const std::string huge = error_reading(
      write(dir, "huge.ply",
            "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
            "property float y\nproperty float z\nend_header\n0123456789ab"));
  EXPECT_NE(huge.find("declares 4000000000 rows, more than"), std::string::npos) << huge;
}

TEST(HostileSurface, PlyRowsListsAndIndicesAreChecked) {
  TempDir dir;
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_NE(error_reading(write(dir, "a.ply", head + "3 0 1 3\n")).find("vertex index 3"),
            std::string::npos);
  EXPECT_NE(error_reading(write(dir, "b.ply", head + "3 0 -1 2\n")).find("vertex index -1"),
            std::string::npos);
  EXPECT_NE(error_reading(write(dir, "c.ply", head + "200 0 1 2\n")).find("more than the file"),
            std::string::npos);
  EXPECT_NE(error_reading(write(dir, "d.ply", head + "3 0 x 2\n")).find("not a number"),
            std::string::npos);
  EXPECT_NE(error_reading(write(dir, "e.ply",
                                "ply\nformat ascii 1.0\nelement vertex 1\n"
                                "property float x\nend_header\n0\n"))
                .find("no x, y and z"),
            std::string::npos);
  EXPECT_NE(error_reading(write(dir, "f.ply", "ply\nformat nonsense 1.0\nend_header\n")), "");
  EXPECT_NE(error_reading(write(dir, "g.ply", "ply\nelement vertex 1\n")), "");
  // A truncated binary row.
  std::string binary = cube_ply("binary_little_endian");
  binary.resize(binary.size() - 7);
  EXPECT_NE(error_reading(write(dir, "h.ply", binary)).find("face 11"), std::string::npos);
}

// Found by fuzz_stl: "solid" then a few NUL bytes made vtkSTLReader read the
// file as binary and allocate the 8e8 triangles that bytes 80..83 spell.
TEST(HostileSurface, AnAsciiStlWithBytesThatAreNotTextIsRefused) {
  TempDir dir;
  std::string f =
      "solid s\n facet normal 0 0 0\n  outer loop\n   vertex 5 0 0\n   vertex 0 1 0\n"
      "   vertex 1 0 0\n  endloop\n endfacet\n facet norm";
  f += std::string(64, '\0');
  f += "al 0 0 0\n  outer loop\n   vertex 0 0 0\n  endloop\n endfacet\nendsolid s\n";
  const std::string m = error_reading(write(dir, "nul.stl", f));
  EXPECT_NE(m.find("is not text"), std::string::npos) << m;
}

TEST(HostileSurface, LegacyVtkDeclaringABillionPointsIsRefusedAtOnce) {
  TempDir dir;
  std::string f =
      "# vtk DataFile Version 3.0\nx\nBINARY\nDATASET POLYDATA\nPOINTS 1000000000 float\n";
  f += std::string(176 - f.size(), '\0');
  const std::string m = error_reading(write(dir, "big.vtk", f));
  EXPECT_NE(m.find("POINTS"), std::string::npos) << m;
  EXPECT_NE(error_reading(write(dir, "big2.vtk",
                                "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\n"
                                "POINTS 100000000 float\n0 0 0\n")),
            "");
}

TEST(HostileSurface, ObjIndexZeroIsNamedAsTheFileWritesIt) {
  TempDir dir;
  const std::string m = error_reading(
      write(dir, "zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 0 1 2\nf 1 2 3\n"));
  EXPECT_NE(m.find("refers to vertex 0"), std::string::npos) << m;
  EXPECT_NE(m.find("from 1"), std::string::npos) << m;
  EXPECT_EQ(m.find("-1"), std::string::npos) << m;
}

TEST(HostileSurface, ASurfaceTooSmallForDoublePrecisionIsRefused) {
  TempDir dir;
  const auto path = write(dir, "cube.ply", cube_ply("ascii"));
  const std::string m = [&] {
    try {
      read_surface(path, {.scale = 1e-30});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  }();
  EXPECT_NE(m.find("--scale"), std::string::npos) << m;
  EXPECT_NO_THROW(read_surface(path, {.scale = 1e-3}));  // a cube of 1 mm in metres is fine
}

// fuzz_vtp's finding (make fuzz, docs/security.md): the shared femur_r.vtp
// with nine small byte edits (a coordinate split in two, a point id and an
// offset changed) made vtkPolyData::GetCellType read through a null cell map
// (SEGV). The edits are replayed here on the shared file, byte for byte; the
// polydata is now read from its cell lists, which are checked first.
TEST(HostileSurface, FuzzVtpFindingIsReadWithoutCrashing) {
  const auto seed = shared_data("surfaces/femur_r.vtp");
  FEMESH_SKIP_IF_MISSING(seed);
  std::ifstream in(seed, std::ios::binary);
  std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  ASSERT_EQ(bytes.size(), 36860u);
  // (offset in the original, bytes removed, bytes inserted), from the end
  // backwards so that earlier offsets stay valid.
  const struct {
    std::size_t at, removed;
    const char* inserted;
  } edits[] = {{33124, 1, "9"}, {19944, 1, ""}, {19941, 0, "2"},  {16734, 2, "\t"}, {16732, 0, " "},
               {16728, 1, "2"}, {5919, 4, ""},  {5918, 0, "469"}, {5916, 0, " "}};
  for (const auto& e : edits) bytes.replace(e.at, e.removed, e.inserted);
  ASSERT_EQ(bytes.size(), 36860u);
  const TempDir dir;
  const auto path = write(dir, "finding.vtp", bytes);
  try {
    const LoadedSurface loaded = read_surface(path);
    EXPECT_EQ(loaded.clean.num_input_cells, 908);  // the file's NumberOfPolys
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), path.string()) << e.what();
  }
}

// fuzz_obj's finding, byte for byte: a face corner "4/3" naming a texture
// coordinate the file does not hold made vtkOBJReader dereference a null
// array (SEGV). OBJ is now read by femesh (surface/read_obj.hpp).
TEST(HostileSurface, FuzzObjFindingIsRefusedNamingTheLine) {
  const std::string bytes =
      "v 0 \xd0\xcf\xdf\xd0\xcf\xdf\xce\xdf\xcf\xf5\x92 0 0 RRRRRRRRRRRRRRRRRR\xf5\x99 1 2\n"
      "4 f 2 3 4\nf 1 4/3\n";
  ASSERT_EQ(bytes.size(), 63u);
  const TempDir dir;
  const std::string m = error_reading(write(dir, "finding.obj", bytes));
  EXPECT_NE(m.find("line 1"), std::string::npos) << m;
  // Texture and normal references beyond the file are ignored, not followed.
  const std::string tex = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/7 2/8/9 3//4\n";
  const PolygonSoup soup = read_obj("tex.obj", tex);
  ASSERT_EQ(soup.polygons.size(), 1u);
  EXPECT_EQ(soup.polygons[0], (std::vector<Index>{0, 1, 2}));
}

TEST(HostileSurface, ObjReaderReadsWhatOtherWritersWrite) {
  const std::string obj =
      "# a comment\nmtllib x.mtl\no cube\nv 0 0 0\nv 1 0 0 1.0\nv 1 1 0\r\nv 0 1 0\n"
      "vt 0 0\nvn 0 0 1\ng side\nusemtl red\ns off\n"
      "f 1 2 3\nf -4 -2 \\\n -1\nl 1 2\nf 1/1/1 3/1/1 4/1/1 # quad's half\n";
  const PolygonSoup soup = read_obj("w.obj", obj);
  ASSERT_EQ(soup.points.size(), 4u);
  EXPECT_EQ(soup.points[1], Vec3(1, 0, 0));
  ASSERT_EQ(soup.polygons.size(), 3u);
  EXPECT_EQ(soup.polygons[0], (std::vector<Index>{0, 1, 2}));
  EXPECT_EQ(soup.polygons[1], (std::vector<Index>{0, 2, 3}));  // relative, continued
  EXPECT_EQ(soup.polygons[2], (std::vector<Index>{0, 2, 3}));
  auto refusal = [](const std::string& text) {
    try {
      (void)read_obj("bad.obj", text);
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), "bad.obj");
      return e.reason();
    }
    ADD_FAILURE() << text;
    return std::string();
  };
  EXPECT_NE(refusal("v 0 0\n").find("line 1: a vertex needs three"), std::string::npos);
  EXPECT_NE(refusal("v 0 0 0\nv 1 0 0\nf 1 2\n").find("line 3"), std::string::npos);
  EXPECT_NE(refusal("v 0 0 0\nf -2 1 1\n").find("counts back"), std::string::npos);
  EXPECT_NE(refusal("v 0 0 0\nf 1 x 1\n").find("not a vertex index"), std::string::npos);
  EXPECT_NE(refusal("v 0 0 0\nf 1 99999999999 1\n").find("beyond"), std::string::npos);
}

// fuzz_stl's second finding, byte for byte: "solid" and a few malformed lines
// (form feeds, "vevtkCompositrtex") kept vtkSTLReader busy past libFuzzer's
// 20 s timeout. ASCII STL is now read by femesh (surface/read_ascii_stl.hpp).
TEST(HostileSurface, FuzzStlTimeoutIsRefusedAtOnceNamingTheLine) {
  std::string bytes;
  const std::string hex =
      "736f6c696420730a206661636574206e6f726d616c2030203020300a20206f75746572206c6f6f700a20202076"
      "65727465782030203020300a2020207665727465782030203120300a20202076657274657c2031203020300a20"
      "20656e646c6f6f700a20656e6466616365740a206661636574206e6f726d616c2030203020300a20206f757465"
      "72206c6f6f700a2020207665727465782030203020300a20200c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c"
      "0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c0c"
      "0c0c0c0c207665727465782031203020300a202020766576746b436f6d706f736974727465782030203020310a"
      "2020656e646c6f6f700a20203020300a20206f75746572206c6f6f700a2020207665727465782030203020300a"
      "2020207665727465782031203020300a2020207665727465782030203020310a2020656e646c6f6f700a207420"
      "6e6f726d616c2030203020656e64736f6c696420730a";
  for (std::size_t i = 0; i + 1 < hex.size(); i += 2) {
    bytes += static_cast<char>(std::stoi(hex.substr(i, 2), nullptr, 16));
  }
  ASSERT_EQ(bytes.size(), 382u);
  const TempDir dir;
  const auto start = std::chrono::steady_clock::now();
  const std::string m = error_reading(write(dir, "finding.stl", bytes));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
  EXPECT_NE(m.find("does not parse as an ASCII STL (line 6"), std::string::npos) << m;
}

TEST(HostileSurface, AsciiStlReaderReadsSolidsAndRefusesWhatIsMissing) {
  const std::string facet =
      " facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   VERTEX 1 0 0\n   vertex 0 1e0 0\n"
      "  endloop\n endfacet\n";
  const PolygonSoup soup = read_ascii_stl(
      "two.stl", "solid a b\n" + facet + "endsolid a b\nSOLID\n" + facet + facet + "ENDSOLID\n");
  ASSERT_EQ(soup.polygons.size(), 3u);
  ASSERT_EQ(soup.points.size(), 9u);  // a point per vertex, as VTK's reader gave
  EXPECT_EQ(soup.points[5], Vec3(0, 1, 0));
  EXPECT_EQ(soup.polygons[2], (std::vector<Index>{6, 7, 8}));
  auto refusal = [](const std::string& text) {
    try {
      (void)read_ascii_stl("bad.stl", text);
    } catch (const InputError& e) {
      return e.reason();
    }
    ADD_FAILURE() << text;
    return std::string();
  };
  EXPECT_NE(refusal("solid x\n" + facet).find("the end of the file"), std::string::npos);
  EXPECT_NE(refusal("solid\n facet normal 0 0\n").find("line 3: expected a number"),
            std::string::npos);
  EXPECT_NE(refusal("solid\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nendloop\n")
                .find("three vertices"),
            std::string::npos);
}

}  // namespace
}  // namespace femesh
