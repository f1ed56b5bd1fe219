// Re-fitting a template project to another subject (project/refit_project.hpp):
// a 3-block phalanx template with a node set on a block face, re-fitted to the
// shared phalanx scaled anisotropically and bent, builds a valid mesh whose
// deck has the set, on the right end of the new bone; a lunate is refused.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "femesh/core/error.hpp"
#include "femesh/project/build_project.hpp"
#include "femesh/project/export_project.hpp"
#include "femesh/project/refit_project.hpp"
#include "femesh/surface/read_surface.hpp"

namespace femesh {
namespace {

namespace fs = std::filesystem;

const fs::path kData = FEMESH_SHARED_DATA;
const fs::path kPhalanx = kData / "surfaces" / "phalanx_index_proximal.vtp";

void write_stl(const fs::path& path, const TriangleSurface& s) {
  std::ofstream out(path);
  out.precision(10);
  out << "solid bent\n";
  for (const Tri& t : s.triangles) {
    out << " facet normal 0 0 0\n  outer loop\n";
    for (int c = 0; c < 3; ++c) {
      const Vec3& p = s.points[static_cast<std::size_t>(t[c])];
      out << "   vertex " << p[0] << " " << p[1] << " " << p[2] << "\n";
    }
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid bent\n";
}

struct Frame {
  Vec3 centre;
  Eigen::Matrix3d axes;  // columns: principal axes, the longest last
};

Frame principal_frame(const std::vector<Vec3>& pts) {
  Frame f{Vec3::Zero(), Eigen::Matrix3d::Identity()};
  for (const Vec3& p : pts) f.centre += p;
  f.centre /= static_cast<double>(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& p : pts) cov += (p - f.centre) * (p - f.centre).transpose();
  f.axes = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors();
  return f;
}

// The phalanx stretched 1.15 x along its length, 0.9 and 1.05 across, and
// bent by 25 degrees over its length in the plane of its two longest axes.
TriangleSurface bent_phalanx(const TriangleSurface& s) {
  const Frame f = principal_frame(s.points);
  double half = 0;
  for (const Vec3& p : s.points) half = std::max(half, std::abs((p - f.centre).dot(f.axes.col(2))));
  const double length = 2 * half * 1.15;
  const double radius = length / (25.0 * std::numbers::pi / 180.0);
  TriangleSurface out = s;
  for (Vec3& p : out.points) {
    const Vec3 local = f.axes.transpose() * (p - f.centre);
    const double a = local[0] * 0.9, b = local[1] * 1.05, along = local[2] * 1.15;
    // Bend: the long axis becomes an arc of this radius, b measured towards its centre.
    const double phi = along / radius;
    const double bent_along = (radius - b) * std::sin(phi);
    const double bent_b = radius - (radius - b) * std::cos(phi);
    p = f.centre + f.axes * Vec3(a, bent_b, bent_along);
  }
  return out;
}

class Refit : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kPhalanx)) GTEST_SKIP() << kPhalanx << " is absent";
    dir = fs::temp_directory_path() / ("femesh_refit_" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }

  // One block around the phalanx split twice along its longest axis, and a
  // node set on the block face at that axis' low end.
  fs::path make_template(int& long_axis) {
    ProjectFile p = new_project_from_surface(kPhalanx, 1000, {}, {.element_size = 2.0});
    p.name = "phalanx";
    // Copies: History::apply reallocates its states.
    const BlockStructure s0 = p.blocks();
    const BlockId first_block = s0.block_ids().front();
    std::array<Vec3, 8> corners;
    for (int c = 0; c < 8; ++c) corners[c] = s0.vertex(s0.block(first_block).vertices[c]).position;
    auto corner = [&](int c) { return corners[c]; };
    const std::array<double, 3> len = {(corner(1) - corner(0)).norm(),
                                       (corner(3) - corner(0)).norm(),
                                       (corner(4) - corner(0)).norm()};
    long_axis = static_cast<int>(std::max_element(len.begin(), len.end()) - len.begin());
    p.history.apply(SplitBlock{first_block, long_axis, std::nullopt, 1.0 / 3});
    // Split the larger of the two again.
    const BlockStructure s1 = p.history.current();
    BlockId larger = s1.block_ids().front();
    double best = 0;
    for (BlockId id : s1.block_ids()) {
      const Block& bb = s1.block(id);
      const int far = long_axis == 0 ? 1 : long_axis == 1 ? 3 : 4;
      const double l =
          (s1.vertex(bb.vertices[far]).position - s1.vertex(bb.vertices[0]).position).norm();
      if (l > best) best = l, larger = id;
    }
    p.history.apply(SplitBlock{larger, long_axis, std::nullopt, 0.5});
    EXPECT_EQ(p.blocks().num_blocks(), 3);
    // The block whose low end along the axis is lowest: the set's face is its side 2*axis.
    const BlockStructure& s = p.blocks();
    const Vec3 dir_axis = (corner(long_axis == 0   ? 1
                                  : long_axis == 1 ? 3
                                                   : 4) -
                           corner(0))
                              .normalized();
    BlockId first = s.block_ids().front();
    double lowest = 1e300;
    for (BlockId id : s.block_ids()) {
      const double d = s.vertex(s.block(id).vertices[0]).position.dot(dir_axis);
      if (d < lowest) lowest = d, first = id;
    }
    p.model.node_sets.push_back(
        {"fixed", p.name, node_rule::BlockFace{{first.value, 2 * long_axis}}});
    p.model.node_sets.push_back({"middle", p.name, node_rule::Sphere{{0, 0, 0}, 4.0, false}});
    // The sphere around the surface's centre (in mm).
    const LoadedSurface ls = read_surface(kPhalanx, {.scale = 1000});
    const Vec3 c = principal_frame(ls.surface.points).centre;
    std::get<node_rule::Sphere>(p.model.node_sets.back().rule).centre = {c[0], c[1], c[2]};
    const fs::path t = dir / "template.femesh.json";
    p.surface = path_for_project(kPhalanx, t);
    write_project(t, p);
    return t;
  }

  fs::path dir;
};

TEST_F(Refit, BentAnisotropicPhalanxBuildsAValidMeshWithTheSet) {
  int long_axis = 0;
  const fs::path t = make_template(long_axis);
  const LoadedSurface original = read_surface(kPhalanx, {.scale = 1000});
  const TriangleSurface bent = bent_phalanx(original.surface);
  const fs::path stl = dir / "bent.stl";
  write_stl(stl, bent);

  const fs::path out = dir / "subject" / "bent.femesh.json";
  fs::create_directories(out.parent_path());
  const RefitResult r = refit_project(t, stl, {.scale = 1.0, .deform = true}, out);
  const Registration& g = r.report.registration;
  // The spline fits the bend better than the affine map can.
  ASSERT_TRUE(g.deformed.has_value());
  EXPECT_LT(g.deformed->mean, g.affine.mean);
  EXPECT_LT(g.residual.mean, 0.01 * g.target_size);
  EXPECT_EQ(r.report.vertices_mapped, r.project.blocks().vertex_ids().size());
  // Structure, divisions and the model kept; the history a note.
  const ProjectFile tp = read_project(t);
  EXPECT_EQ(r.project.blocks().num_blocks(), 3);
  EXPECT_EQ(r.project.blocks().seeds, tp.blocks().seeds);
  ASSERT_EQ(r.project.model.node_sets.size(), 2u);
  EXPECT_EQ(r.project.model.node_sets[0], tp.model.node_sets[0]);  // by block face: unchanged
  EXPECT_NE(r.project.model.node_sets[1], tp.model.node_sets[1]);  // the sphere moved
  ASSERT_EQ(r.project.notes.size(), 2u);
  EXPECT_NE(r.project.notes[1].find("2 steps"), std::string::npos) << r.project.notes[1];
  EXPECT_NE(r.project.notes[1].find("split_block"), std::string::npos) << r.project.notes[1];

  write_project(out, r.project);
  const ProjectFile p = read_project(out);
  PhaseLog log;
  const ProjectBuildResult b = build_project(p, out, log);
  EXPECT_GT(b.mesh.num_hexes(), 1000);
  EXPECT_EQ(b.summary.num_invalid, 0);
  EXPECT_GT(b.summary[HexMetric::scaled_jacobian].min, 0.0);

  const fs::path inp = dir / "subject" / "bent.inp";
  write_project_export(inp, ExportFormat::inp, p, out, [&]() -> const MeshingResult& { return b; });
  std::ifstream in(inp);
  std::stringstream text;
  text << in.rdbuf();
  const std::string deck = text.str();
  const auto at = deck.find("*NSET, NSET=phalanx_fixed\n");
  ASSERT_NE(at, std::string::npos);
  // The set's first line of ids is not empty.
  const auto line_end = deck.find('\n', at);
  const std::string ids = deck.substr(line_end + 1, deck.find('\n', line_end + 1) - line_end - 1);
  EXPECT_FALSE(ids.empty());
  EXPECT_NE(ids[0], '*');
}

TEST_F(Refit, RefusesADifferentBone) {
  const fs::path lunate = kData / "cohort" / "ControlSample1_R_Lunate.vtk";
  if (!fs::exists(lunate)) GTEST_SKIP() << lunate << " is absent";
  int long_axis = 0;
  const fs::path t = make_template(long_axis);
  try {
    refit_project(t, lunate, {}, dir / "x.femesh.json");
    FAIL() << "a phalanx template was fitted to a lunate";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), lunate.string());
    EXPECT_NE(std::string(e.what()).find("does not fit the template"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace femesh
