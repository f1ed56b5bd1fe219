// The finite element model: what a solver deck holds, as plain data.
//
// A model is evaluated: every set is a list of ids, every load a list of
// values. The rules that produce it (a box of surface nodes, a force spread by
// area, ...) live in the project's model definition (model/model_definition.hpp)
// and are evaluated into an FeModel after meshing; the writers (io/write_*.hpp)
// only format an FeModel, so that every format carries the same model.
//
// Numbering: nodes and elements are 0-based indices into the model's arrays;
// writers add 1 (Abaqus, FEBio and Gmsh ids start at 1). Parts occupy
// consecutive ranges of both, in part order, so a part's ids are its local
// ids plus an offset and the ids of a model never depend on the writer.
//
// Names: sets, surfaces and materials have names of letters, digits and '_'
// starting with a letter (what Abaqus, CalculiX, FEBio and Gmsh all accept
// unquoted), unique in their kind across the model; the evaluation prefixes
// each name with its part's name ("phalanx_fixed").
//
// Element faces are numbered 0..5 as Abaqus's S1..S6 of a C3D8 / C3D20
// (corner numbers 1-based as in the Abaqus manual):
//   S1 = 1-2-3-4, S2 = 5-8-7-6, S3 = 1-5-6-2, S4 = 2-6-7-3, S5 = 3-7-8-4,
//   S6 = 4-8-5-1 (Abaqus's orders, whose right-hand normals point into the
//   element). model/element_faces.hpp has the table, outward oriented.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "femesh/core/element_faces.hpp"
#include "femesh/core/types.hpp"

namespace femesh {

enum class ElementType : std::uint8_t {
  C3D8,    // trilinear hex, full integration (2x2x2)
  C3D8R,   // trilinear hex, reduced integration (1 point, hourglass control)
  C3D8I,   // trilinear hex with incompatible modes (bending without locking)
  C3D20,   // serendipity quadratic hex, 3x3x3 points
  C3D20R,  // serendipity quadratic hex, reduced integration (2x2x2)
};

// 8 or 20.
constexpr int nodes_per_element(ElementType t) {
  return t == ElementType::C3D20 || t == ElementType::C3D20R ? 20 : 8;
}

// One surface or body of the model (a bone, an implant), meshed on its own.
struct FePart {
  std::string name;
  ElementType element_type = ElementType::C3D8;
  Index first_node = 0, num_nodes = 0;        // its range in FeModel::nodes
  Index first_element = 0, num_elements = 0;  // its range of model element indices
  // num_elements * nodes_per_element(element_type) model node indices, in
  // Abaqus order (the 8 corners as C3D8 = VTK_HEXAHEDRON, then for C3D20 the
  // 12 mid-edge nodes 9..20: edges 1-2, 2-3, 3-4, 4-1, 5-6, 6-7, 7-8, 8-5,
  // 1-5, 2-6, 3-7, 4-8, which is also VTK_QUADRATIC_HEXAHEDRON's order).
  std::vector<Index> connectivity;
  // num_elements: the building block each element came from (empty: unknown).
  std::vector<Index> element_block;
};

struct NodeSet {
  std::string name;
  std::vector<Index> nodes;  // model node indices, sorted, unique, non-empty
};

struct ElementSet {
  std::string name;
  std::vector<Index> elements;  // model element indices, sorted, unique, non-empty
};

// Element faces on the boundary, for pressure and contact.
struct FeSurface {
  std::string name;
  std::vector<ElementFace> faces;  // sorted by (element, face), unique, non-empty
};

// Isotropic linear elasticity. Units are the user's (consistent: N, mm, MPa,
// and tonne/mm^3 for the density, in the biomechanics convention).
struct ElasticMaterial {
  std::string name;
  double youngs_modulus = 0;  // > 0
  double poisson_ratio = 0;   // in (-1, 0.5)
  std::optional<double> density;
};

// A material assigned to an element set (Abaqus *SOLID SECTION, an FEBio
// domain). Every element has exactly one section.
struct SolidSection {
  std::string element_set;
  std::string material;
};

// Degrees of freedom first_dof..last_dof (1 = x, 2 = y, 3 = z) of every node
// of a set are prescribed to `value` (0: fixed).
struct DisplacementBoundary {
  std::string node_set;
  int first_dof = 1, last_dof = 3;
  double value = 0;
};

// Concentrated forces on nodes: forces[i] acts on nodes[i]. A total force
// spread over a set is evaluated into this (model/distribute_force.hpp).
struct NodalForces {
  std::string name;          // what it came from, for comments and errors
  std::string node_set;      // the set the nodes belong to
  std::vector<Index> nodes;  // model node indices
  std::vector<Vec3> forces;  // one per node
};

// Uniform pressure on a surface, positive into the element (Abaqus P).
struct PressureLoad {
  std::string surface;
  double pressure = 0;
};

struct OutputRequests {
  bool displacements = true;    // nodal U
  bool reaction_forces = true;  // nodal RF
  bool stresses = true;         // element S
  bool strains = false;         // element E
  // Sets whose results also go to the solver's text output (the .dat of
  // CalculiX and Abaqus: *NODE PRINT of U and RF with totals, *EL PRINT of S
  // and E as requested above); the whole model always goes to the results
  // file (*NODE FILE / *EL FILE). Names of node sets / element sets.
  std::vector<std::string> print_node_sets;
  std::vector<std::string> print_element_sets;
};

// A static step (*STATIC). Boundaries and loads of a step are in addition to
// those of the model data and the earlier steps (Abaqus's propagation).
struct Step {
  std::string name;
  bool nlgeom = false;
  double time_period = 1.0;
  double initial_increment = 1.0;  // <= time_period
  double min_increment = 1e-5;
  int max_increments = 100;
  std::vector<DisplacementBoundary> boundaries;
  std::vector<NodalForces> forces;
  std::vector<PressureLoad> pressures;
  OutputRequests output;
};

struct FeModel {
  std::string heading;
  std::vector<Vec3> nodes;  // every part's nodes, part after part
  std::vector<FePart> parts;
  std::vector<NodeSet> node_sets;
  std::vector<ElementSet> element_sets;
  std::vector<FeSurface> surfaces;
  std::vector<ElasticMaterial> materials;
  std::vector<SolidSection> sections;
  std::vector<DisplacementBoundary> boundaries;  // model data: from the start
  std::vector<Step> steps;

  Index num_nodes() const { return static_cast<Index>(nodes.size()); }
  Index num_elements() const {
    return parts.empty() ? 0 : parts.back().first_element + parts.back().num_elements;
  }
};

}  // namespace femesh
