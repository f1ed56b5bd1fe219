#include "option_values.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "femesh/core/error.hpp"

namespace femesh::cli {

std::vector<double> parse_numbers(const std::string& text, const std::string& option) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      size_t used = 0;
      values.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InputError(option, "\"" + text + "\" is not a comma-separated list of numbers");
    }
  }
  return values;
}

Vec3 parse_vec3(const std::string& text, const std::string& option) {
  const std::vector<double> v = parse_numbers(text, option);
  if (v.size() != 3) throw InputError(option, "expected X,Y,Z, got \"" + text + "\"");
  return {v[0], v[1], v[2]};
}

EdgeKey parse_edge(const std::string& text, const std::string& option) {
  const std::vector<double> v = parse_numbers(text, option);
  if (v.size() != 2 || v[0] != std::floor(v[0]) || v[1] != std::floor(v[1])) {
    throw InputError(option, "expected two vertex ids A,B, got \"" + text + "\"");
  }
  return {VertexId{static_cast<std::int32_t>(v[0])}, VertexId{static_cast<std::int32_t>(v[1])}};
}

std::vector<BlockId> parse_block_ids(const std::string& text, const std::string& option) {
  std::vector<BlockId> ids;
  if (text.empty()) return ids;
  for (double x : parse_numbers(text, option)) {
    if (x != std::floor(x)) throw InputError(option, "expected block ids, got \"" + text + "\"");
    ids.push_back(BlockId{static_cast<std::int32_t>(x)});
  }
  return ids;
}

int parse_axis(const std::string& text, const std::string& option) {
  if (text == "u" || text == "i" || text == "0") return 0;
  if (text == "v" || text == "j" || text == "1") return 1;
  if (text == "w" || text == "k" || text == "2") return 2;
  throw InputError(option, "unknown axis \"" + text + "\"; valid: u, v, w");
}

int parse_plane(const std::string& text) {
  if (text == "x") return 0;
  if (text == "y") return 1;
  if (text == "z") return 2;
  throw InputError("--plane", "unknown plane \"" + text + "\"; valid: x, y, z");
}

}  // namespace femesh::cli
