// The XML part of a raw-appended .vtu file; see vtu_appended_layout.hpp.
//
// A small scanner of tags and attributes, not a general XML parser: whatever
// it does not recognise makes the result nullopt (VTK then reads the file), so
// it never has to guess.
#include "femesh/io/vtu_appended_layout.hpp"

#include <charconv>
#include <cstring>
#include <utility>

namespace femesh {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool is_name_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == '.' || c == ':';
}

struct Attribute {
  std::string_view name, value;
};

struct Tag {
  std::string_view name;
  bool closing = false;       // </name>
  bool self_closing = false;  // <name ... />
  std::vector<Attribute> attributes;

  std::optional<std::string_view> get(std::string_view key) const {
    for (const Attribute& a : attributes)
      if (a.name == key) return a.value;
    return std::nullopt;
  }
};

// Reads the tag starting at text[pos] == '<'; pos ends after its '>'.
std::optional<Tag> read_tag(std::string_view text, size_t& pos) {
  Tag tag;
  size_t i = pos + 1;
  if (i < text.size() && text[i] == '/') {
    tag.closing = true;
    ++i;
  }
  const size_t name_begin = i;
  while (i < text.size() && is_name_char(text[i])) ++i;
  if (i == name_begin) return std::nullopt;
  tag.name = text.substr(name_begin, i - name_begin);
  for (;;) {
    while (i < text.size() && is_space(text[i])) ++i;
    if (i >= text.size()) return std::nullopt;
    if (text[i] == '>') {
      pos = i + 1;
      return tag;
    }
    if (text[i] == '/' && !tag.closing) {
      if (i + 1 >= text.size() || text[i + 1] != '>') return std::nullopt;
      tag.self_closing = true;
      pos = i + 2;
      return tag;
    }
    if (tag.closing) return std::nullopt;
    const size_t key_begin = i;
    while (i < text.size() && is_name_char(text[i])) ++i;
    if (i == key_begin) return std::nullopt;
    const std::string_view key = text.substr(key_begin, i - key_begin);
    while (i < text.size() && is_space(text[i])) ++i;
    if (i >= text.size() || text[i] != '=') return std::nullopt;
    ++i;
    while (i < text.size() && is_space(text[i])) ++i;
    if (i >= text.size() || (text[i] != '"' && text[i] != '\'')) return std::nullopt;
    const char quote = text[i++];
    const size_t value_begin = i;
    while (i < text.size() && text[i] != quote) {
      if (text[i] == '<' || text[i] == '&') return std::nullopt;  // entities: leave it to VTK
      ++i;
    }
    if (i >= text.size()) return std::nullopt;
    tag.attributes.push_back({key, text.substr(value_begin, i - value_begin)});
    ++i;
  }
}

template <class T>
std::optional<T> parse_integer(std::optional<std::string_view> s) {
  if (!s) return std::nullopt;
  std::string_view v = *s;
  while (!v.empty() && is_space(v.front())) v.remove_prefix(1);
  while (!v.empty() && is_space(v.back())) v.remove_suffix(1);
  T value{};
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), value);
  if (ec != std::errc() || end != v.data() + v.size()) return std::nullopt;
  return value;
}

std::optional<VtuScalar> parse_scalar(std::optional<std::string_view> s) {
  if (!s) return std::nullopt;
  static constexpr std::pair<std::string_view, VtuScalar> kNames[] = {
      {"Int8", VtuScalar::int8},       {"UInt8", VtuScalar::uint8},
      {"Int16", VtuScalar::int16},     {"UInt16", VtuScalar::uint16},
      {"Int32", VtuScalar::int32},     {"UInt32", VtuScalar::uint32},
      {"Int64", VtuScalar::int64},     {"UInt64", VtuScalar::uint64},
      {"Float32", VtuScalar::float32}, {"Float64", VtuScalar::float64}};
  for (const auto& [name, type] : kNames)
    if (*s == name) return type;
  return std::nullopt;
}

// A DataArray in appended format, or nullopt (inline data, an unknown type).
std::optional<VtuAppendedArray> appended_array(const Tag& tag) {
  if (tag.get("format") != std::string_view("appended")) return std::nullopt;
  const auto type = parse_scalar(tag.get("type"));
  const auto offset = parse_integer<std::uint64_t>(tag.get("offset"));
  if (!type || !offset) return std::nullopt;
  VtuAppendedArray a;
  a.name = std::string(tag.get("Name").value_or(""));
  a.type = *type;
  a.offset = *offset;
  if (tag.get("NumberOfComponents")) {
    const auto n = parse_integer<int>(tag.get("NumberOfComponents"));
    if (!n || *n < 1 || *n > 1024) return std::nullopt;
    a.num_components = *n;
  }
  return a;
}

}  // namespace

size_t vtu_scalar_size(VtuScalar t) {
  switch (t) {
    case VtuScalar::int8:
    case VtuScalar::uint8:
      return 1;
    case VtuScalar::int16:
    case VtuScalar::uint16:
      return 2;
    case VtuScalar::int32:
    case VtuScalar::uint32:
    case VtuScalar::float32:
      return 4;
    case VtuScalar::int64:
    case VtuScalar::uint64:
    case VtuScalar::float64:
      return 8;
  }
  return 8;
}

std::optional<VtuAppendedLayout> parse_vtu_appended_layout(std::string_view text) {
  VtuAppendedLayout layout;
  std::vector<std::string_view> open;  // the element path
  int num_pieces = 0;
  bool have_points = false, have_connectivity = false, have_offsets = false, have_types = false;
  size_t pos = 0;
  for (;;) {
    // Between tags only white space: anything else is inline data or text.
    while (pos < text.size() && text[pos] != '<') {
      if (!is_space(text[pos])) return std::nullopt;
      ++pos;
    }
    if (pos >= text.size()) return std::nullopt;  // no appended data in the header
    if (text.substr(pos, 2) == "<?") {
      if (!open.empty()) return std::nullopt;
      const size_t end = text.find("?>", pos);
      if (end == std::string_view::npos) return std::nullopt;
      pos = end + 2;
      continue;
    }
    if (text.substr(pos, 2) == "<!") return std::nullopt;  // comments, CDATA, DOCTYPE
    const std::optional<Tag> tag = read_tag(text, pos);
    if (!tag) return std::nullopt;
    if (tag->closing) {
      if (open.empty() || open.back() != tag->name) return std::nullopt;
      open.pop_back();
      continue;
    }
    const std::string_view parent = open.empty() ? std::string_view() : open.back();
    const size_t depth = open.size();
    const std::string_view name = tag->name;
    if (depth == 0) {
      if (name != "VTKFile" || tag->get("type") != std::string_view("UnstructuredGrid") ||
          tag->get("byte_order") != std::string_view("LittleEndian") || tag->get("compressor")) {
        return std::nullopt;
      }
      const std::string_view header = tag->get("header_type").value_or("UInt32");
      if (header != "UInt32" && header != "UInt64") return std::nullopt;
      layout.header_uint64 = header == "UInt64";
    } else if (depth == 1) {
      if (name == "AppendedData") {
        if (tag->self_closing || tag->get("encoding") != std::string_view("raw")) {
          return std::nullopt;
        }
        while (pos < text.size() && is_space(text[pos])) ++pos;
        if (pos >= text.size() || text[pos] != '_') return std::nullopt;
        layout.data_start = pos + 1;
        if (num_pieces != 1 || !have_points || !have_connectivity || !have_offsets || !have_types) {
          return std::nullopt;
        }
        return layout;
      }
      if (name != "UnstructuredGrid") return std::nullopt;
    } else if (depth == 2) {
      if (name != "Piece" || ++num_pieces > 1) return std::nullopt;
      const auto points = parse_integer<std::int64_t>(tag->get("NumberOfPoints"));
      const auto cells = parse_integer<std::int64_t>(tag->get("NumberOfCells"));
      if (!points || !cells || *points < 1 || *cells < 1) return std::nullopt;
      layout.num_points = *points;
      layout.num_cells = *cells;
    } else if (depth == 3) {
      if (name != "Points" && name != "Cells" && name != "PointData" && name != "CellData") {
        return std::nullopt;
      }
    } else if (depth == 4) {
      if (name != "DataArray") return std::nullopt;
      std::optional<VtuAppendedArray> a = appended_array(*tag);
      if (parent == "Points") {
        if (have_points || !a || a->num_components != 3) return std::nullopt;
        layout.points = std::move(*a);
        have_points = true;
      } else if (parent == "Cells") {
        if (!a) return std::nullopt;
        auto take = [&](VtuAppendedArray& into, bool& have) {
          if (have) return false;
          into = std::move(*a);
          have = true;
          return true;
        };
        const std::string& array_name = a->name;
        bool taken = false;
        if (array_name == "connectivity")
          taken = take(layout.connectivity, have_connectivity);
        else if (array_name == "offsets")
          taken = take(layout.offsets, have_offsets);
        else if (array_name == "types")
          taken = take(layout.types, have_types);
        if (!taken) return std::nullopt;  // polyhedron faces, repeated arrays
      } else {
        // An array the reader may not need. One that is not appended (its
        // offset UINT64_MAX) makes the reader leave the file to VTK if it
        // needs it; inline content stops the scanner anyway (not white space).
        VtuAppendedArray entry;
        if (a) {
          entry = std::move(*a);
        } else {
          entry.name = std::string(tag->get("Name").value_or(""));
          entry.offset = UINT64_MAX;
        }
        (parent == "PointData" ? layout.point_data : layout.cell_data).push_back(std::move(entry));
      }
    } else {
      return std::nullopt;
    }
    if (!tag->self_closing) open.push_back(name);
  }
}

}  // namespace femesh
