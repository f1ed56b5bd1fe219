// Tests of write_inp_model: the flat deck's layout and limits, the Abaqus
// part/assembly form, meshio reading the deck with its sets, bad models.
#include "femesh/io/write_inp_model.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "femesh/core/error.hpp"
#include "io_test_support.hpp"
#include "model_test_support.hpp"

namespace femesh {
namespace {

using test::read_text;
using test::TempDir;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(IoWriteInpModel, FlatDeckHasEverySection) {
  TempDir dir;
  const FeModel m = test::two_part_model();
  write_inp_model(dir / "m.inp", m);
  const std::string text = read_text(dir / "m.inp");
  const std::vector<std::string> lines = lines_of(text);
  ASSERT_GT(lines.size(), 10u);
  EXPECT_EQ(lines[0], "*HEADING");
  EXPECT_EQ(lines[1], "two parts for the writers");
  EXPECT_EQ(count(text, "*ELEMENT, TYPE=C3D8\n"), 1u);
  EXPECT_EQ(count(text, "*ELEMENT, TYPE=C3D20\n"), 1u);
  // Whole-part sets are ranges: one GENERATE line each.
  EXPECT_NE(text.find("*NSET, NSET=right_nodes, GENERATE\n37,"), std::string::npos);
  EXPECT_NE(text.find("*ELSET, ELSET=right_elements, GENERATE\n13,20,1\n"), std::string::npos);
  // The x = 0 face of a 3x2x2 grid: nodes 1, 5, 9, ... every 4th: also GENERATE.
  EXPECT_NE(text.find("*NSET, NSET=fixed, GENERATE\n1,33,4\n"), std::string::npos);
  EXPECT_NE(text.find("*SURFACE, NAME=left_boundary, TYPE=ELEMENT\nleft_boundary_S1, S1\n"),
            std::string::npos);
  EXPECT_NE(text.find("*MATERIAL, NAME=bone\n*ELASTIC\n17000, 0.3\n*DENSITY\n1.9e-9\n"),
            std::string::npos);
  EXPECT_NE(text.find("*SOLID SECTION, ELSET=right_elements, MATERIAL=implant\n"),
            std::string::npos);
  EXPECT_NE(text.find("*BOUNDARY\nfixed, 1, 3\n"), std::string::npos);
  EXPECT_NE(
      text.find(
          "*STEP, INC=100\n*STATIC\n1, 1, 1e-5, 1\n*BOUNDARY\nright_surface_nodes, 3, 3, -0.01\n"),
      std::string::npos);
  EXPECT_NE(text.find("*CLOAD\n37, 1, 1.5\n37, 3, -2\n38, 2, 0.25\n"), std::string::npos);
  EXPECT_NE(text.find("*DSLOAD\nleft_boundary, P, 0.5\n"), std::string::npos);
  EXPECT_NE(text.find("*NODE PRINT, NSET=fixed, TOTALS=YES\nU, RF\n"), std::string::npos);
  EXPECT_EQ(count(text, "*STEP"), count(text, "*END STEP"));
  EXPECT_EQ(text.find('.' + std::string("left")), std::string::npos);  // no instance prefixes
  // Limits CalculiX reads: <= 16 entries a line, <= 20 characters an entry.
  for (size_t i = 2; i < lines.size(); ++i) {  // after the heading
    const std::string& line = lines[i];
    if (line.empty() || line[0] == '*') continue;
    std::istringstream fields(line);
    size_t n = 0;
    for (std::string f; std::getline(fields, f, ',');) {
      ++n;
      EXPECT_LE(f.size(), 20u) << line;
    }
    EXPECT_LE(n, 16u) << line;
  }
}

TEST(IoWriteInpModel, QuadraticElementsContinueAfterFifteenNodes) {
  TempDir dir;
  const FeModel m = test::two_part_model();
  write_inp_model(dir / "m.inp", m);
  const std::vector<std::string> lines = lines_of(read_text(dir / "m.inp"));
  const auto at = std::find(lines.begin(), lines.end(), "*ELEMENT, TYPE=C3D20");
  ASSERT_NE(at, lines.end());
  const FePart& p = m.parts[1];
  std::string expected = "13";
  for (int i = 0; i < 15; ++i) expected += "," + std::to_string(p.connectivity[i] + 1);
  EXPECT_EQ(*(at + 1), expected + ",");
  expected.clear();
  for (int i = 15; i < 20; ++i)
    expected += (i > 15 ? "," : "") + std::to_string(p.connectivity[i] + 1);
  EXPECT_EQ(*(at + 2), expected);
}

TEST(IoWriteInpModel, AbaqusFormHasPartsInstancesAndLocalIds) {
  TempDir dir;
  const FeModel m = test::two_part_model();
  write_inp_model(dir / "m.inp", m, {.form = InpForm::abaqus_assembly});
  const std::string text = read_text(dir / "m.inp");
  EXPECT_EQ(count(text, "*PART, NAME="), 2u);
  EXPECT_EQ(count(text, "*END PART"), 2u);
  EXPECT_NE(text.find("*INSTANCE, NAME=right-1, PART=right\n*END INSTANCE\n"), std::string::npos);
  // The second part's ids start at 1 inside the part.
  const size_t right = text.find("*PART, NAME=right");
  ASSERT_NE(right, std::string::npos);
  EXPECT_NE(text.find("*NODE\n1,5,0,0\n", right), std::string::npos);
  EXPECT_NE(text.find("*ELSET, ELSET=right_elements, GENERATE\n1,8,1\n", right), std::string::npos);
  EXPECT_NE(text.find("*NSET, NSET=right_nodes, INSTANCE=right-1, GENERATE\n1,"),
            std::string::npos);
  EXPECT_NE(text.find("*CLOAD\nright-1.1, 1, 1.5\n"), std::string::npos);
  EXPECT_LT(text.find("*END ASSEMBLY"), text.find("*MATERIAL"));
}

TEST(IoWriteInpModel, MeshioReadsTheDeckWithItsSets) {
  if (!test::have_meshio()) GTEST_SKIP() << "meshio (Debian python3-meshio) is not installed";
  TempDir dir;
  const FeModel m = test::two_part_model();
  write_inp_model(dir / "m.inp", m);
  std::string out;
  const int status = test::run_python(
      "import meshio\nm = meshio.read('" + (dir / "m.inp").string() +
          "')\n"
          "print(len(m.points), sorted((c.type, len(c.data)) for c in m.cells))\n"
          "print(sorted((k, len(v)) for k, v in m.point_sets.items()))\n"
          "print(sorted((k, int(sum(len(x) for x in v))) for k, v in m.cell_sets.items()"
          " if '_boundary_S' not in k))\n",
      out);
  ASSERT_EQ(status, 0) << out;
  const std::vector<std::string> l = lines_of(out);
  ASSERT_EQ(l.size(), 3u) << out;
  EXPECT_EQ(l[0], std::to_string(m.num_nodes()) + " [('hexahedron', 12), ('hexahedron20', 8)]");
  std::string sets = "[";
  std::vector<std::pair<std::string, size_t>> node_sets;
  for (const NodeSet& s : m.node_sets) node_sets.emplace_back(s.name, s.nodes.size());
  std::sort(node_sets.begin(), node_sets.end());
  for (size_t i = 0; i < node_sets.size(); ++i) {
    sets += (i ? ", ('" : "('") + node_sets[i].first + "', " + std::to_string(node_sets[i].second) +
            ")";
  }
  EXPECT_EQ(l[1], sets + "]");
  EXPECT_EQ(l[2], "[('left_elements', 12), ('right_elements', 8)]");
}

TEST(IoWriteInpModel, BadModelNamesTheItemAndLeavesNoFile) {
  TempDir dir;
  FeModel m = test::two_part_model();
  m.node_sets.push_back({"2bad", {0}});
  try {
    write_inp_model(dir / "m.inp", m);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("node set '2bad'"), std::string::npos) << e.what();
  }
  m = test::two_part_model();
  m.steps[0].pressures.push_back({"nowhere", 1.0});
  EXPECT_THROW(write_inp_model(dir / "m.inp", m), InputError);
  m = test::two_part_model();
  m.sections.push_back({"left_elements", "implant"});
  EXPECT_THROW(write_inp_model(dir / "m.inp", m), InputError);
  EXPECT_EQ(dir.num_entries(), 0u);
}

}  // namespace
}  // namespace femesh
