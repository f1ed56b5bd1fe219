// See check_legacy_vtk.hpp.
#include "femesh/core/check_legacy_vtk.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <optional>

#include "femesh/core/error.hpp"

namespace femesh {
namespace {

std::string upper(std::string_view s) {
  std::string u(s);
  std::transform(u.begin(), u.end(), u.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return u;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f'; }

class Walker {
 public:
  Walker(const std::string& where, std::string_view content) : where_(where), s_(content) {}

  [[noreturn]] void fail(const std::string& reason) const { throw InputError(where_, reason); }

  bool at_end() {
    skip_space();
    return at_ >= s_.size();
  }

  bool exhausted() const { return at_ >= s_.size(); }

  // One line, without its newline.
  std::string_view line() {
    const std::size_t nl = s_.find('\n', at_);
    const std::size_t end = nl == std::string_view::npos ? s_.size() : nl;
    std::string_view l = s_.substr(at_, end - at_);
    at_ = nl == std::string_view::npos ? s_.size() : nl + 1;
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    return l;
  }

  std::string_view word() {
    skip_space();
    const std::size_t begin = at_;
    while (at_ < s_.size() && !is_space(s_[at_])) ++at_;
    return s_.substr(begin, at_ - begin);
  }
  std::string_view peek_word() {
    const std::size_t saved = at_;
    const std::string_view w = word();
    at_ = saved;
    return w;
  }

  long long count(const std::string& what) {
    const std::string_view w = word();
    long long n = -1;
    const auto [ptr, ec] = std::from_chars(w.data(), w.data() + w.size(), n);
    if (w.empty() || ec != std::errc() || ptr != w.data() + w.size() || n < 0) {
      fail(what + ": expected a count, not \"" + std::string(w.substr(0, 32)) + "\"");
    }
    return n;
  }

  // The bytes one value of the type takes in binary; 0 for "bit" (packed).
  int type_bytes(std::string_view type, const std::string& what) const {
    const std::string t = upper(type);
    if (t == "BIT") return 0;
    if (t == "UNSIGNED_CHAR" || t == "CHAR" || t == "SIGNED_CHAR") return 1;
    if (t == "UNSIGNED_SHORT" || t == "SHORT") return 2;
    if (t == "UNSIGNED_INT" || t == "INT" || t == "FLOAT" || t == "VTKIDTYPE") return 4;
    if (t == "UNSIGNED_LONG" || t == "LONG" || t == "DOUBLE" || t == "VTKTYPEINT64" ||
        t == "VTKTYPEUINT64" || t == "UNSIGNED_LONG_LONG" || t == "LONG_LONG") {
      return 8;
    }
    fail(what + ": data type \"" + std::string(type.substr(0, 32)) +
         "\" is not read (numeric arrays only)");
  }

  // Skips n values of a type, refusing a count the rest of the file cannot hold.
  void values(long double n, int bytes, const std::string& what) {
    if (binary) {
      const long double need = bytes == 0 ? (n + 7) / 8 : n * bytes;
      start_binary();
      if (need > static_cast<long double>(s_.size() - at_)) too_many(n, what);
      at_ += static_cast<std::size_t>(need);
      return;
    }
    if (n * 2 > static_cast<long double>(s_.size() - at_) + 1) too_many(n, what);
    // Each must be a number: VTK's reader, failing on a word inside an array,
    // read on from a broken state (fuzz_vtk: "POINTS 8" holding 7 points and
    // then a keyword made vtkDataReader::ReadString dereference null).
    for (long long i = 0; i < static_cast<long long>(n); ++i) {
      const std::string_view w = word();
      if (w.empty()) too_many(n, what);
      double v = 0.0;
      const auto [ptr, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
      if ((ec != std::errc() && ec != std::errc::result_out_of_range) ||
          ptr != w.data() + w.size()) {
        fail(what + ": \"" + std::string(w.substr(0, 32)) + "\" is not a number");
      }
    }
  }

  // Reads n integers (cell connectivity) and hands each to f.
  template <class F>
  void integers(long long n, int bytes, const std::string& what, F f) {
    if (binary) {
      start_binary();
      if (static_cast<long double>(n) * bytes > static_cast<long double>(s_.size() - at_)) {
        too_many(n, what);
      }
      for (long long i = 0; i < n; ++i) {
        std::uint64_t u = 0;
        for (int b = 0; b < bytes; ++b) u = u << 8 | static_cast<unsigned char>(s_[at_++]);
        const int shift = 64 - 8 * bytes;
        f(static_cast<std::int64_t>(u << shift) >> shift);  // big-endian, signed
      }
      return;
    }
    if (static_cast<long double>(n) * 2 > static_cast<long double>(s_.size() - at_) + 1) {
      too_many(n, what);
    }
    for (long long i = 0; i < n; ++i) {
      const std::string_view w = word();
      long long v = 0;
      const auto [ptr, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
      if (w.empty()) too_many(n, what);
      if (ec != std::errc() || ptr != w.data() + w.size()) {
        fail(what + ": \"" + std::string(w.substr(0, 32)) + "\" is not an integer");
      }
      f(v);
    }
  }

  bool binary = false;

 private:
  [[noreturn]] void too_many(long double n, const std::string& what) const {
    fail(what + ": declares " + std::to_string(static_cast<long long>(n)) +
         " values, more than the rest of the file holds");
  }
  void skip_space() {
    while (at_ < s_.size() && is_space(s_[at_])) ++at_;
  }
  // Binary data starts after the end of the keyword's line.
  void start_binary() {
    const std::size_t nl = s_.find('\n', at_);
    at_ = nl == std::string_view::npos ? s_.size() : nl + 1;
  }

  const std::string& where_;
  std::string_view s_;
  std::size_t at_ = 0;
};

// A METADATA block (its keyword just read): text lines up to an empty one.
void skip_metadata(Walker& w) {
  w.line();  // the rest of the METADATA line
  while (!w.exhausted() && !w.line().empty()) {
  }
}

struct State {
  LegacyVtkShape shape;
  double version = 3.0;
  long long attribute_count = 0;  // of the POINT_DATA / CELL_DATA section
  std::string attribute_section;
  long long max_point_id = -1;
};

// A cell list: "n size" then, before 5.0, size integers (a count and its
// ids, n times); from 5.0, OFFSETS (n values) and CONNECTIVITY (size values).
void cell_list(Walker& w, State& st, const std::string& keyword) {
  const long long n = w.count(keyword);
  const long long size = w.count(keyword);
  auto point_id = [&](long long id) {
    if (id < 0) w.fail(keyword + ": point id " + std::to_string(id) + " is negative");
    st.max_point_id = std::max(st.max_point_id, id);
  };
  if (st.version < 5.0) {
    if (size < n) w.fail(keyword + ": size " + std::to_string(size) + " < cell count");
    long long left_in_cell = 0;
    long long cells = 0;
    w.integers(size, 4, keyword, [&](std::int64_t v) {
      if (left_in_cell == 0) {
        if (v < 0) w.fail(keyword + ": a cell of " + std::to_string(v) + " points");
        left_in_cell = v;
        ++cells;
        if (cells > n) w.fail(keyword + ": more cells than the " + std::to_string(n) + " declared");
      } else {
        point_id(v);
        --left_in_cell;
      }
    });
    if (cells != n || left_in_cell != 0) {
      w.fail(keyword + ": the cell sizes do not add up to the declared size " +
             std::to_string(size));
    }
    st.shape.num_cells += n;
    return;
  }
  // 5.x: n is the number of offsets (cells + 1), size the connectivity's.
  for (const char* part : {"OFFSETS", "CONNECTIVITY"}) {
    const std::string key = upper(w.word());
    if (key != part) w.fail(keyword + ": expected " + part + ", not \"" + key.substr(0, 32) + "\"");
    const int bytes = w.type_bytes(w.word(), keyword + " " + part);
    if (bytes == 0 || bytes == 1) w.fail(keyword + " " + part + ": not an integer type");
    if (key == "OFFSETS") {
      long long previous = 0;
      long long i = 0;
      w.integers(n, bytes, keyword + " OFFSETS", [&](std::int64_t v) {
        if ((i == 0 && v != 0) || v < previous || v > size) {
          w.fail(keyword + " OFFSETS: offset " + std::to_string(v) + " at " + std::to_string(i) +
                 " is not increasing from 0 to " + std::to_string(size));
        }
        previous = v;
        ++i;
      });
      if (n > 0 && previous != size) {
        w.fail(keyword + " OFFSETS: the last offset " + std::to_string(previous) +
               " is not the connectivity's size " + std::to_string(size));
      }
    } else {
      w.integers(size, bytes, keyword + " CONNECTIVITY", point_id);
    }
  }
  st.shape.num_cells += std::max(0LL, n - 1);
}

// One data attribute of a POINT_DATA / CELL_DATA section, or a FIELD.
void field(Walker& w, State& st, const std::string& where) {
  w.word();  // its name
  const long long arrays = w.count(where + " FIELD");
  for (long long a = 0; a < arrays; ++a) {
    const std::string name(w.word());
    const std::string what = where + " FIELD array " + name.substr(0, 32);
    const long long components = w.count(what);
    const long long tuples = w.count(what);
    const int bytes = w.type_bytes(w.word(), what);
    w.values(static_cast<long double>(components) * tuples, bytes, what);
    if (upper(w.peek_word()) == "METADATA") {
      w.word();
      skip_metadata(w);
    }
  }
  (void)st;
}

bool attribute(Walker& w, State& st, const std::string& key) {
  const std::string what = st.attribute_section + " " + key;
  const long double n = static_cast<long double>(st.attribute_count);
  if (key == "SCALARS") {
    w.word();
    const int bytes = w.type_bytes(w.word(), what);
    // An optional component count on the same line.
    long long components = 1;
    const std::string_view next = w.peek_word();
    if (!next.empty() && std::all_of(next.begin(), next.end(),
                                     [](unsigned char c) { return std::isdigit(c) != 0; })) {
      components = w.count(what);
    }
    if (upper(w.peek_word()) == "LOOKUP_TABLE") {
      w.word();
      w.word();
    }
    w.values(n * components, bytes, what);
  } else if (key == "COLOR_SCALARS") {
    w.word();
    const long long components = w.count(what);
    w.values(n * components, w.binary ? 1 : 4, what);
  } else if (key == "LOOKUP_TABLE") {
    w.word();
    const long long size = w.count(what);
    w.values(static_cast<long double>(size) * 4, 1, what);
  } else if (key == "VECTORS" || key == "NORMALS") {
    w.word();
    w.values(n * 3, w.type_bytes(w.word(), what), what);
  } else if (key == "TEXTURE_COORDINATES") {
    w.word();
    const long long dim = w.count(what);
    w.values(n * dim, w.type_bytes(w.word(), what), what);
  } else if (key == "TENSORS" || key == "TENSORS6") {
    w.word();
    w.values(n * (key == "TENSORS" ? 9 : 6), w.type_bytes(w.word(), what), what);
  } else if (key == "GLOBAL_IDS" || key == "PEDIGREE_IDS") {
    w.word();
    w.values(n, w.type_bytes(w.word(), what), what);
  } else {
    return false;
  }
  return true;
}

}  // namespace

LegacyVtkShape check_legacy_vtk(const std::string& where, std::string_view content) {
  Walker w(where, content);
  State st;
  const std::string_view first = w.line();
  if (first.substr(0, 2) != "# " ||
      upper(first).find("VTK DATAFILE VERSION") == std::string::npos) {
    w.fail("not a legacy VTK file (the first line is not \"# vtk DataFile Version N\")");
  }
  {
    const std::string_view v = first.substr(first.rfind(' ') + 1);
    double version = 0;
    const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), version);
    if (ec == std::errc() && ptr == v.data() + v.size()) st.version = version;
  }
  w.line();  // the title
  const std::string format = upper(w.word());
  if (format != "ASCII" && format != "BINARY") {
    w.fail("the third line is \"" + format.substr(0, 32) + "\", not ASCII or BINARY");
  }
  w.binary = st.shape.binary = format == "BINARY";
  while (!w.at_end()) {
    const std::string key = upper(w.word());
    if (key == "DATASET") {
      st.shape.dataset = upper(w.word());
      if (st.shape.dataset != "POLYDATA" && st.shape.dataset != "UNSTRUCTURED_GRID") {
        w.fail("DATASET " + st.shape.dataset.substr(0, 32) +
               " is not read (POLYDATA and UNSTRUCTURED_GRID are)");
      }
    } else if (key == "POINTS") {
      st.shape.num_points = w.count("POINTS");
      const int bytes = w.type_bytes(w.word(), "POINTS");
      w.values(static_cast<long double>(st.shape.num_points) * 3, bytes, "POINTS");
    } else if (key == "VERTICES" || key == "LINES" || key == "POLYGONS" ||
               key == "TRIANGLE_STRIPS" || key == "CELLS") {
      cell_list(w, st, key);
    } else if (key == "CELL_TYPES") {
      const long long n = w.count("CELL_TYPES");
      w.integers(n, 4, "CELL_TYPES", [&](std::int64_t t) {
        if (t < 0 || t > 255) w.fail("CELL_TYPES: cell type " + std::to_string(t) + " is unknown");
      });
    } else if (key == "POINT_DATA" || key == "CELL_DATA") {
      st.attribute_section = key;
      st.attribute_count = w.count(key);
      const long long limit = key == "POINT_DATA" ? st.shape.num_points : st.shape.num_cells;
      if (st.attribute_count > limit) {
        w.fail(key + " " + std::to_string(st.attribute_count) + ": more than the " +
               std::to_string(limit) + (key == "POINT_DATA" ? " points" : " cells"));
      }
    } else if (key == "FIELD") {
      field(w, st, st.attribute_section.empty() ? std::string("dataset") : st.attribute_section);
    } else if (key == "METADATA") {
      skip_metadata(w);
    } else if (st.attribute_section.empty() || !attribute(w, st, key)) {
      w.fail("unknown keyword \"" + key.substr(0, 32) + "\"");
    }
  }
  if (st.shape.dataset.empty()) w.fail("no DATASET line");
  if (st.max_point_id >= st.shape.num_points) {
    w.fail("a cell refers to point " + std::to_string(st.max_point_id) + " of " +
           std::to_string(st.shape.num_points));
  }
  return st.shape;
}

LegacyVtkShape check_legacy_vtk_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot be opened for reading");
  const std::string content{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return check_legacy_vtk(path, content);
}

}  // namespace femesh
