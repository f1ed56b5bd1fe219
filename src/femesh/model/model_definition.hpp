// The FE model definition: the rules a project stores, as values.
//
// A definition says how to find sets on a mesh (the nodes in a box, the faces
// of an exterior block face, ...), which material each element set gets, and
// what is fixed and loaded in which step. It is meshed-independent: the same
// definition is evaluated (model/evaluate_model.hpp) on every rebuild of the
// mesh, into the plain FeModel the writers format (model/fe_model.hpp).
//
// Parts and names. Every set, surface, section, boundary and load belongs to a
// part (`part`, the part's name; "" = the project's first part). Set and
// surface names are unique within their part (over node sets, element sets
// and surfaces together: one name, one thing); materials and steps are
// model-wide. The evaluated model prefixes each set and surface name with its
// part's name ("phalanx_fixed"), so two parts may both have a set "fixed".
// Every part also has (from add_part, reserved names): node sets `nodes` (all
// of them) and `surface_nodes` (those on the input surface, when it has one),
// element set `elements` (all of them) and surface `boundary` (every boundary
// face). A section over `elements` gives a part one material.
// Names are letters, digits and '_' starting with a letter (is_valid_name).
//
// Order. Sets are evaluated in the order stored; a union or difference may use
// only sets of its own kind and part stored before it. An element set by
// material holds the elements that sections over non-material element sets
// assign to that material.
//
// Ids in a NodeIds rule are 1-based and local to the part (for the first part
// they are the ids of the written deck; for a later part, the deck's id minus
// the part's node offset).
//
// Degrees of freedom: 1 = x, 2 = y, 3 = z (displacements of solid elements).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "femesh/core/types.hpp"

namespace femesh {

using Point3 = std::array<double, 3>;

// An exterior face of a building block: `side` 0..5 = u0 u1 v0 v1 w0 w1, the
// order of hex::kFaces (blocks/hex_convention.hpp), as `project show` prints.
struct BlockFaceRef {
  std::int32_t block = 0;
  int side = 0;
  bool operator==(const BlockFaceRef&) const = default;
};

// ---- node sets ---------------------------------------------------------------

namespace node_rule {
struct BlockFace {  // the nodes of an exterior block face
  BlockFaceRef face;
  bool operator==(const BlockFace&) const = default;
};
struct Box {  // nodes with min <= x <= max (componentwise)
  Point3 min{}, max{};
  bool surface_only = false;  // only nodes on the part's boundary (rubber-band selection)
  bool operator==(const Box&) const = default;
};
struct Sphere {  // nodes with |x - centre| <= radius
  Point3 centre{};
  double radius = 0;
  bool surface_only = false;
  bool operator==(const Sphere&) const = default;
};
// Nodes on the inner side of every plane: nx*x + ny*y + nz*z <= d for each (nx, ny, nz, d).
// The editor's rubber band: the four planes through the eye (or, in an
// orthographic view, along the view direction) and the band's edges, so the
// selection is the band's frustum through the whole depth, in any view.
struct Frustum {
  std::vector<std::array<double, 4>> planes;  // 1..6 planes
  bool surface_only = false;
  bool operator==(const Frustum&) const = default;
};
struct Nearest {  // the one node nearest to a point (lowest id on ties)
  Point3 point{};
  bool operator==(const Nearest&) const = default;
};
struct Ids {  // 1-based part-local node ids
  std::vector<Index> ids;
  bool operator==(const Ids&) const = default;
};
struct Union {  // the nodes of every named set (at least 2)
  std::vector<std::string> sets;
  bool operator==(const Union&) const = default;
};
struct Difference {  // the nodes of `a` that are not in `b`
  std::string a, b;
  bool operator==(const Difference&) const = default;
};
}  // namespace node_rule

using NodeSetRule =
    std::variant<node_rule::BlockFace, node_rule::Box, node_rule::Sphere, node_rule::Nearest,
                 node_rule::Ids, node_rule::Union, node_rule::Difference, node_rule::Frustum>;

struct NodeSetDef {
  std::string name;
  std::string part;
  NodeSetRule rule;
  bool operator==(const NodeSetDef&) const = default;
};

// ---- element sets ------------------------------------------------------------

namespace element_rule {
struct Blocks {  // the elements of these building blocks
  std::vector<std::int32_t> blocks;
  bool operator==(const Blocks&) const = default;
};
struct Box {
  Point3 min{}, max{};
  bool all_nodes = false;  // false: the element's centroid (corner mean) is inside
  bool operator==(const Box&) const = default;
};
struct Material {  // the elements assigned this material
  std::string material;
  bool operator==(const Material&) const = default;
};
}  // namespace element_rule

using ElementSetRule =
    std::variant<element_rule::Blocks, element_rule::Box, element_rule::Material>;

struct ElementSetDef {
  std::string name;
  std::string part;
  ElementSetRule rule;
  bool operator==(const ElementSetDef&) const = default;
};

// ---- surfaces (element faces on the part's boundary) ---------------------------

namespace surface_rule {
struct BlockFace {  // the element faces on an exterior block face
  BlockFaceRef face;
  bool operator==(const BlockFace&) const = default;
};
struct Box {  // boundary faces whose nodes are all inside the box
  Point3 min{}, max{};
  bool operator==(const Box&) const = default;
};
}  // namespace surface_rule

using SurfaceRule = std::variant<surface_rule::BlockFace, surface_rule::Box>;

struct SurfaceDef {
  std::string name;
  std::string part;
  SurfaceRule rule;
  bool operator==(const SurfaceDef&) const = default;
};

// ---- materials, sections, boundaries, loads, steps -------------------------------

// Isotropic linear elasticity (units consistent: N, mm, MPa, tonne/mm^3).
struct MaterialDef {
  std::string name;
  double youngs_modulus = 0;  // E > 0
  double poisson_ratio = 0;   // nu in (-1, 0.5)
  std::optional<double> density;
  bool operator==(const MaterialDef&) const = default;
};

// A material on an element set of a part.
struct SectionDef {
  std::string part;
  std::string element_set;
  std::string material;
  bool operator==(const SectionDef&) const = default;
};

// Degrees of freedom first_dof..last_dof (1..3) of a node set prescribed to
// `value` (0: fixed).
struct BoundaryDef {
  std::string part;
  std::string node_set;
  int first_dof = 1, last_dof = 3;
  double value = 0;
  bool operator==(const BoundaryDef&) const = default;
};

enum class ForceDistribution : std::uint8_t {
  equal,  // every node of the set gets total / #nodes
  area,   // weighted by each node's tributary boundary area (distribute_force.hpp)
};

// A total force spread over a node set.
struct ForceDef {
  std::string part;
  std::string node_set;
  Point3 total{};
  ForceDistribution distribution = ForceDistribution::equal;
  bool operator==(const ForceDef&) const = default;
};

// Uniform pressure on a surface, positive into the elements.
struct PressureDef {
  std::string part;
  std::string surface;
  double value = 0;
  bool operator==(const PressureDef&) const = default;
};

struct OutputDef {
  bool displacements = true;    // nodal U
  bool reaction_forces = true;  // nodal RF
  bool stresses = true;         // element S
  bool strains = false;         // element E
  bool operator==(const OutputDef&) const = default;
};

// A static step; its boundaries and loads add to those of earlier steps.
struct StepDef {
  std::string name;
  bool nlgeom = false;
  double time_period = 1.0;        // > 0
  double initial_increment = 1.0;  // in (0, time_period]
  double min_increment = 1e-5;     // in (0, initial_increment]
  int max_increments = 100;        // >= 1
  OutputDef output;
  std::vector<BoundaryDef> boundaries;
  std::vector<ForceDef> forces;
  std::vector<PressureDef> pressures;
  bool empty() const { return boundaries.empty() && forces.empty() && pressures.empty(); }
  bool operator==(const StepDef&) const = default;
};

struct ModelDefinition {
  std::vector<NodeSetDef> node_sets;
  std::vector<ElementSetDef> element_sets;
  std::vector<SurfaceDef> surfaces;
  std::vector<MaterialDef> materials;
  std::vector<SectionDef> sections;
  std::vector<BoundaryDef> boundaries;  // from the start (model data)
  std::vector<StepDef> steps;
  bool empty() const {
    return node_sets.empty() && element_sets.empty() && surfaces.empty() && materials.empty() &&
           sections.empty() && boundaries.empty() && steps.empty();
  }
  bool operator==(const ModelDefinition&) const = default;
};

// The sets every part has (add_part's whole-part sets), by their local names;
// evaluated as "<part>_<name>".
inline constexpr std::string_view kPartNodesSet = "nodes";
inline constexpr std::string_view kPartSurfaceNodesSet = "surface_nodes";
inline constexpr std::string_view kPartElementsSet = "elements";
inline constexpr std::string_view kPartBoundarySurface = "boundary";

// Letters, digits and '_', starting with a letter, 1..40 characters (part
// prefix + '_' + name stays within Abaqus's 80).
inline bool is_valid_name(std::string_view s) {
  if (s.empty() || s.size() > 40) return false;
  auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  if (!letter(s[0])) return false;
  for (char c : s) {
    if (!letter(c) && !(c >= '0' && c <= '9') && c != '_') return false;
  }
  return true;
}

}  // namespace femesh
