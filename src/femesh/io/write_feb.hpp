// Writing an FE model as an FEBio input file, format 4.0 (.feb), atomically.
//
//   <febio_spec version="4.0">
//   <Module type="solid"/>
//   <Control>        static analysis; time steps and step size from the first
//                    step (or 1 x 1.0), solver type "solid"
//   <Material>       one "isotropic elastic" per material: density (1 when not
//                    given), E, v
//   <Mesh>           <Nodes name="<part>"> per part (model ids), <Elements
//                    type="hex8|hex20" name=...> per part and section (named
//                    after the section's element set, or "<set>_<part>" when the
//                    set spans parts; elements without a section go to
//                    "<part>_unassigned"), <NodeSet> per node set, <Surface>
//                    per surface (quad4 or quad8 facets, outward), <ElementSet>
//                    per element set; lists comma-separated
//   <MeshDomains>    <SolidDomain name=... mat=...> per sectioned element block
//   <MeshData>       a vec3 <NodeData> table per nodal force (by position in a
//                    node set written for it: "<step>_force<k>")
//   <Boundary>       the model-data boundaries: "zero displacement" (x/y/z_dof)
//                    or one "prescribed displacement" per dof
//   <Step>           per step a <step> with its <Control>, <Boundary> and
//                    <Loads>: nodal_load "nodal_force" (map), surface_load
//                    "pressure" (positive into the body, as Abaqus P)
//   <LoadData>       load controller 1: linear ramp 0 -> 1 over the step
//   <Output>         plotfile with displacement, stress (and reaction forces)
// FEBio's solid elements are finite-strain; "isotropic elastic" is St
// Venant-Kirchhoff, which is linear elasticity for small strains.
//
// Input: a model passing check_fe_model, with dofs 1..3 only. Throws
// InputError naming `path` for a bad model, a rotational dof or a failed write.
// Cost: O(model size), formatted in parallel, streamed (no DOM).
#pragma once

#include <filesystem>

#include "femesh/model/fe_model.hpp"

namespace femesh {

void write_feb(const std::filesystem::path& path, const FeModel& model);

}  // namespace femesh
