// The model definition: its checks (every bad input named), its JSON, and
// its evaluation on two meshed parts (offsets, prefixed names, sections,
// loads).
#include <gtest/gtest.h>

#include <limits>
#include <numeric>

#include "../blocks/block_test_support.hpp"
#include "femesh/core/error.hpp"
#include "femesh/mesh/generate_multiblock_mesh.hpp"
#include "femesh/model/check_fe_model.hpp"
#include "femesh/model/check_model_definition.hpp"
#include "femesh/model/evaluate_model.hpp"
#include "femesh/model/model_json.hpp"

namespace femesh {
namespace {

const std::vector<std::string> kParts = {"phalanx", "lunate"};

// A definition that checks out: a fixed end and a loaded end on each part.
ModelDefinition good_definition() {
  ModelDefinition d;
  d.node_sets.push_back({"fixed", "phalanx", node_rule::BlockFace{{0, 0}}});
  d.node_sets.push_back({"tip", "phalanx", node_rule::Box{{1.9, -1, -1}, {3, 2, 2}, true}});
  d.node_sets.push_back({"both", "phalanx", node_rule::Union{{"fixed", "tip"}}});
  d.node_sets.push_back({"fixed", "lunate", node_rule::BlockFace{{1, 1}}});
  d.element_sets.push_back({"left", "phalanx", element_rule::Blocks{{0}}});
  d.element_sets.push_back({"right", "phalanx", element_rule::Blocks{{1}}});
  d.element_sets.push_back({"soft", "phalanx", element_rule::Material{"marrow"}});
  d.surfaces.push_back({"top", "lunate", surface_rule::Box{{-1, -1, 0.99}, {3, 2, 2}}});
  d.materials.push_back({"bone", 17000, 0.3, 1.9e-9});
  d.materials.push_back({"marrow", 100, 0.45, std::nullopt});
  d.sections.push_back({"phalanx", "left", "bone"});
  d.sections.push_back({"phalanx", "right", "marrow"});
  d.boundaries.push_back({"", "fixed", 1, 3, 0});  // "": the first part
  d.boundaries.push_back({"lunate", "fixed", 1, 3, 0});
  StepDef s;
  s.name = "load";
  s.forces.push_back({"phalanx", "tip", {0, 0, -10}, ForceDistribution::area});
  s.pressures.push_back({"lunate", "top", 2.0});
  d.steps.push_back(s);
  return d;
}

// Expects check_model_definition to refuse `d`, naming `item` and `reason`.
void expect_refused(const ModelDefinition& d, const std::string& item, const std::string& reason,
                    const ModelCheckOptions& options = {}) {
  try {
    check_model_definition(d, kParts, options);
    ADD_FAILURE() << "accepted; expected " << item << ": " << reason;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(item), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
  }
}

TEST(ModelDefinition, EveryBadInputIsNamed) {
  EXPECT_NO_THROW(check_model_definition(good_definition(), kParts));
  ModelDefinition d = good_definition();
  d.boundaries[0].node_set = "fixd";
  expect_refused(d, "boundary 1", "unknown node set 'fixd'");
  d = good_definition();
  d.sections[0].material = "steel";
  expect_refused(d, "section 1", "unknown material 'steel'");
  d = good_definition();
  d.steps[0].pressures[0].surface = "bottom";
  expect_refused(d, "step 'load' pressure 1", "unknown surface 'bottom'");
  d = good_definition();
  d.node_sets.push_back({"tip", "phalanx", node_rule::Nearest{{0, 0, 0}}});
  expect_refused(d, "node set 'tip' of part 'phalanx'", "duplicate name");
  d = good_definition();
  d.materials.push_back({"bone", 1, 0.1, std::nullopt});
  expect_refused(d, "material 'bone'", "duplicate name");
  d = good_definition();
  d.node_sets.push_back({"nodes", "phalanx", node_rule::Nearest{{0, 0, 0}}});
  expect_refused(d, "node set 'nodes'", "reserved");
  d = good_definition();
  d.node_sets.push_back({"9lives", "phalanx", node_rule::Nearest{{0, 0, 0}}});
  expect_refused(d, "node set '9lives'", "not a valid name");
  d = good_definition();
  d.boundaries[0].last_dof = 4;
  expect_refused(d, "boundary 1", "outside 1..3");
  d = good_definition();
  d.boundaries[0].first_dof = 0;
  expect_refused(d, "boundary 1", "outside 1..3");
  d = good_definition();
  d.boundaries[0] = {"phalanx", "fixed", 3, 1, 0};
  expect_refused(d, "boundary 1", "is after the last");
  // A load on a set of another part.
  d = good_definition();
  d.steps[0].forces[0].part = "lunate";
  expect_refused(d, "step 'load' force 1", "'tip' is in part 'phalanx', not in part 'lunate'");
  d = good_definition();
  d.steps[0].forces[0].part = "carpus";
  expect_refused(d, "step 'load' force 1", "unknown part 'carpus'");
  d = good_definition();
  d.node_sets[2].rule = node_rule::Union{{"fixed", "later"}};
  expect_refused(d, "node set 'both'", "unknown node set 'later'");
  d = good_definition();
  d.materials[0].poisson_ratio = 0.5;
  expect_refused(d, "material 'bone'", "nu = 0.5");
  d = good_definition();
  d.materials[0].poisson_ratio = -1;
  expect_refused(d, "material 'bone'", "nu = -1");
  d = good_definition();
  d.materials[0].youngs_modulus = 0;
  expect_refused(d, "material 'bone'", "E = 0");
  d = good_definition();
  d.node_sets[1].rule = node_rule::Box{{1, 0, 0}, {0, 1, 1}, false};
  expect_refused(d, "node set 'tip'", "above its max");
  d = good_definition();
  d.sections.push_back({"phalanx", "soft", "bone"});
  expect_refused(d, "section 3", "chosen by material");
  // A step with nothing: allowed while defining, refused for solving.
  d = good_definition();
  StepDef empty;
  empty.name = "later";
  d.steps.push_back(empty);
  EXPECT_NO_THROW(check_model_definition(d, kParts));
  expect_refused(d, "step 'later'", "nothing", {.for_solving = true});
  d.steps.back().name = "load";
  expect_refused(d, "step 'load'", "duplicate name");
}

TEST(ModelDefinition, JsonRoundTripAndPointers) {
  const ModelDefinition d = good_definition();
  const nlohmann::json j = to_json(d);
  EXPECT_EQ(model_definition_from_json(j, "p.json", "/model"), d);
  EXPECT_EQ(to_json(model_definition_from_json(j)).dump(), j.dump());
  auto expect_pointer = [](const nlohmann::json& bad, const std::string& where) {
    try {
      (void)model_definition_from_json(bad, "p.json", "/model");
      ADD_FAILURE() << "accepted " << bad.dump();
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), where) << e.what();
    }
  };
  nlohmann::json bad = j;
  bad["node_sets"][1]["box"]["min"] = {1, 2};
  expect_pointer(bad, "p.json#/model/node_sets/1/box/min");
  bad = j;
  bad["node_sets"][0]["box"] = bad["node_sets"][1]["box"];
  expect_pointer(bad, "p.json#/model/node_sets/0");  // two rules
  bad = j;
  bad["steps"][0]["forces"][0]["distribution"] = "weighted";
  expect_pointer(bad, "p.json#/model/steps/0/forces/0/distribution");
  bad = j;
  bad["materials"][0]["youngs"] = 3;
  expect_pointer(bad, "p.json#/model/materials/0/youngs");
  bad = j;
  bad["boundaries"][0]["dofs"] = {1};
  expect_pointer(bad, "p.json#/model/boundaries/0/dofs");
}

struct TwoParts {
  MultiblockMesh a, b;
  // Views into a and b: call on the object that lives through the evaluation.
  std::vector<MeshedPart> parts() const {
    return {{"phalanx", ElementType::C3D8, &a.mesh, a.exterior_faces, nullptr},
            {"lunate", ElementType::C3D8R, &b.mesh, b.exterior_faces, nullptr}};
  }
};

TwoParts two_parts() {
  TwoParts t;
  PhaseLog log;
  t.a = generate_multiblock_mesh(test::block_grid(2, 1, 1, 3), nullptr, {}, log);
  t.b = generate_multiblock_mesh(test::block_grid(2, 1, 1, 2), nullptr, {}, log);
  return t;
}

const NodeSet& node_set(const FeModel& m, const std::string& name) {
  for (const NodeSet& s : m.node_sets)
    if (s.name == name) return s;
  throw std::runtime_error("no node set " + name);
}

TEST(ModelDefinition, EvaluatesTwoPartsWithOffsetsAndPrefixedNames) {
  const TwoParts t = two_parts();
  const FeModel m = evaluate_model(t.parts(), good_definition(), {.for_solving = true});
  EXPECT_NO_THROW(check_fe_model(m, "model"));
  ASSERT_EQ(m.parts.size(), 2u);
  const FePart& lunate = m.parts[1];
  EXPECT_EQ(lunate.first_node, t.a.mesh.num_nodes());
  EXPECT_EQ(lunate.element_type, ElementType::C3D8R);
  // Each part's "fixed" is its own, inside its own node range.
  const NodeSet& pf = node_set(m, "phalanx_fixed");
  const NodeSet& lf = node_set(m, "lunate_fixed");
  EXPECT_EQ(pf.nodes.size(), 16u);  // (3+1)^2 on block 0's u=0 face
  EXPECT_EQ(lf.nodes.size(), 9u);   // (2+1)^2 on block 1's u=1 face
  EXPECT_LT(pf.nodes.back(), lunate.first_node);
  EXPECT_GE(lf.nodes.front(), lunate.first_node);
  for (Index n : lf.nodes) EXPECT_NEAR(m.nodes[n][0], 2.0, 1e-12);
  EXPECT_EQ(node_set(m, "phalanx_both").nodes.size(),
            pf.nodes.size() + node_set(m, "phalanx_tip").nodes.size());
  // Sections: phalanx by its two sets; lunate, with none, the first material.
  ASSERT_EQ(m.sections.size(), 3u);
  EXPECT_EQ(m.sections[2].element_set, "lunate_elements");
  EXPECT_EQ(m.sections[2].material, "bone");
  // The element set by material holds block 1's elements.
  const auto soft = std::find_if(m.element_sets.begin(), m.element_sets.end(),
                                 [](const ElementSet& s) { return s.name == "phalanx_soft"; });
  ASSERT_NE(soft, m.element_sets.end());
  EXPECT_EQ(soft->elements.size(), 27u);
  // The step: forces summing to the total, on the tip; the pressure on lunate_top.
  ASSERT_EQ(m.steps.size(), 1u);
  ASSERT_EQ(m.steps[0].forces.size(), 1u);
  const NodalForces& f = m.steps[0].forces[0];
  EXPECT_EQ(f.node_set, "phalanx_tip");
  const Vec3 sum = std::accumulate(f.forces.begin(), f.forces.end(), Vec3(Vec3::Zero()));
  EXPECT_LT((sum - Vec3(0, 0, -10)).norm(), 1e-13);
  EXPECT_EQ(m.steps[0].pressures[0].surface, "lunate_top");
  EXPECT_EQ(m.steps[0].output.print_node_sets,
            (std::vector<std::string>{"lunate_fixed", "phalanx_fixed"}));
}

TEST(ModelDefinition, SectionsCoverEveryElementOnce) {
  const TwoParts t = two_parts();
  ModelDefinition d = good_definition();
  d.sections.pop_back();  // block 1 of the phalanx has no section
  try {
    (void)evaluate_model(t.parts(), d);
    ADD_FAILURE() << "elements without a section were accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "part 'phalanx'");
    EXPECT_NE(e.reason().find("27 element(s) have no section"), std::string::npos) << e.what();
  }
  d = good_definition();
  d.sections.push_back({"phalanx", "elements", "bone"});
  try {
    (void)evaluate_model(t.parts(), d);
    ADD_FAILURE() << "elements in two sections were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(e.reason().find("two sections"), std::string::npos) << e.what();
  }
}

TEST(ModelDefinition, EmptySelectionsAndSubsetsOfParts) {
  const TwoParts t = two_parts();
  ModelDefinition d = good_definition();
  d.node_sets.push_back({"far", "lunate", node_rule::Sphere{{50, 50, 50}, 1, false}});
  try {
    (void)evaluate_model(t.parts(), d);
    ADD_FAILURE() << "an empty sphere was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "node set 'far' of part 'lunate'");
  }
  // Meshing only the phalanx skips the lunate's items, the bad sphere too.
  const FeModel m = evaluate_model({t.parts()[0]}, d, {.all_parts = kParts});
  EXPECT_EQ(m.parts.size(), 1u);
  EXPECT_NO_THROW(node_set(m, "phalanx_tip"));
  EXPECT_THROW(node_set(m, "lunate_fixed"), std::runtime_error);
  // A block face that is not exterior (block 0's u=1 face is shared).
  d = good_definition();
  d.node_sets[0].rule = node_rule::BlockFace{{0, 1}};
  EXPECT_THROW((void)evaluate_model(t.parts(), d), InputError);
}

// The rubber band's frustum rule: read and written as it was, checked (1 to 6
// planes, finite, non-zero normals), each refusal naming the set.
TEST(ModelDefinition, FrustumRuleRoundTripAndChecks) {
  ModelDefinition d = good_definition();
  d.node_sets.push_back(
      {"band", "phalanx", node_rule::Frustum{{{0, 0, 1, 5}, {0.6, 0.8, 0, -2.5}}, true}});
  EXPECT_NO_THROW(check_model_definition(d, kParts));
  const nlohmann::json j = to_json(d);
  EXPECT_EQ(model_definition_from_json(j), d);
  EXPECT_EQ(j["node_sets"].back()["frustum"]["planes"][1][3], -2.5);
  auto with = [&](std::vector<std::array<double, 4>> planes) {
    ModelDefinition b = good_definition();
    b.node_sets.push_back({"band", "phalanx", node_rule::Frustum{std::move(planes), false}});
    return b;
  };
  expect_refused(with({}), "band", "1 to 6 planes");
  expect_refused(with(std::vector<std::array<double, 4>>(7, {1, 0, 0, 1})), "band",
                 "1 to 6 planes");
  expect_refused(with({{0, 0, 0, 1}}), "band", "normal");
  expect_refused(with({{1, 0, 0, std::numeric_limits<double>::infinity()}}), "band", "frustum");
}

}  // namespace
}  // namespace femesh
