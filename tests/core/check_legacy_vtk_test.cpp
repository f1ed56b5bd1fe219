// check_legacy_vtk: declared sizes the bytes present cannot back are refused
// before any reader allocates; the files VTK's own writers make pass.
#include "femesh/core/check_legacy_vtk.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>

#include "femesh/core/error.hpp"

namespace femesh {
namespace {

std::string refusal(const std::string& content) {
  try {
    check_legacy_vtk("f.vtk", content);
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "f.vtk");
    return e.reason();
  }
  return {};
}

std::string big_endian(std::initializer_list<float> values) {
  std::string s;
  for (float v : values) {
    std::uint32_t u;
    std::memcpy(&u, &v, 4);
    for (int b = 3; b >= 0; --b) s += static_cast<char>((u >> (8 * b)) & 0xff);
  }
  return s;
}

const std::string kAsciiTriangle =
    "# vtk DataFile Version 3.0\ntri\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n"
    "0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\nCELL_DATA 1\nSCALARS id int 1\n"
    "LOOKUP_TABLE default\n7\nPOINT_DATA 3\nNORMALS n float\n0 0 1 0 0 1 0 0 1\n";

TEST(CheckLegacyVtk, WellFormedFilesPass) {
  EXPECT_EQ(refusal(kAsciiTriangle), "");
  const LegacyVtkShape s = check_legacy_vtk("f.vtk", kAsciiTriangle);
  EXPECT_EQ(s.dataset, "POLYDATA");
  EXPECT_EQ(s.num_points, 3);
  EXPECT_EQ(s.num_cells, 1);
  // Version 5.1: OFFSETS and CONNECTIVITY, and a FIELD with METADATA.
  EXPECT_EQ(refusal("# vtk DataFile Version 5.1\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                    "FIELD FieldData 1\nname 1 1 double\n2.5\nMETADATA\nINFORMATION 0\n\n"
                    "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nCELLS 2 3\nOFFSETS vtktypeint64\n0 3\n"
                    "CONNECTIVITY vtktypeint64\n0 1 2\nCELL_TYPES 1\n5\n"),
            "");
  // Binary: big-endian values after the keyword's line.
  const std::string binary =
      "# vtk DataFile Version 3.0\nb\nBINARY\nDATASET POLYDATA\nPOINTS 3 float\n" +
      big_endian({0, 0, 0, 1, 0, 0, 0, 1, 0}) + "\nPOLYGONS 1 4\n" +
      std::string("\0\0\0\3\0\0\0\0\0\0\0\1\0\0\0\2", 16) + "\n";
  EXPECT_EQ(refusal(binary), "");
}

TEST(CheckLegacyVtk, ABillionPointsInA176ByteFileAreRefused) {
  std::string f =
      "# vtk DataFile Version 3.0\nx\nBINARY\nDATASET POLYDATA\nPOINTS 1000000000 float\n";
  f += std::string(176 - f.size(), '\0');
  ASSERT_EQ(f.size(), 176u);
  const std::string m = refusal(f);
  EXPECT_NE(m.find("POINTS: declares 3000000000 values, more than the rest of the file"),
            std::string::npos)
      << m;
  EXPECT_NE(refusal("# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 100000000 "
                    "float\n0 0 0\n"),
            "");
}

TEST(CheckLegacyVtk, ConnectivityThatDoesNotAddUpIsRefused) {
  const std::string head =
      "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n";
  EXPECT_NE(refusal(head + "POLYGONS 1 4\n3 0 1 7\n").find("point 7 of 3"), std::string::npos);
  EXPECT_NE(refusal(head + "POLYGONS 1 4\n3 0 -1 2\n").find("negative"), std::string::npos);
  EXPECT_NE(refusal(head + "POLYGONS 1 5\n3 0 1 2 2\n").find("more cells"), std::string::npos);
  EXPECT_NE(refusal(head + "POLYGONS 2 4\n3 0 1 2\n").find("do not add up"), std::string::npos);
  EXPECT_NE(refusal(head + "POLYGONS 1 4000000000\n3 0 1 2\n"), "");
  EXPECT_NE(refusal(head + "CELL_DATA 5\n").find("more than the 0 cells"), std::string::npos);
  EXPECT_NE(refusal(head + "POINT_DATA 3\nSCALARS s float\nLOOKUP_TABLE default\n1 2\n"), "");
  EXPECT_NE(refusal(head + "WIBBLE 3\n").find("unknown keyword"), std::string::npos);
  EXPECT_NE(refusal("# vtk DataFile Version 5.1\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n"
                    "0 0 0 1 0 0 0 1 0\nPOLYGONS 2 3\nOFFSETS vtktypeint64\n0 4\n"
                    "CONNECTIVITY vtktypeint64\n0 1 2\n")
                .find("OFFSETS"),
            std::string::npos);
  EXPECT_NE(refusal("# vtk DataFile Version 3.0\nx\nASCII\nDATASET STRUCTURED_POINTS\n"), "");
  EXPECT_NE(refusal("not vtk\n"), "");
}

TEST(CheckLegacyVtk, EverySharedLegacyFilePasses) {
  const std::filesystem::path data = FEMESH_SHARED_DATA;
  if (!std::filesystem::is_directory(data)) GTEST_SKIP() << data << " is absent";
  int checked = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(data)) {
    if (e.path().extension() != ".vtk") continue;
    EXPECT_NO_THROW(check_legacy_vtk_file(e.path().string())) << e.path();
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

// fuzz_vtk's finding, byte for byte: "POINTS 8" holding 7 points, then a
// keyword; VTK's reader, failing inside the array, read on from a broken
// state and vtkDataReader::ReadString dereferenced null (SEGV). An ASCII
// array's values must now all be numbers.
TEST(CheckLegacyVtk, AWordInsideAnAsciiArrayIsRefused) {
  const std::string finding =
      "# vtk DataFile Version 3.0\n"
      "seed\n"
      "ASCII\n"
      "DATASET POLYDATA\n"
      "POINTS 8 float\n"
      "0 0 0\n"
      "1 0 0\n"
      "0 1 0\n"
      "1 1 0\n"
      "0 0 1\n"
      "1 0 1\n"
      "0 1 1\n"
      "POLYGONS1 1 1\n"
      "POLYGONS 6 30\n"
      "4 0 2 3 1\n"
      "4 4 5 7 6\n"
      "4 0 1 5 4\n"
      "4 2 6 7 3\n"
      "4 0 4 6 2\n"
      "4 1 3 7 5\n"
      "POINT_DATA 8\n"
      "NORMALS n float\n"
      "0 0 1\n"
      "0 0 :\n"
      "0 0 1\n"
      "0 0 1\n"
      "0 0 1\n"
      "0 0 1\n"
      "0 0 1\n"
      "0 0 1\n";
  ASSERT_EQ(finding.size(), 277u);
  EXPECT_NE(refusal(finding).find("\"POLYGONS1\" is not a number"), std::string::npos)
      << refusal(finding);
  const std::string head =
      "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
      "POLYGONS 1 4\n3 0 1 2\n";
  EXPECT_EQ(
      refusal(head + "POINT_DATA 3\nSCALARS s double\nLOOKUP_TABLE default\n1e400 -2.5 nan\n"),
      "");  // numbers, however odd, pass
  EXPECT_NE(refusal(head + "POINT_DATA 3\nNORMALS n float\n0 0 1 0 0 : 0 0 1\n").find(":"),
            std::string::npos);
}

}  // namespace
}  // namespace femesh
