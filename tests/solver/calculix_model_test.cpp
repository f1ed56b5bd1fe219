// CalculiX solves the models femesh writes (write_inp_model, flat form), and
// its answers are right:
//  - a slender cantilever (a structured box, fixed at x = 0, a tip load): the
//    tip deflection within 2 % of Euler-Bernoulli with Timoshenko's shear
//    term, for C3D8I, C3D20 and C3D20R;
//  - a patch test on a distorted mesh under uniform pressure: the exact stress
//    in every element at every integration point, for C3D8 and C3D20;
//  - the phalanx (shared data, scale 1000) fixed at its proximal end with a
//    pressure on its distal end, linear and quadratic (mid-edge nodes on the
//    bone): the reactions balance the applied load p * (vector area);
//  - two bones as two parts: each part's sets keep their own nodes and each
//    part's reactions balance its own load.
// Skipped with a message when ccx (Debian calculix-ccx) or the data is absent.
#include <gtest/gtest.h>

#include <cmath>

#include "calculix_support.hpp"
#include "femesh/io/write_inp_model.hpp"
#include "femesh/mesh/mesh_surface.hpp"
#include "femesh/model/add_part.hpp"
#include "femesh/model/check_fe_model.hpp"
#include "femesh/surface/read_surface.hpp"
#include "io/io_test_support.hpp"
#include "support/structured_hex_grid.hpp"

namespace femesh {
namespace {

using test::DatTable;

#define REQUIRE_CCX() \
  if (!test::ccx_available()) GTEST_SKIP() << "ccx (Debian package calculix-ccx) is not installed"

// Writes the model as dir/job.inp, runs CalculiX, returns its .dat tables.
std::vector<DatTable> solve(const test::TempDir& dir, const FeModel& m) {
  write_inp_model(dir / "job.inp", m);
  const test::CcxRun run = test::run_ccx(dir.path(), "job");
  EXPECT_EQ(run.status, 0) << run.log.substr(run.log.size() > 3000 ? run.log.size() - 3000 : 0);
  EXPECT_EQ(run.log.find("*ERROR"), std::string::npos) << run.log;
  EXPECT_NE(run.log.find("Job finished"), std::string::npos) << run.log;
  return test::read_dat(dir / "job.dat");
}

Step static_step(std::vector<std::string> print_node_sets,
                 std::vector<std::string> print_element_sets = {}) {
  Step s;
  s.name = "load";
  s.output.print_node_sets = std::move(print_node_sets);
  s.output.print_element_sets = std::move(print_element_sets);
  return s;
}

Vec3 total_force(const std::vector<DatTable>& dat, const std::string& set) {
  const DatTable* t = test::find_table(dat, "total force", test::upper(set));
  if (t == nullptr || t->rows.empty() || t->rows.back().size() != 3) {
    ADD_FAILURE() << "no total force for set " << set;
    return Vec3::Constant(NAN);
  }
  return {t->rows.back()[0], t->rows.back()[1], t->rows.back()[2]};
}

// ---- cantilever ----------------------------------------------------------

struct CantileverCase {
  ElementType type;
  int cells_through_height;
};

class Cantilever : public ::testing::TestWithParam<CantileverCase> {};

TEST_P(Cantilever, TipDeflectionMatchesBeamTheory) {
  REQUIRE_CCX();
  const auto [type, n] = GetParam();
  const double length = 100, height = 10, e_modulus = 1e4, nu = 0.3, load = 10;
  const double cell = height / n;
  FeModel m;
  m.heading = "cantilever";
  add_part(m, test::structured_hex_grid(10 * n, n, n, {.cell_size = cell}),
           {.name = "beam", .element_type = type});
  m.node_sets.push_back(
      test::select_nodes(m, 0, "root", [](const Vec3& x) { return x.x() < 1e-9; }));
  const NodeSet tip =
      test::select_nodes(m, 0, "tip", [&](const Vec3& x) { return x.x() > length - 1e-9; });
  m.node_sets.push_back(tip);
  m.materials.push_back({"steelish", e_modulus, nu, std::nullopt});
  m.sections.push_back({"beam_elements", "steelish"});
  m.boundaries.push_back({"root", 1, 3, 0});
  Step step = static_step({"tip", "root"});
  // Consistent nodal loads of a uniform shear traction on the tip face's
  // square faces of area a: a/4 per corner for 4 nodes; -a/12 per corner and
  // a/3 per mid-edge node for 8 (serendipity).
  NodalForces f{"tip load", "tip", {}, {}};
  const FeSurface tip_faces =
      test::select_faces(m, 0, "tip_faces", [&](const Vec3& x) { return x.x() > length - 1e-9; });
  std::vector<double> share(m.nodes.size(), 0.0);
  const double traction = load / (height * height);
  for (const ElementFace& face : tip_faces.faces) {
    std::array<Index, 8> ids;
    const int k = test::face_nodes(m, 0, face.element, face.face, ids);
    for (int i = 0; i < k; ++i) share[ids[i]] += (k == 4 ? 0.25 : (i < 4 ? -1.0 / 12 : 1.0 / 3));
  }
  for (Index node : tip.nodes) {
    f.nodes.push_back(node);
    f.forces.push_back(Vec3(0, 0, -traction * cell * cell * share[node]));
  }
  step.forces.push_back(f);
  m.steps.push_back(step);

  test::TempDir dir;
  const std::vector<DatTable> dat = solve(dir, m);
  const DatTable* u = test::find_table(dat, "displacements", "TIP");
  ASSERT_NE(u, nullptr);
  ASSERT_EQ(u->rows.size(), tip.nodes.size());
  double mean_uz = 0;
  for (const auto& row : u->rows) mean_uz += row[3] / static_cast<double>(u->rows.size());

  const double inertia = height * height * height * height / 12;
  const double g_modulus = e_modulus / (2 * (1 + nu));
  const double kappa = 10 * (1 + nu) / (12 + 11 * nu);  // rectangle (Cowper)
  const double bending = load * std::pow(length, 3) / (3 * e_modulus * inertia);
  const double shear = load * length / (kappa * g_modulus * height * height);
  const double theory = bending + shear;
  EXPECT_NEAR(-mean_uz, theory, 0.02 * theory)
      << element_type_name(type) << ": Euler-Bernoulli " << bending << " + shear " << shear;
  // The root reactions balance the tip load.
  EXPECT_NEAR(total_force(dat, "root").z(), load, 1e-4 * load);
  std::printf("cantilever %s: tip %.6f, theory %.6f (error %.3f %%)\n", element_type_name(type),
              -mean_uz, theory, 100 * (-mean_uz / theory - 1));
}

INSTANTIATE_TEST_SUITE_P(ElementTypes, Cantilever,
                         ::testing::Values(CantileverCase{ElementType::C3D8I, 4},
                                           CantileverCase{ElementType::C3D20, 2},
                                           CantileverCase{ElementType::C3D20R, 2}),
                         [](const auto& info) { return element_type_name(info.param.type); });

// ---- patch test ------------------------------------------------------------

class PatchTest : public ::testing::TestWithParam<ElementType> {};

TEST_P(PatchTest, UniformPressureGivesTheExactStressEverywhere) {
  REQUIRE_CCX();
  const int n = 3;
  HexMesh mesh = test::structured_hex_grid(n, n, n, {.jitter = 0.25, .seed = 7});
  // Boundary nodes back onto the box's planes: the faces stay flat, the
  // elements distorted.
  for (Vec3& x : mesh.nodes) {
    for (int d = 0; d < 3; ++d) {
      const double r = std::round(x[d]);
      if (std::abs(x[d] - r) < 0.3 && (r == 0 || r == n)) x[d] = r;
    }
  }
  for (size_t i = 0; i < mesh.nodes.size(); ++i) {
    const Vec3& x = mesh.nodes[i];
    const bool on = mesh.node_on_surface[i] != 0;
    ASSERT_EQ(on, (x.array() == 0).any() || (x.array() == n).any()) << "node " << i;
  }
  FeModel m;
  add_part(m, mesh, {.name = "cube", .element_type = GetParam()});
  for (int d = 0; d < 3; ++d) {
    m.node_sets.push_back(test::select_nodes(m, 0, std::string("sym") + "xyz"[d],
                                             [d](const Vec3& x) { return x[d] == 0; }));
    m.boundaries.push_back({m.node_sets.back().name, d + 1, d + 1, 0});
  }
  m.surfaces.push_back(
      test::select_faces(m, 0, "pressed", [&](const Vec3& x) { return x.x() == n; }));
  ASSERT_EQ(m.surfaces.back().faces.size(), static_cast<size_t>(n * n));
  m.materials.push_back({"mat", 1000, 0.3, 1e-9});
  m.sections.push_back({"cube_elements", "mat"});
  const double p = 5;
  Step step = static_step({}, {"cube_elements"});
  step.pressures.push_back({"pressed", p});
  m.steps.push_back(step);

  test::TempDir dir;
  const std::vector<DatTable> dat = solve(dir, m);
  const DatTable* s = test::find_table(dat, "stresses", "CUBE_ELEMENTS");
  ASSERT_NE(s, nullptr);
  const size_t points = GetParam() == ElementType::C3D8 ? 8 : 27;
  ASSERT_EQ(s->rows.size(), points * n * n * n);
  double worst = 0;
  for (const auto& row : s->rows) {
    ASSERT_EQ(row.size(), 8u);  // element, point, sxx syy szz sxy sxz syz
    worst = std::max(worst, std::abs(row[2] + p));
    for (int c = 3; c < 8; ++c) worst = std::max(worst, std::abs(row[c]));
  }
  EXPECT_LT(worst, 1e-5 * p) << element_type_name(GetParam());
}

INSTANTIATE_TEST_SUITE_P(ElementTypes, PatchTest,
                         ::testing::Values(ElementType::C3D8, ElementType::C3D20),
                         [](const auto& info) { return element_type_name(info.param); });

// ---- bones -----------------------------------------------------------------

struct Bone {
  HexMesh mesh;
  TriangleSurface surface;
};

Bone mesh_bone(const std::string& file, double element_size) {
  const std::filesystem::path path = std::filesystem::path(FEMESH_SHARED_DATA) / "surfaces" / file;
  Bone b;
  b.surface = read_surface(path, {.scale = 1000}).surface;
  MeshSurfaceOptions options;
  options.block.alignment = BlockAlignment::principal;
  options.seeds.element_size = element_size;
  PhaseLog log;
  b.mesh = mesh_surface(b.surface, options, log).mesh;
  return b;
}

// Fixes the nodes in the lowest 5 % along the part's longest axis and presses
// on the boundary faces in the highest 5 %; returns the pressure's resultant.
Vec3 fix_and_press(FeModel& m, Index part, double p, Step& step) {
  const FePart& q = m.parts[part];
  Bounds b;
  for (Index i = q.first_node; i < q.first_node + q.num_nodes; ++i) b.add(m.nodes[i]);
  int axis = 0;
  b.size().maxCoeff(&axis);
  const double lo = b.min[axis] + 0.05 * b.size()[axis];
  const double hi = b.max[axis] - 0.05 * b.size()[axis];
  const std::string name = q.name;
  m.node_sets.push_back(
      test::select_nodes(m, part, name + "_fixed", [&](const Vec3& x) { return x[axis] <= lo; }));
  m.surfaces.push_back(
      test::select_faces(m, part, name + "_distal", [&](const Vec3& x) { return x[axis] >= hi; }));
  EXPECT_FALSE(m.surfaces.back().faces.empty());
  m.boundaries.push_back({name + "_fixed", 1, 3, 0});
  m.sections.push_back({name + "_elements", "bone"});
  step.pressures.push_back({name + "_distal", p});
  step.output.print_node_sets.push_back(name + "_fixed");
  return test::pressure_resultant(m, part, m.surfaces.back(), p);
}

std::string data_file(const std::string& file) {
  return (std::filesystem::path(FEMESH_SHARED_DATA) / "surfaces" / file).string();
}

class Phalanx : public ::testing::TestWithParam<ElementType> {};

TEST_P(Phalanx, ReactionsBalanceTheDistalPressure) {
  REQUIRE_CCX();
  if (!std::filesystem::exists(data_file("phalanx_index_proximal.vtp"))) {
    GTEST_SKIP() << "shared data absent: " << data_file("phalanx_index_proximal.vtp");
  }
  const Bone bone = mesh_bone("phalanx_index_proximal.vtp", 2.0);
  const ClosestPointIndex index(bone.surface);
  const SurfaceConstraint constraint{bone.surface, index};
  FeModel m;
  m.heading = "phalanx";
  const AddedPart added = add_part(
      m, bone.mesh, {.name = "phalanx", .element_type = GetParam(), .surface = &constraint});
  if (GetParam() == ElementType::C3D20) {
    EXPECT_GT(added.quadratic.num_on_surface, 0);
    EXPECT_EQ(added.quadratic.num_invalid, 0);
  }
  m.materials.push_back({"bone", 17000, 0.3, 1.9e-9});
  Step step = static_step({});
  const Vec3 applied = fix_and_press(m, 0, 2.0, step);
  m.steps.push_back(step);
  test::TempDir dir;
  const std::vector<DatTable> dat = solve(dir, m);
  const Vec3 reaction = total_force(dat, "phalanx_fixed");
  EXPECT_LT((reaction + applied).norm(), 1e-4 * applied.norm())
      << "reaction " << reaction.transpose() << ", applied " << applied.transpose();
  std::printf("phalanx %s: %d elements, |applied| %.6g, |reaction + applied| %.3g\n",
              element_type_name(GetParam()), m.num_elements(), applied.norm(),
              (reaction + applied).norm());
}

INSTANTIATE_TEST_SUITE_P(ElementTypes, Phalanx,
                         ::testing::Values(ElementType::C3D8, ElementType::C3D20),
                         [](const auto& info) { return element_type_name(info.param); });

TEST(TwoParts, EachPartKeepsItsSetsAndBalancesItsLoad) {
  REQUIRE_CCX();
  for (const char* f : {"phalanx_index_proximal.vtp", "lunate.vtp"}) {
    if (!std::filesystem::exists(data_file(f)))
      GTEST_SKIP() << "shared data absent: " << data_file(f);
  }
  FeModel m;
  m.heading = "two bones";
  add_part(m, mesh_bone("phalanx_index_proximal.vtp", 2.0).mesh, {.name = "phalanx"});
  add_part(m, mesh_bone("lunate.vtp", 2.0).mesh,
           {.name = "lunate", .element_type = ElementType::C3D8I});
  m.materials.push_back({"bone", 17000, 0.3, std::nullopt});
  Step step = static_step({});
  const Vec3 applied0 = fix_and_press(m, 0, 2.0, step);
  const Vec3 applied1 = fix_and_press(m, 1, 3.0, step);
  m.steps.push_back(step);
  test::TempDir dir;
  const std::vector<DatTable> dat = solve(dir, m);
  EXPECT_LT((total_force(dat, "phalanx_fixed") + applied0).norm(), 1e-4 * applied0.norm());
  EXPECT_LT((total_force(dat, "lunate_fixed") + applied1).norm(), 1e-4 * applied1.norm());
  // Each fixed set's printed nodes are its own part's, by model id.
  for (Index part = 0; part < 2; ++part) {
    const FePart& p = m.parts[part];
    const DatTable* forces = test::find_table(dat, "forces", test::upper(p.name + "_fixed"));
    ASSERT_NE(forces, nullptr);
    const NodeSet& set =
        *std::find_if(m.node_sets.begin(), m.node_sets.end(),
                      [&](const NodeSet& s) { return s.name == p.name + "_fixed"; });
    ASSERT_EQ(forces->rows.size(), set.nodes.size());
    for (size_t i = 0; i < set.nodes.size(); ++i) {
      const double id = forces->rows[i][0];
      EXPECT_EQ(id, set.nodes[i] + 1);
      EXPECT_GT(id, p.first_node);
      EXPECT_LE(id, p.first_node + p.num_nodes);
    }
  }
}

}  // namespace
}  // namespace femesh
