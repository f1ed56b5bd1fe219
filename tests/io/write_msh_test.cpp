// Tests of write_msh: `gmsh -check` accepts the file, meshio reads it back
// with every element set, surface and node set, and the hex20 order is Gmsh's.
#include "femesh/io/write_msh.hpp"

#include <gtest/gtest.h>

#include "femesh/core/error.hpp"
#include "io_test_support.hpp"
#include "model_test_support.hpp"

namespace femesh {
namespace {

using test::TempDir;

TEST(IoWriteMsh, HeaderAndCounts) {
  TempDir dir;
  const FeModel m = test::two_part_model();
  write_msh(dir / "m.msh", m);
  const std::string text = test::read_text(dir / "m.msh");
  EXPECT_EQ(text.rfind("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n", 0), 0u);
  EXPECT_NE(text.find("3 1 \"left_elements\"\n"), std::string::npos);
  EXPECT_NE(text.find("0 " + std::to_string(m.element_sets.size() + m.surfaces.size() + 1) +
                      " \"left_nodes\"\n"),
            std::string::npos);
  EXPECT_NE(text.find("$Nodes\n2 " + std::to_string(m.num_nodes()) + " 1 " +
                      std::to_string(m.num_nodes()) + "\n"),
            std::string::npos);
  EXPECT_NE(text.find(" 17 8\n"), std::string::npos);  // the hex20 block
}

TEST(IoWriteMsh, GmshChecksTheFile) {
  if (std::system("command -v gmsh >/dev/null 2>&1") != 0) GTEST_SKIP() << "gmsh is not installed";
  TempDir dir;
  write_msh(dir / "m.msh", test::two_part_model());
  std::string out;
  const int status = test::run_python(
      "import subprocess, sys\n"
      "p = subprocess.run(['gmsh', '-check', '" +
          (dir / "m.msh").string() +
          "'],"
          " capture_output=True, text=True, timeout=60)\n"
          "print(p.stdout + p.stderr)\nsys.exit(p.returncode)\n",
      out);
  EXPECT_EQ(status, 0) << out;
  EXPECT_EQ(out.find("Error"), std::string::npos) << out;
  EXPECT_NE(out.find("Done reading"), std::string::npos) << out;
}

TEST(IoWriteMsh, MeshioReadsSetsAndQuadraticOrder) {
  if (!test::have_meshio()) GTEST_SKIP() << "meshio (Debian python3-meshio) is not installed";
  TempDir dir;
  const FeModel m = test::two_part_model();
  write_msh(dir / "m.msh", m);
  std::string out;
  const int status = test::run_python(
      "import meshio, numpy as np\nm = meshio.read('" + (dir / "m.msh").string() +
          "')\n"
          "print(len(m.points))\n"
          "for k in sorted(m.cell_sets):\n"
          "  if not k.startswith('gmsh:'): print(k, sum(len(x) for x in m.cell_sets[k]))\n"
          "h = [c.data for c in m.cells if c.type == 'hexahedron20'][0]\n"
          "p = m.points\n"
          "edges = [(0,1),(1,2),(2,3),(3,0),(4,5),(5,6),(6,7),(7,4),(0,4),(1,5),(2,6),(3,7)]\n"
          "err = max(np.abs(p[h[:, 8 + i]] - 0.5 * (p[h[:, a]] + p[h[:, b]])).max()"
          " for i, (a, b) in enumerate(edges))\n"
          "print('midpoint error', err)\n",
      out);
  ASSERT_EQ(status, 0) << out;
  std::string expected = std::to_string(m.num_nodes()) + "\n";
  std::vector<std::pair<std::string, size_t>> sets;
  for (const ElementSet& s : m.element_sets) sets.emplace_back(s.name, s.elements.size());
  for (const FeSurface& s : m.surfaces) sets.emplace_back(s.name, s.faces.size());
  for (const NodeSet& s : m.node_sets) sets.emplace_back(s.name, s.nodes.size());
  std::sort(sets.begin(), sets.end());
  for (const auto& [name, n] : sets) expected += name + " " + std::to_string(n) + "\n";
  EXPECT_EQ(out.substr(out.find_first_not_of('\n')), expected + "midpoint error 0.0\n");
}

}  // namespace
}  // namespace femesh
