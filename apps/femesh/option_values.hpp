// Parsing of CLI option values: numbers, vectors, ids, axes. Each throws
// InputError naming the option and the text it could not read.
#pragma once

#include <string>
#include <vector>

#include "femesh/blocks/block_structure.hpp"

namespace femesh::cli {

std::vector<double> parse_numbers(const std::string& text, const std::string& option);
Vec3 parse_vec3(const std::string& text, const std::string& option);
EdgeKey parse_edge(const std::string& text, const std::string& option);
std::vector<BlockId> parse_block_ids(const std::string& text, const std::string& option);
// u, v, w (also i, j, k or 0, 1, 2) -> 0, 1, 2.
int parse_axis(const std::string& text, const std::string& option);
// x, y, z -> 0, 1, 2.
int parse_plane(const std::string& text);

}  // namespace femesh::cli
