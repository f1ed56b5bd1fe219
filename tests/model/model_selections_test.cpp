// Node sets, element sets, surfaces and force distribution on meshed parts,
// against brute force over the mesh: two unit-cube blocks side by side
// (block 0 at x in [0,1], block 1 at x in [1,2]), 4 divisions a chain,
// meshed by generate_multiblock_mesh (its real exterior block faces).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "../blocks/block_test_support.hpp"
#include "femesh/core/error.hpp"
#include "femesh/model/add_part.hpp"
#include "femesh/model/distribute_force.hpp"
#include "femesh/core/element_faces.hpp"
#include "femesh/model/part_topology.hpp"
#include "femesh/model/select_elements.hpp"
#include "femesh/model/select_faces.hpp"
#include "femesh/model/select_nodes.hpp"

namespace femesh {
namespace {

constexpr int kDiv = 4;

struct Fixture {
  MultiblockMesh mb;
  FeModel model;
  PartTopology topo;
};

// Two parts when `second` is set (the first a copy of the same mesh), so that
// the selections are checked on a part with non-zero offsets.
Fixture make(ElementType type = ElementType::C3D8, bool second = false) {
  Fixture f;
  PhaseLog log;
  f.mb = generate_multiblock_mesh(test::block_grid(2, 1, 1, kDiv), nullptr, {}, log);
  if (second) add_part(f.model, f.mb.mesh, {.name = "first"});
  const AddedPart a = add_part(f.model, f.mb.mesh, {.name = "bone", .element_type = type});
  f.topo = part_topology(f.model, a.part, f.mb.exterior_faces);
  return f;
}

const FePart& part(const Fixture& f) { return f.model.parts[f.topo.part]; }

std::vector<Index> brute_nodes(const Fixture& f, const std::function<bool(const Vec3&)>& keep) {
  std::vector<Index> out;
  const FePart& p = part(f);
  for (Index i = p.first_node; i < p.first_node + p.num_nodes; ++i)
    if (keep(f.model.nodes[i])) out.push_back(i);
  return out;
}

TEST(ModelSelections, BoxAndSphereSelectWhatBruteForceSelects) {
  for (bool second : {false, true}) {
    const Fixture f = make(ElementType::C3D8, second);
    const node_rule::Box box{{0.2, -1, 0.4}, {1.3, 0.6, 2}, false};
    const auto inside = [&](const Vec3& x) { return in_box(x, box.min, box.max); };
    EXPECT_EQ(select_nodes(box, f.model, f.topo, {}, "box"), brute_nodes(f, inside));
    // Surface only: the nodes inside on the outer boundary of the 2x1x1 box.
    const auto on_outside = [](const Vec3& x) {
      return x[0] < 1e-12 || x[0] > 2 - 1e-12 || x[1] < 1e-12 || x[1] > 1 - 1e-12 || x[2] < 1e-12 ||
             x[2] > 1 - 1e-12;
    };
    const std::vector<Index> surface =
        select_nodes(node_rule::Box{box.min, box.max, true}, f.model, f.topo, {}, "box");
    EXPECT_EQ(surface, brute_nodes(f, [&](const Vec3& x) { return inside(x) && on_outside(x); }));
    EXPECT_LT(surface.size(), brute_nodes(f, inside).size());

    const node_rule::Sphere sphere{{2, 1, 1}, 0.6, false};
    EXPECT_EQ(select_nodes(sphere, f.model, f.topo, {}, "sphere"),
              brute_nodes(f, [](const Vec3& x) { return (x - Vec3(2, 1, 1)).norm() <= 0.6; }));
    // Nearest: node (1, 0.5, 0.5) of the shared face is a grid node.
    const std::vector<Index> nearest =
        select_nodes(node_rule::Nearest{{1.01, 0.49, 0.52}}, f.model, f.topo, {}, "n");
    ASSERT_EQ(nearest.size(), 1u);
    EXPECT_TRUE(f.model.nodes[nearest[0]].isApprox(Vec3(1, 0.5, 0.5)));
    EXPECT_GE(nearest[0], part(f).first_node);
  }
}

TEST(ModelSelections, IdsUnionDifferenceAndEmptySelections) {
  const Fixture f = make(ElementType::C3D8, true);
  const Index base = part(f).first_node;
  EXPECT_GT(base, 0);
  EXPECT_EQ(select_nodes(node_rule::Ids{{3, 1, 3}}, f.model, f.topo, {}, "ids"),
            (std::vector<Index>{base, base + 2}));
  EXPECT_THROW(select_nodes(node_rule::Ids{{part(f).num_nodes + 1}}, f.model, f.topo, {}, "ids"),
               InputError);
  const NamedIds earlier = {{"a", {base, base + 1, base + 2}}, {"b", {base + 2, base + 5}}};
  EXPECT_EQ(select_nodes(node_rule::Union{{"a", "b"}}, f.model, f.topo, earlier, "u"),
            (std::vector<Index>{base, base + 1, base + 2, base + 5}));
  EXPECT_EQ(select_nodes(node_rule::Difference{"a", "b"}, f.model, f.topo, earlier, "d"),
            (std::vector<Index>{base, base + 1}));
  try {
    select_nodes(node_rule::Box{{5, 5, 5}, {6, 6, 6}, false}, f.model, f.topo, {},
                 "node set 'far' of part 'bone'");
    ADD_FAILURE() << "an empty box was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "node set 'far' of part 'bone'");
    EXPECT_NE(e.reason().find("empty selection"), std::string::npos) << e.what();
  }
  EXPECT_THROW(select_nodes(node_rule::Difference{"b", "b"}, f.model, f.topo, {{"b", {base}}}, "d"),
               InputError);
}

TEST(ModelSelections, BlockFaceNodesAndOutwardFaces) {
  for (ElementType type : {ElementType::C3D8, ElementType::C3D20}) {
    const Fixture f = make(type, true);
    // Block 0's u=0 face is the plane x = 0.
    const std::vector<Index> nodes =
        select_nodes(node_rule::BlockFace{{0, 0}}, f.model, f.topo, {}, "face");
    const size_t corners = (kDiv + 1) * (kDiv + 1);
    const size_t mid_edges = 2 * kDiv * (kDiv + 1);
    EXPECT_EQ(nodes.size(), type == ElementType::C3D8 ? corners : corners + mid_edges);
    EXPECT_EQ(nodes, brute_nodes(f, [](const Vec3& x) { return std::abs(x[0]) < 1e-12; }));

    const std::vector<ElementFace> faces =
        select_faces(surface_rule::BlockFace{{0, 0}}, f.model, f.topo, "face");
    ASSERT_EQ(faces.size(), static_cast<size_t>(kDiv * kDiv));
    std::array<Index, 8> fn{};
    for (const ElementFace& face : faces) {
      element_face_nodes(part(f), face.element - part(f).first_element, face.face, fn);
      const Vec3 n = (f.model.nodes[fn[2]] - f.model.nodes[fn[0]])
                         .cross(f.model.nodes[fn[3]] - f.model.nodes[fn[1]]);
      EXPECT_LT(n[0], 0) << "the face on x = 0 points outward, along -x";
    }
    // The shared face between the blocks is not exterior.
    EXPECT_THROW(select_faces(surface_rule::BlockFace{{0, 1}}, f.model, f.topo, "face"),
                 InputError);
    // A box around the top (z = 1): the boundary faces there, 2 blocks x kDiv^2.
    const std::vector<ElementFace> top =
        select_faces(surface_rule::Box{{-1, -1, 0.99}, {3, 3, 1.01}}, f.model, f.topo, "top");
    EXPECT_EQ(top.size(), static_cast<size_t>(2 * kDiv * kDiv));
  }
}

TEST(ModelSelections, ElementSetsByBlockBoxAndMaterial) {
  const Fixture f = make(ElementType::C3D8, true);
  const FePart& p = part(f);
  const std::vector<Index> block1 =
      select_elements(element_rule::Blocks{{1}}, f.model, f.topo, {}, "b");
  EXPECT_EQ(block1.size(), static_cast<size_t>(kDiv * kDiv * kDiv));
  for (Index e : block1) EXPECT_EQ(p.element_block[e - p.first_element], 1);
  EXPECT_THROW(select_elements(element_rule::Blocks{{7}}, f.model, f.topo, {}, "b"), InputError);

  // Centroids in x <= 0.5: the first 2 columns of cells (a quarter of the
  // elements); every node in x <= 0.4: the first column only.
  const element_rule::Box box{{-1, -1, -1}, {0.5, 2, 2}, false};
  const std::vector<Index> by_centroid = select_elements(box, f.model, f.topo, {}, "box");
  EXPECT_EQ(by_centroid.size(), static_cast<size_t>(2 * kDiv * kDiv));  // 2 columns of 0.25
  const std::vector<Index> by_nodes =
      select_elements(element_rule::Box{box.min, {0.4, 2, 2}, true}, f.model, f.topo, {}, "box");
  EXPECT_EQ(by_nodes.size(), static_cast<size_t>(kDiv * kDiv));
  EXPECT_TRUE(
      std::includes(by_centroid.begin(), by_centroid.end(), by_nodes.begin(), by_nodes.end()));
  const NamedIds by_material = {{"bone", block1}};
  EXPECT_EQ(select_elements(element_rule::Material{"bone"}, f.model, f.topo, by_material, "m"),
            block1);
  EXPECT_THROW(select_elements(element_rule::Material{"steel"}, f.model, f.topo, by_material, "m"),
               InputError);
}

TEST(ModelSelections, ForcesSumToTheTotalAndFollowTheArea) {
  const Fixture f = make(ElementType::C3D8, true);
  const Vec3 total(3, -7, 100.0 / 3);
  // The x = 0 face: kDiv^2 faces of area 1/kDiv^2 each.
  const std::vector<Index> face =
      select_nodes(node_rule::BlockFace{{0, 0}}, f.model, f.topo, {}, "face");
  for (ForceDistribution d : {ForceDistribution::equal, ForceDistribution::area}) {
    const NodalForces nf = distribute_force(total, face, d, f.model, f.topo, "load");
    ASSERT_EQ(nf.forces.size(), face.size());
    Vec3 sum = Vec3::Zero();
    for (const Vec3& v : nf.forces) sum += v;
    EXPECT_LT((sum - total).norm(), 1e-13 * total.norm());
  }
  // By area on a uniform grid: a node inside the face carries 4 quarters of
  // faces of area 1/kDiv^2; the forces are proportional to the areas.
  const NodalForces nf =
      distribute_force(total, face, ForceDistribution::area, f.model, f.topo, "load");
  const std::vector<double> area = tributary_areas(f.model, f.topo);
  double sum_area = 0;
  for (Index n : face) sum_area += area[n - part(f).first_node];
  int inner_nodes = 0;
  for (size_t i = 0; i < face.size(); ++i) {
    const Vec3& x = f.model.nodes[face[i]];
    const double a = area[face[i] - part(f).first_node];
    EXPECT_NEAR(nf.forces[i].norm(), total.norm() * a / sum_area, 1e-12);
    if (x[1] > 1e-9 && x[1] < 1 - 1e-9 && x[2] > 1e-9 && x[2] < 1 - 1e-9) {
      EXPECT_NEAR(a, 1.0 / (kDiv * kDiv), 1e-14);
      ++inner_nodes;
    }
  }
  EXPECT_EQ(inner_nodes, (kDiv - 1) * (kDiv - 1));
  // A node inside the part cannot carry a force by area.
  const std::vector<Index> all = brute_nodes(f, [](const Vec3&) { return true; });
  EXPECT_THROW(distribute_force(total, all, ForceDistribution::area, f.model, f.topo, "load"),
               InputError);
  const NodalForces equal =
      distribute_force(total, all, ForceDistribution::equal, f.model, f.topo, "load");
  EXPECT_TRUE(equal.forces[0].isApprox(total / static_cast<double>(all.size())));
}

}  // namespace
}  // namespace femesh
