// Tests of write_inp: layout, field widths, round trip through read_hex_mesh and
// meshio, and atomic failure.
#include "femesh/io/write_inp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "femesh/core/error.hpp"
#include "femesh/io/read_hex_mesh.hpp"
#include "io_test_support.hpp"

namespace femesh {
namespace {

using test::perturbed_grid;
using test::read_text;
using test::TempDir;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(IoWriteInp, Layout) {
  TempDir dir;
  const HexMesh m = perturbed_grid(2, 1);
  write_inp(dir / "m.inp", m, {.heading = "bone.vtp\nsecond line"});
  const std::vector<std::string> lines = lines_of(read_text(dir / "m.inp"));
  ASSERT_GE(lines.size(), 5u);
  EXPECT_EQ(lines[0], "*HEADING");
  EXPECT_EQ(lines[1], "femesh hex mesh: bone.vtp second line");
  EXPECT_EQ(lines[2], "** 27 nodes, 8 hexahedra");
  EXPECT_EQ(lines[3], "*NODE, NSET=NALL");
  EXPECT_EQ(lines[3 + 27 + 1], "*ELEMENT, TYPE=C3D8, ELSET=EALL");
  EXPECT_EQ(lines[3 + 27 + 2], "1,1,2,5,4,10,11,14,13");
  EXPECT_EQ(lines[3 + 27 + 8 + 2], "*NSET, NSET=NSURF");
  // 26 boundary nodes (all but the centre, id 14), 16 a line.
  EXPECT_EQ(lines[3 + 27 + 8 + 3], "1,2,3,4,5,6,7,8,9,10,11,12,13,15,16,17");
  EXPECT_EQ(lines[3 + 27 + 8 + 4], "18,19,20,21,22,23,24,25,26,27");
  EXPECT_EQ(lines.size(), 3u + 27 + 8 + 5);
}

TEST(IoWriteInp, NoSurfaceSetWithoutSurfaceNodes) {
  TempDir dir;
  HexMesh m = perturbed_grid(1, 1);
  m.node_on_surface.clear();
  write_inp(dir / "m.inp", m);
  const std::string text = read_text(dir / "m.inp");
  EXPECT_EQ(text.find("NSURF"), std::string::npos);
  EXPECT_NE(text.find("\nfemesh hex mesh\n"), std::string::npos);
}

// Every data line has at most 16 entries of at most 20 characters, also for
// coordinates that need all 17 digits and exponents.
TEST(IoWriteInp, FieldWidthsAtMost20) {
  TempDir dir;
  HexMesh m = perturbed_grid(4, 3, 1e-3, Vec3(-0.0123, 0.0456, -7e-6));
  m.nodes[0] = Vec3(-1.2345678901234567e-300, std::numeric_limits<double>::max(),
                    -std::numeric_limits<double>::denorm_min());
  m.nodes[1] = Vec3(-0.0012345678901234567, -1.2345678901234567e17, 1.0 / 3.0);
  write_inp(dir / "m.inp", m);
  size_t num_data_lines = 0;
  for (const std::string& line : lines_of(read_text(dir / "m.inp"))) {
    if (line.empty() || line[0] == '*' || line == "femesh hex mesh") continue;
    ++num_data_lines;
    size_t entries = 0, start = 0;
    while (true) {
      const size_t comma = line.find(',', start);
      const std::string field =
          line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      EXPECT_LE(field.size(), 20u) << line;
      EXPECT_FALSE(field.empty()) << line;
      ++entries;
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    EXPECT_LE(entries, 16u) << line;
  }
  EXPECT_EQ(num_data_lines, 125u + 64u + 98u / 16 + 1);  // nodes, hexes, NSURF lines (98 nodes)
}

TEST(IoWriteInp, RoundTrip) {
  TempDir dir;
  const HexMesh m = perturbed_grid(6, 5, 25.0, Vec3(-40, 12, 0.5));
  write_inp(dir / "m.inp", m);
  const HexMesh back = read_hex_mesh(dir / "m.inp");
  ASSERT_EQ(back.num_nodes(), m.num_nodes());
  EXPECT_EQ(back.hexes, m.hexes);
  EXPECT_EQ(back.node_on_surface, m.node_on_surface);
  size_t num_exact = 0;
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    for (int d = 0; d < 3; ++d) {
      const double x = m.nodes[i][d], y = back.nodes[i][d];
      EXPECT_LE(std::abs(x - y), 1e-15 * std::abs(x)) << i;
      num_exact += x == y ? 1 : 0;
    }
  }
  // Coordinates of 0.1 <= |x| < 1e16 are exact; only a handful are smaller.
  EXPECT_GE(num_exact, 3 * m.nodes.size() - 10);
}

TEST(IoWriteInp, MeshioReadsIt) {
  if (!test::have_meshio()) GTEST_SKIP() << "python3 with meshio not available";
  TempDir dir;
  const HexMesh m = perturbed_grid(3, 9);
  write_inp(dir / "m.inp", m);
  std::string out;
  const int status = test::run_python(
      "import meshio, numpy as np\n"
      "m = meshio.read('" +
          (dir / "m.inp").string() +
          "')\n"
          "assert m.points.shape == (64, 3), m.points.shape\n"
          "assert len(m.cells) == 1 and m.cells[0].type == 'hexahedron', m.cells\n"
          "h = m.cells[0].data\n"
          "assert h.shape == (27, 8), h.shape\n"
          "assert list(h[0]) == [0, 1, 5, 4, 16, 17, 21, 20], h[0]\n"
          "print('ok', m.points[0].tolist())\n",
      out);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("ok"), std::string::npos) << out;
}

// Exact volume of a trilinear hex: 2 x 2 x 2 Gauss points integrate det J exactly.
double trilinear_volume(const HexMesh& m, const Hex& h) {
  const double g = 1.0 / std::sqrt(3.0);
  const double corner[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                               {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  double volume = 0;
  for (double r : {-g, g}) {
    for (double s : {-g, g}) {
      for (double t : {-g, g}) {
        Mat3 J = Mat3::Zero();
        for (size_t i = 0; i < 8; ++i) {
          const double* c = corner[i];
          const Vec3 grad(c[0] * (1 + s * c[1]) * (1 + t * c[2]),
                          (1 + r * c[0]) * c[1] * (1 + t * c[2]),
                          (1 + r * c[0]) * (1 + s * c[1]) * c[2]);
          J += m.nodes[static_cast<size_t>(h[i])] * grad.transpose() / 8.0;
        }
        volume += J.determinant();
      }
    }
  }
  return volume;
}

// CalculiX reads the file as written (compact exponents, 20-character fields,
// NSURF) and finds each element's volume: node order and coordinates arrive.
TEST(IoWriteInp, CalculixReadsIt) {
  if (!std::filesystem::exists("/usr/bin/ccx")) GTEST_SKIP() << "CalculiX (ccx) not installed";
  TempDir dir;
  // Coordinates near 1e-3 in metres: many need exponents or 16-digit fallbacks.
  const HexMesh m = perturbed_grid(2, 21, 1.7e-4, Vec3(-3.1e-4, 2.2e-5, 1e-6));
  write_inp(dir / "mesh.inp", m, {.heading = "CalculixReadsIt"});
  test::write_text(dir / "job.inp",
                   "*INCLUDE, INPUT=mesh.inp\n"
                   "*MATERIAL, NAME=BONE\n*ELASTIC\n17000e6, 0.3\n"
                   "*SOLID SECTION, ELSET=EALL, MATERIAL=BONE\n"
                   "*BOUNDARY\nNSURF, 1, 3\n"
                   "*STEP\n*STATIC\n*EL PRINT, ELSET=EALL\nEVOL\n*END STEP\n");
  const std::string cmd =
      "cd " + dir.path().string() + " && OMP_NUM_THREADS=1 /usr/bin/ccx -i job > ccx.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read_text(dir / "ccx.log");
  // job.dat: a header line " volume (element, volume) ..." then "id value" lines.
  std::istringstream dat(read_text(dir / "job.dat"));
  std::vector<double> volumes(m.hexes.size(), -1.0);
  bool in_block = false;
  for (std::string line; std::getline(dat, line);) {
    if (line.find("volume") != std::string::npos) {
      in_block = true;
      continue;
    }
    std::istringstream fields(line);
    long id = 0;
    double v = 0;
    if (in_block && fields >> id >> v && id >= 1 && id <= static_cast<long>(volumes.size())) {
      volumes[static_cast<size_t>(id - 1)] = v;
    }
  }
  for (size_t h = 0; h < m.hexes.size(); ++h) {
    const double expected = trilinear_volume(m, m.hexes[h]);
    EXPECT_NEAR(volumes[h], expected, 1e-5 * expected) << "element " << h + 1;
  }
}

TEST(IoWriteInp, UnwritablePathThrowsAndLeavesNoFile) {
  TempDir dir;
  const HexMesh m = perturbed_grid(1, 1);
  EXPECT_THROW(write_inp(dir / "no-such-dir" / "m.inp", m), InputError);
  EXPECT_THROW(write_inp(dir.path(), m), InputError);  // a directory
  // A name too long for the file system: the directory check passes, the open fails.
  EXPECT_THROW(write_inp(dir / (std::string(300, 'x') + ".inp"), m), InputError);
  EXPECT_EQ(dir.num_entries(), 0u);
}

TEST(IoWriteInp, BadMeshThrowsAndLeavesNoFile) {
  TempDir dir;
  HexMesh m = perturbed_grid(1, 1);
  m.nodes[3][1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(write_inp(dir / "m.inp", m), InputError);
  m = perturbed_grid(1, 1);
  m.hexes[0][2] = 8;
  EXPECT_THROW(write_inp(dir / "m.inp", m), InputError);
  m = perturbed_grid(1, 1);
  m.node_on_surface.pop_back();
  EXPECT_THROW(write_inp(dir / "m.inp", m), InputError);
  EXPECT_EQ(dir.num_entries(), 0u);
}

TEST(IoWriteInp, ReplacesAnExistingFile) {
  TempDir dir;
  test::write_text(dir / "m.inp", "old");
  write_inp(dir / "m.inp", perturbed_grid(1, 1));
  EXPECT_EQ(read_text(dir / "m.inp").rfind("*HEADING", 0), 0u);
  EXPECT_EQ(dir.num_entries(), 1u);
}

}  // namespace
}  // namespace femesh
