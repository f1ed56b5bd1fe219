// Writing a complete FE model as an Abaqus / CalculiX input deck (.inp).
//
// Flat form (the default; CalculiX 2.20 runs it as it is, Abaqus too):
//   *HEADING                       the model's heading (one line)
//   *NODE                          "id,x,y,z", model ids, all parts in one
//                                  block (meshio keeps only the last block)
//   per part: *ELEMENT, TYPE=T     "id,n1..n8" or, for C3D20(R), 15 nodes then
//                                  the last 5 on a continuation line
//   *NSET, NSET=A [, GENERATE]     every node set; GENERATE + "first,last,step"
//   *ELSET, ELSET=A [, GENERATE]   when the ids are one arithmetic range
//   per surface: *ELSET, ELSET=<surface>_S<k> for each face label k used, then
//             *SURFACE, NAME=<surface>, TYPE=ELEMENT / "<surface>_S<k>, S<k>"
//   *MATERIAL, NAME= / *ELASTIC "E, nu" / *DENSITY "rho" (when given)
//   *SOLID SECTION, ELSET=, MATERIAL=
//   *BOUNDARY                      the model-data boundaries "set, first, last[, value]"
//   per step: *STEP[, NLGEOM], INC=max / *STATIC "initial, period, min, period"
//             *BOUNDARY, *CLOAD "node, dof, value" (non-zero components),
//             *DSLOAD "surface, P, value",
//             *NODE FILE "U[, RF]" and *EL FILE "S[, E]" (the .frd),
//             *NODE PRINT, NSET=, TOTALS=YES "U[, RF]" and *EL PRINT, ELSET=
//             "S[, E]" for the print sets (the .dat), *END STEP
// Names are the model's (no instance prefixes); every entry has at most 20
// characters and every line at most 16 entries (io/inp_lines.hpp).
//
// Abaqus form (InpForm::abaqus_assembly): each part between *PART and
// *END PART with part-local ids (its nodes, elements, the parts of every set
// and face set that fall in it, its sections), then *ASSEMBLY with one
// *INSTANCE, NAME=<part>-1 per part and the sets again at assembly level
// (repeated per instance with INSTANCE=, which Abaqus unites), the surfaces,
// *END ASSEMBLY; materials and steps as in the flat form, nodal loads on
// "<part>-1.<local id>". CalculiX does not read this form.
//
// Input: a model passing check_fe_model. Throws InputError naming `path` for a
// bad model or a failed write; no file is left behind then.
// Cost: O(model size), formatted in parallel (oneTBB); about 70 bytes a node
// and an 8-node element.
#pragma once

#include <filesystem>

#include "femesh/model/fe_model.hpp"

namespace femesh {

enum class InpForm { flat, abaqus_assembly };

struct InpModelWriteOptions {
  InpForm form = InpForm::flat;
};

void write_inp_model(const std::filesystem::path& path, const FeModel& model,
                     const InpModelWriteOptions& options = {});

}  // namespace femesh
