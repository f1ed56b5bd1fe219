// See read_ply.hpp.
#include "femesh/surface/read_ply.hpp"

#include <fmt/format.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>

#include "femesh/core/error.hpp"

namespace femesh {
namespace {

enum class Format { ascii, little_endian, big_endian };

// A scalar type of PLY: its size in bytes, integral or not, signed or not.
struct ScalarType {
  int bytes = 0;
  bool integral = true;
  bool is_signed = false;
};

std::optional<ScalarType> scalar_type(std::string_view name) {
  if (name == "char" || name == "int8") return ScalarType{1, true, true};
  if (name == "uchar" || name == "uint8") return ScalarType{1, true, false};
  if (name == "short" || name == "int16") return ScalarType{2, true, true};
  if (name == "ushort" || name == "uint16") return ScalarType{2, true, false};
  if (name == "int" || name == "int32") return ScalarType{4, true, true};
  if (name == "uint" || name == "uint32") return ScalarType{4, true, false};
  if (name == "float" || name == "float32") return ScalarType{4, false, true};
  if (name == "double" || name == "float64") return ScalarType{8, false, true};
  return std::nullopt;
}

struct Property {
  std::string name;
  ScalarType type;                 // of the value, or of a list's items
  std::optional<ScalarType> list;  // a list's count type
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

// The words of one header line.
std::vector<std::string_view> words_of(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t' && line[j] != '\r') ++j;
    if (j > i) words.push_back(line.substr(i, j - i));
    i = j;
  }
  return words;
}

// Reads values one at a time from the body, checking every read against the end.
class BodyReader {
 public:
  BodyReader(const std::string& where, std::string_view body, Format format)
      : where_(where), body_(body), format_(format) {}

  std::size_t bytes_left() const { return body_.size() - at_; }

  // The next value as a double (integers up to 2^53 exactly); `what` names it in errors.
  double next(const ScalarType& t, const std::string& what) {
    return format_ == Format::ascii ? next_ascii(what) : next_binary(t, what);
  }

 private:
  double next_ascii(const std::string& what) {
    while (at_ < body_.size() && is_space(body_[at_])) ++at_;
    if (at_ == body_.size()) throw InputError(where_, what + ": the file ends before it");
    std::size_t end = at_;
    while (end < body_.size() && !is_space(body_[end])) ++end;
    const std::string_view word = body_.substr(at_, end - at_);
    double value = 0;
    const auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (ec != std::errc() || ptr != word.data() + word.size()) {
      throw InputError(where_,
                       what + ": \"" + std::string(word.substr(0, 32)) + "\" is not a number");
    }
    at_ = end;
    return value;
  }

  double next_binary(const ScalarType& t, const std::string& what) {
    if (bytes_left() < static_cast<std::size_t>(t.bytes)) {
      throw InputError(where_, what + ": the file ends before it");
    }
    unsigned char b[8];
    std::memcpy(b, body_.data() + at_, t.bytes);
    at_ += t.bytes;
    if (format_ == Format::big_endian) {
      for (int i = 0; i < t.bytes / 2; ++i) std::swap(b[i], b[t.bytes - 1 - i]);
    }
    std::uint64_t u = 0;
    for (int i = t.bytes - 1; i >= 0; --i) u = u << 8 | b[i];
    if (!t.integral) {
      return t.bytes == 4 ? static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(u)))
                          : std::bit_cast<double>(u);
    }
    if (t.is_signed) {
      const int shift = 64 - 8 * t.bytes;
      return static_cast<double>(static_cast<std::int64_t>(u << shift) >> shift);
    }
    return static_cast<double>(u);
  }

  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

  const std::string& where_;
  std::string_view body_;
  Format format_;
  std::size_t at_ = 0;
};

// The fewest bytes one value of type t takes in the body.
std::size_t min_bytes(const ScalarType& t, Format f) {
  return f == Format::ascii ? 2 : static_cast<std::size_t>(t.bytes);  // "0 "
}

}  // namespace

PolygonSoup read_ply(const std::string& where, std::string_view content) {
  // ---- header
  const std::size_t end_header = content.find("end_header");
  if (content.substr(0, 3) != "ply" || end_header == std::string_view::npos) {
    throw InputError(where, "not a PLY file (no \"ply\" ... \"end_header\" header)");
  }
  std::size_t body_start = content.find('\n', end_header);
  body_start = body_start == std::string_view::npos ? content.size() : body_start + 1;
  std::optional<Format> format;
  std::vector<Element> elements;
  std::string_view header = content.substr(0, end_header);
  std::size_t line_no = 0;
  while (!header.empty()) {
    const std::size_t nl = header.find('\n');
    const std::string_view line = header.substr(0, nl);
    header = nl == std::string_view::npos ? std::string_view{} : header.substr(nl + 1);
    ++line_no;
    const std::vector<std::string_view> w = words_of(line);
    const std::string at = "header line " + std::to_string(line_no);
    if (w.empty() || w[0] == "ply" || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "format") {
      if (w.size() < 2) throw InputError(where, at + ": format without a name");
      if (w[1] == "ascii")
        format = Format::ascii;
      else if (w[1] == "binary_little_endian")
        format = Format::little_endian;
      else if (w[1] == "binary_big_endian")
        format = Format::big_endian;
      else
        throw InputError(where, at + ": unknown format \"" + std::string(w[1]) + "\"");
    } else if (w[0] == "element") {
      std::uint64_t count = 0;
      if (w.size() != 3 || std::from_chars(w[2].data(), w[2].data() + w[2].size(), count).ptr !=
                               w[2].data() + w[2].size()) {
        throw InputError(where, at + ": expected \"element NAME COUNT\"");
      }
      elements.push_back({std::string(w[1]), count, {}});
    } else if (w[0] == "property") {
      if (elements.empty()) throw InputError(where, at + ": a property before any element");
      Property p;
      if (w.size() == 5 && w[1] == "list") {
        const auto count_type = scalar_type(w[2]);
        const auto item_type = scalar_type(w[3]);
        if (!count_type || !item_type || !count_type->integral) {
          throw InputError(where, at + ": bad list types \"" + std::string(w[2]) + " " +
                                      std::string(w[3]) + "\"");
        }
        p = {std::string(w[4]), *item_type, count_type};
      } else if (w.size() == 3) {
        const auto type = scalar_type(w[1]);
        if (!type) throw InputError(where, at + ": unknown type \"" + std::string(w[1]) + "\"");
        p = {std::string(w[2]), *type, std::nullopt};
      } else {
        throw InputError(where, at + ": expected \"property TYPE NAME\" or \"property list ...\"");
      }
      elements.back().properties.push_back(std::move(p));
    } else {
      throw InputError(where, at + ": unknown keyword \"" + std::string(w[0].substr(0, 32)) + "\"");
    }
  }
  if (!format) throw InputError(where, "the header has no format line");

  // ---- counts against the bytes present, before any allocation
  const std::string_view body = content.substr(body_start);
  {
    long double needed = 0;
    for (const Element& e : elements) {
      std::size_t row = 0;
      for (const Property& p : e.properties) row += min_bytes(p.list ? *p.list : p.type, *format);
      needed += static_cast<long double>(row) * static_cast<long double>(e.count);
      // An ASCII file's last value needs no separator after it.
      if (needed > static_cast<long double>(body.size()) + 1) {
        throw InputError(where, "element \"" + e.name + "\" declares " + std::to_string(e.count) +
                                    " rows, more than the " + std::to_string(body.size()) +
                                    " bytes after the header can hold");
      }
    }
  }

  // ---- body
  PolygonSoup soup;
  BodyReader in(where, body, *format);
  bool have_vertices = false;
  for (const Element& e : elements) {
    const bool vertices = e.name == "vertex";
    const bool faces = e.name == "face";
    int xyz[3] = {-1, -1, -1};
    int indices = -1;
    for (int k = 0; k < static_cast<int>(e.properties.size()); ++k) {
      const Property& p = e.properties[k];
      if (vertices && !p.list) {
        if (p.name == "x") xyz[0] = k;
        if (p.name == "y") xyz[1] = k;
        if (p.name == "z") xyz[2] = k;
      }
      if (faces && p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) indices = k;
    }
    if (vertices && (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0)) {
      throw InputError(where, "element \"vertex\" has no x, y and z properties");
    }
    if (faces && indices < 0) {
      throw InputError(where, "element \"face\" has no list property \"vertex_indices\"");
    }
    if (vertices) {
      if (e.count > static_cast<std::uint64_t>(std::numeric_limits<Index>::max())) {
        throw InputError(where, "too many vertices (" + std::to_string(e.count) + ")");
      }
      soup.points.resize(e.count);
      have_vertices = true;
    }
    if (faces && !have_vertices) {
      throw InputError(where, "element \"face\" comes before element \"vertex\"");
    }
    if (faces) soup.polygons.reserve(e.count);
    for (std::uint64_t r = 0; r < e.count; ++r) {
      const std::string row = e.name + " " + std::to_string(r);
      for (int k = 0; k < static_cast<int>(e.properties.size()); ++k) {
        const Property& p = e.properties[k];
        if (!p.list) {
          const double v = in.next(p.type, row + " " + p.name);
          if (vertices) {
            for (int c = 0; c < 3; ++c) {
              if (xyz[c] == k) soup.points[r][c] = v;
            }
          }
          continue;
        }
        const double n = in.next(*p.list, row + " " + p.name + " count");
        if (!(n >= 0) || n != std::floor(n) ||
            n * static_cast<double>(min_bytes(p.type, *format)) >
                static_cast<double>(in.bytes_left()) + 1) {
          throw InputError(where, row + ": a list of " + fmt::format("{}", n) +
                                      " items, more than the file holds");
        }
        const auto size = static_cast<std::size_t>(n);
        std::vector<Index> polygon;
        if (faces && k == indices) polygon.reserve(size);
        for (std::size_t i = 0; i < size; ++i) {
          const double v = in.next(p.type, row + " " + p.name + " item " + std::to_string(i));
          if (faces && k == indices) {
            if (!(v >= 0) || v != std::floor(v) || v >= static_cast<double>(soup.points.size())) {
              throw InputError(where, row + ": vertex index " + fmt::format("{}", v) +
                                          " is not one of the " +
                                          std::to_string(soup.points.size()) + " vertices");
            }
            polygon.push_back(static_cast<Index>(v));
          }
        }
        if (faces && k == indices) soup.polygons.push_back(std::move(polygon));
      }
    }
  }
  return soup;
}

}  // namespace femesh
