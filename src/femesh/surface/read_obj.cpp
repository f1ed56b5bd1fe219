#include "femesh/surface/read_obj.hpp"

#include <charconv>
#include <cstdint>
#include <limits>
#include <string>
#include <system_error>

#include "femesh/core/error.hpp"

namespace femesh {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// The next whitespace-separated token of `line` from `at` (empty at the end).
std::string_view next_token(std::string_view line, std::size_t& at) {
  while (at < line.size() && is_blank(line[at])) ++at;
  const std::size_t start = at;
  while (at < line.size() && !is_blank(line[at])) ++at;
  return line.substr(start, at - start);
}

class ObjParser {
 public:
  ObjParser(const std::string& where, PolygonSoup& soup) : where_(where), soup_(soup) {}

  void statement(std::string_view line, std::size_t line_number) {
    line_ = line_number;
    std::size_t at = 0;
    const std::string_view keyword = next_token(line, at);
    if (keyword == "v") {
      vertex(line, at);
    } else if (keyword == "f") {
      face(line, at);
    }
  }

 private:
  [[noreturn]] void fail(const std::string& reason) const {
    throw InputError(where_, "line " + std::to_string(line_) + ": " + reason);
  }

  void vertex(std::string_view line, std::size_t at) {
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      const std::string_view token = next_token(line, at);
      if (token.empty()) fail("a vertex needs three coordinates");
      double value = 0.0;
      const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
      if (error != std::errc() || end != token.data() + token.size()) {
        fail("vertex coordinate \"" + std::string(token.substr(0, 40)) + "\" is not a number");
      }
      p[k] = value;
    }
    soup_.points.push_back(p);
  }

  void face(std::string_view line, std::size_t at) {
    std::vector<Index> corners;
    for (std::string_view token = next_token(line, at); !token.empty();
         token = next_token(line, at)) {
      const std::string_view index = token.substr(0, token.find('/'));
      std::int64_t value = 0;
      const auto [end, error] = std::from_chars(index.data(), index.data() + index.size(), value);
      if (error != std::errc() || end != index.data() + index.size()) {
        fail("face corner \"" + std::string(token.substr(0, 40)) + "\" is not a vertex index");
      }
      // From 1, or from the end when negative (-1 is the last vertex so far).
      const auto count = static_cast<std::int64_t>(soup_.points.size());
      const std::int64_t zero_based = value < 0 ? count + value : value - 1;
      if (value < 0 && zero_based < 0) {
        fail("face corner " + std::to_string(value) + " counts back past the first vertex");
      }
      if (zero_based > std::numeric_limits<Index>::max()) {
        fail("face corner " + std::to_string(value) + " is beyond any vertex");
      }
      corners.push_back(static_cast<Index>(zero_based));
    }
    if (corners.size() < 3) fail("a face needs at least three corners");
    soup_.polygons.push_back(std::move(corners));
  }

  const std::string& where_;
  PolygonSoup& soup_;
  std::size_t line_ = 0;
};

}  // namespace

PolygonSoup read_obj(const std::string& where, std::string_view content) {
  PolygonSoup soup;
  ObjParser parser(where, soup);
  std::string joined;  // a statement continued over lines ending in '\'
  std::size_t first_line = 0;
  std::size_t line_number = 0;
  for (std::size_t at = 0; at < content.size();) {
    std::size_t end = content.find('\n', at);
    if (end == std::string_view::npos) end = content.size();
    std::string_view line = content.substr(at, end - at);
    at = end + 1;
    ++line_number;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) {
      line = line.substr(0, hash);
    }
    while (!line.empty() && is_blank(line.back())) line.remove_suffix(1);
    if (joined.empty()) first_line = line_number;
    if (!line.empty() && line.back() == '\\') {
      joined.append(line.substr(0, line.size() - 1)).push_back(' ');
      continue;
    }
    if (!joined.empty()) {
      joined.append(line);
      parser.statement(joined, first_line);
      joined.clear();
    } else {
      parser.statement(line, line_number);
    }
  }
  if (!joined.empty()) parser.statement(joined, first_line);
  return soup;
}

}  // namespace femesh
