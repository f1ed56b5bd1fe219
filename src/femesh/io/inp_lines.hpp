// The data lines of an Abaqus / CalculiX input file, formatted in parallel:
// what write_inp (the mesh alone) and write_inp_model (the whole model) share.
//
// Every line has at most 16 entries and every entry at most 20 characters
// (CalculiX reads numbers as f20.0): coordinates and load values go through
// format_inp_number; a 20-node element's line is continued after 15 node ids
// (a trailing comma continues an Abaqus data line).
// Ids are written 1-based: an index i becomes i + id_offset.
// Cost: O(#items), in parallel chunks (io/text_chunks.hpp); about 70 bytes a
// node or 8-node element, 7 bytes a set entry.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "femesh/core/types.hpp"
#include "femesh/io/text_chunks.hpp"

namespace femesh {

inline constexpr std::size_t kInpEntriesPerLine = 16;

// x by format_inp_number (at most 20 characters). Precondition: x finite.
void append_inp_number(std::string& out, double x);

// "id,x,y,z" for nodes[i], id = i + first_id.
void append_inp_node_lines(TextChunks& chunks, std::span<const Vec3> nodes, Index first_id);

// "id,n1,...,nk" for each element of `connectivity` (nodes_per_element ids
// each): element e has id e + first_id, its nodes connectivity[..] + node_id_offset.
void append_inp_element_lines(TextChunks& chunks, std::span<const Index> connectivity,
                              int nodes_per_element, Index first_id, Index node_id_offset);

// ids[i] + id_offset, 16 a line.
void append_inp_id_lines(TextChunks& chunks, std::span<const Index> ids, Index id_offset);

// The step of `ids` when they are one arithmetic range first, first+s, ...,
// last with s >= 1 and at least 2 ids: what *NSET/*ELSET, GENERATE can say in
// one line. nullopt otherwise.
std::optional<Index> arithmetic_step(std::span<const Index> ids);

// A whole set: the keyword line `keyword` ("*NSET, NSET=A" or "*ELSET,
// ELSET=A") followed by ", GENERATE" and one "first,last,step" line when the
// ids are one arithmetic range, else the id lines.
void append_inp_set(TextChunks& chunks, std::string_view keyword, std::span<const Index> ids,
                    Index id_offset);

}  // namespace femesh
