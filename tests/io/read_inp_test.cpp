// Tests of the .inp reader on hand-written decks: the syntax it accepts and the
// errors it reports, by line.
#include "femesh/io/read_inp.hpp"

#include <gtest/gtest.h>

#include "femesh/core/error.hpp"
#include "femesh/io/read_hex_mesh.hpp"
#include "io_test_support.hpp"

namespace femesh {
namespace {

using test::TempDir;
using test::write_text;

// Reads `text` as a .inp file; the file name is kept in the error message.
HexMeshReadResult read_deck(const std::string& text) {
  TempDir dir;
  const auto path = dir / "deck.inp";
  write_text(path, text);
  return read_hex_mesh_with_report(path);
}

// The message of the InputError that reading `text` throws ("" if none).
std::string read_error(const std::string& text) {
  try {
    read_deck(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kCubeNodes =
    "*NODE\n"
    "1, 0, 0, 0\n2, 1, 0, 0\n3, 1, 1, 0\n4, 0, 1, 0\n"
    "5, 0, 0, 1\n6, 1, 0, 1\n7, 1, 1, 1\n8, 0, 1, 1\n";

TEST(IoReadInp, OneHex) {
  const HexMeshReadResult r = read_deck(std::string("*HEADING\nA cube\n") + kCubeNodes +
                                        "*ELEMENT, TYPE=C3D8, ELSET=ALL\n1, 1,2,3,4,5,6,7,8\n");
  ASSERT_EQ(r.mesh.num_nodes(), 8);
  ASSERT_EQ(r.mesh.num_hexes(), 1);
  EXPECT_EQ(r.mesh.hexes[0], (Hex{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(r.mesh.nodes[6], Vec3(1, 1, 1));
  EXPECT_EQ(r.num_skipped_cells, 0);
  EXPECT_TRUE(r.mesh.node_on_surface.empty());
}

TEST(IoReadInp, SyntaxVariants) {
  const std::string deck =
      "** a comment line\r\n"
      "*heading\r\n"
      "mixed case, CRLF, blanks, comments\r\n"
      "*Node, nset = N1\r\n"
      "  10 ,  0.0 , 0 , 0\r\n"
      "20, 1.0D0, 0., 0\r\n"  // Fortran D exponent, trailing point
      "30, +1, 1, .0\r\n"     // leading plus, leading point
      "40, 0, 1\r\n"          // z omitted: 0
      "\r\n"
      "**\r\n"
      "50,0,0,1\r\n60,1E0,0,1\r\n70,1,1,1\r\n80,0,1,1.\r\n"
      "*ELEMENT, TYPE = c3d8r,\r\n"  // keyword line continued
      " ELSET = EALL\r\n"
      "7, 10, 20, 30, 40,\r\n"  // element continued on the next line
      "   50, 60, 70, 80\r\n"
      "*Element, type=S4R\r\n"  // a shell: skipped and counted
      "100, 10, 20, 30, 40\r\n"
      "101, 50, 60, 70, 80\r\n"
      "*ELEMENT, TYPE=C3D8I\r\n"
      "8, 10,20,30,40,50,60,70,80\r\n";
  const HexMeshReadResult r = read_deck(deck);
  ASSERT_EQ(r.mesh.num_nodes(), 8);
  ASSERT_EQ(r.mesh.num_hexes(), 2);
  EXPECT_EQ(r.mesh.hexes[0], (Hex{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(r.mesh.hexes[1], (Hex{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(r.mesh.nodes[1], Vec3(1, 0, 0));
  EXPECT_EQ(r.mesh.nodes[2], Vec3(1, 1, 0));
  EXPECT_EQ(r.mesh.nodes[3], Vec3(0, 1, 0));
  EXPECT_EQ(r.num_skipped_cells, 2);
}

TEST(IoReadInp, QuadraticHexKeepsItsCorners) {
  std::string deck = kCubeNodes;
  for (int i = 9; i <= 20; ++i) deck += std::to_string(i) + ", 0.5, 0.5, 0.5\n";
  deck +=
      "*ELEMENT, TYPE=C3D20R\n"
      "1, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15,\n"
      "16, 17, 18, 19, 20\n";
  const HexMeshReadResult r = read_deck(deck);
  ASSERT_EQ(r.mesh.num_hexes(), 1);
  EXPECT_EQ(r.mesh.hexes[0], (Hex{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(r.mesh.num_nodes(), 20);
}

TEST(IoReadInp, ElementsBeforeNodesAndSparseIds) {
  const std::string deck =
      "*ELEMENT, TYPE=C3D8\n"
      "5, 800, 700, 600, 500, 400, 300, 200, 100\n"
      "*NODE\n"
      "100,0,0,0\n200,1,0,0\n300,2,0,0\n400,3,0,0\n500,4,0,0\n600,5,0,0\n700,6,0,0\n"
      "800000000000,7,0,0\n"
      "800,8,0,0\n";
  const HexMeshReadResult r = read_deck(deck);
  ASSERT_EQ(r.mesh.num_hexes(), 1);
  EXPECT_EQ(r.mesh.hexes[0], (Hex{8, 6, 5, 4, 3, 2, 1, 0}));
}

TEST(IoReadInp, SurfaceNodeSetIsRestored) {
  const HexMeshReadResult r = read_deck(std::string(kCubeNodes) +
                                        "*ELEMENT, TYPE=C3D8\n1, 1,2,3,4,5,6,7,8\n"
                                        "*NSET, NSET=OTHER\n1, 2, 3\n"
                                        "*NSET, NSET=nsurf\n1, 3,\n"
                                        "*NSET, NSET=NSURF, GENERATE\n6, 8, 2\n");
  ASSERT_EQ(r.mesh.node_on_surface.size(), 8u);
  EXPECT_EQ(r.mesh.node_on_surface, (std::vector<std::uint8_t>{1, 0, 1, 0, 0, 1, 0, 1}));
}

TEST(IoReadInp, MalformedNumberNamesTheLine) {
  const std::string message = read_error("*NODE\n1, 0, 0, 0\n2, 1, 0x, 0\n");
  EXPECT_NE(message.find("deck.inp"), std::string::npos) << message;
  EXPECT_NE(message.find("line 3"), std::string::npos) << message;
  EXPECT_NE(message.find("0x"), std::string::npos) << message;
}

TEST(IoReadInp, ErrorsNameTheLine) {
  const std::string hex = "*ELEMENT, TYPE=C3D8\n1, 1,2,3,4,5,6,7,8\n";
  EXPECT_NE(read_error(std::string(kCubeNodes) + "*ELEMENT, TYPE=C3D8\n1, 1,2,3,4,5,6,7,9\n")
                .find("line 11: element 1 refers to undefined node 9"),
            std::string::npos);
  EXPECT_NE(read_error(std::string(kCubeNodes) + "8, 0, 0, 0\n" + hex)
                .find("line 10: node 8 is defined twice (first on line 9)"),
            std::string::npos);
  EXPECT_NE(read_error(std::string(kCubeNodes) + "*ELEMENT, TYPE=C3D8\n1, 1,2,3,4,5,6,7\n*END\n")
                .find("line 11: element 1 of type C3D8 has 7 nodes, expected 8"),
            std::string::npos);
  EXPECT_NE(read_error(std::string(kCubeNodes) + "*ELEMENT, TYPE=C3D8\n1, 1,2,3,4,5,6,7,8,1\n")
                .find("has 9 nodes"),
            std::string::npos);
  EXPECT_NE(read_error(std::string(kCubeNodes) + "*ELEMENT\n1, 1,2,3,4,5,6,7,8\n")
                .find("line 10: *ELEMENT without TYPE="),
            std::string::npos);
  EXPECT_NE(read_error("*INCLUDE, INPUT=mesh.inp\n").find("line 1: *INCLUDE is not supported"),
            std::string::npos);
  EXPECT_NE(read_error("*NODE, SYSTEM=C\n1, 1, 0, 0\n").find("SYSTEM=C is not supported"),
            std::string::npos);
  EXPECT_NE(read_error("*NODE\n1, 1, nan, 0\n").find("line 2: coordinate 'nan' is not finite"),
            std::string::npos);
  EXPECT_NE(read_error("*NODE\n1.5, 1, 0, 0\n").find("line 2: malformed node id '1.5'"),
            std::string::npos);
}

TEST(IoReadInp, NoHexahedraIsAnError) {
  const std::string message =
      read_error(std::string(kCubeNodes) + "*ELEMENT, TYPE=C3D4\n1, 1, 2, 3, 4\n");
  EXPECT_NE(message.find("deck.inp: contains no hexahedra (1 other cells skipped)"),
            std::string::npos)
      << message;
}

}  // namespace
}  // namespace femesh
