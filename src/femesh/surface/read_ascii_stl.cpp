#include "femesh/surface/read_ascii_stl.hpp"

#include <cctype>
#include <charconv>
#include <limits>
#include <string>
#include <system_error>

#include "femesh/core/error.hpp"

namespace femesh {
namespace {

// The file's words one by one, with the line each is on.
class Words {
 public:
  explicit Words(std::string_view content) : content_(content) {}

  // The next word, or empty at the end of the file.
  std::string_view next() {
    while (at_ < content_.size() && std::isspace(static_cast<unsigned char>(content_[at_]))) {
      if (content_[at_] == '\n') ++line_;
      ++at_;
    }
    const std::size_t start = at_;
    while (at_ < content_.size() && !std::isspace(static_cast<unsigned char>(content_[at_]))) {
      ++at_;
    }
    return content_.substr(start, at_ - start);
  }

  // Skips the rest of the current line (a solid's name).
  void skip_line() {
    while (at_ < content_.size() && content_[at_] != '\n') ++at_;
  }

  std::size_t line() const { return line_; }

 private:
  std::string_view content_;
  std::size_t at_ = 0;
  std::size_t line_ = 1;
};

bool is(std::string_view word, std::string_view keyword) {
  if (word.size() != keyword.size()) return false;
  for (std::size_t i = 0; i < word.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(word[i])) != keyword[i]) return false;
  }
  return true;
}

class AsciiStlParser {
 public:
  AsciiStlParser(const std::string& where, std::string_view content)
      : where_(where), words_(content) {}

  PolygonSoup parse() {
    for (std::string_view word = words_.next(); !word.empty(); word = words_.next()) {
      if (!is(word, "solid")) fail("expected \"solid\", found " + quoted(word));
      words_.skip_line();
      facets();
    }
    return std::move(soup_);
  }

 private:
  [[noreturn]] void fail(const std::string& reason) const {
    throw InputError(where_, "line " + std::to_string(words_.line()) + ": " + reason);
  }

  static std::string quoted(std::string_view word) {
    return word.empty() ? std::string("the end of the file")
                        : "\"" + std::string(word.substr(0, 40)) + "\"";
  }

  void expect(std::string_view keyword) {
    const std::string_view word = words_.next();
    if (!is(word, keyword)) {
      fail("expected \"" + std::string(keyword) + "\", found " + quoted(word));
    }
  }

  double number() {
    const std::string_view word = words_.next();
    double value = 0.0;
    const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (word.empty() || error != std::errc() || end != word.data() + word.size()) {
      fail("expected a number, found " + quoted(word));
    }
    return value;
  }

  // Facets up to "endsolid" (whose name, if any, is skipped).
  void facets() {
    for (;;) {
      const std::string_view word = words_.next();
      if (is(word, "endsolid")) {
        words_.skip_line();
        return;
      }
      if (!is(word, "facet")) fail("expected \"facet\" or \"endsolid\", found " + quoted(word));
      expect("normal");
      for (int k = 0; k < 3; ++k) (void)number();
      expect("outer");
      expect("loop");
      std::vector<Index> polygon;
      std::string_view next = words_.next();
      for (; is(next, "vertex"); next = words_.next()) {
        if (soup_.points.size() >= static_cast<std::size_t>(std::numeric_limits<Index>::max())) {
          fail("too many vertices");
        }
        Vec3 p;
        for (int k = 0; k < 3; ++k) p[k] = number();
        polygon.push_back(static_cast<Index>(soup_.points.size()));
        soup_.points.push_back(p);
      }
      if (!is(next, "endloop")) fail("expected \"vertex\" or \"endloop\", found " + quoted(next));
      if (polygon.size() < 3) fail("a facet needs three vertices");
      expect("endfacet");
      soup_.polygons.push_back(std::move(polygon));
    }
  }

  const std::string& where_;
  Words words_;
  PolygonSoup soup_;
};

}  // namespace

PolygonSoup read_ascii_stl(const std::string& where, std::string_view content) {
  return AsciiStlParser(where, content).parse();
}

}  // namespace femesh
