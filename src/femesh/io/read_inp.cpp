// Abaqus / CalculiX .inp reader for hex meshes; see read_inp.hpp.
#include "femesh/io/read_inp.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "femesh/core/error.hpp"
#include "femesh/core/input_file.hpp"

namespace femesh {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

// Upper case without blanks: how keywords and parameters compare.
std::string canonical(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    if (!is_blank(c)) out += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  return out;
}

// Splits a data line at commas; a trailing empty field (line ending in a
// comma) is dropped.
void split_fields(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    fields.push_back(trim(line.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (fields.size() > 1 && fields.back().empty()) fields.pop_back();
}

bool parse_int(std::string_view f, std::int64_t& v) {
  if (!f.empty() && f.front() == '+') f.remove_prefix(1);
  if (f.empty()) return false;
  const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  return ec == std::errc() && end == f.data() + f.size();
}

// A Fortran-style real: also "1.5D3", "+2.", ".5".
bool parse_real(std::string_view f, double& v) {
  if (!f.empty() && f.front() == '+') f.remove_prefix(1);
  char buf[64];
  if (f.empty() || f.size() >= sizeof(buf)) return false;
  for (size_t i = 0; i < f.size(); ++i) buf[i] = (f[i] == 'd' || f[i] == 'D') ? 'e' : f[i];
  const auto [end, ec] = std::from_chars(buf, buf + f.size(), v);
  return ec == std::errc() && end == buf + f.size();
}

struct Keyword {
  std::string name;                                         // canonical, without '*'
  std::vector<std::pair<std::string, std::string>> params;  // canonical key, canonical value

  const std::string* param(std::string_view key) const {
    for (const auto& [k, v] : params) {
      if (k == key) return &v;
    }
    return nullptr;
  }
};

Keyword parse_keyword(std::string_view line) {
  Keyword k;
  line.remove_prefix(1);  // '*'
  std::vector<std::string_view> fields;
  split_fields(line, fields);
  k.name = canonical(fields.front());
  for (size_t i = 1; i < fields.size(); ++i) {
    const size_t eq = fields[i].find('=');
    if (eq == std::string_view::npos) {
      k.params.emplace_back(canonical(fields[i]), "");
    } else {
      k.params.emplace_back(canonical(fields[i].substr(0, eq)),
                            canonical(fields[i].substr(eq + 1)));
    }
  }
  return k;
}

class InpParser {
 public:
  InpParser(const std::filesystem::path& path, std::string text)
      : where_(path.string()), text_(std::move(text)) {}

  HexMeshReadResult parse() {
    std::vector<std::string_view> fields;
    std::string_view line;
    while (next_line(line)) {
      line = trim(line);
      if (line.empty() || line.rfind("**", 0) == 0) continue;
      if (line.front() == '*') {
        finish_element();
        std::string keyword_line(line);
        std::string_view more;
        while (keyword_line.back() == ',' && next_line(more)) keyword_line += trim(more);
        start_block(parse_keyword(keyword_line));
        continue;
      }
      split_fields(line, fields);
      switch (block_) {
        case Block::node:
          add_node(fields);
          break;
        case Block::element:
          add_element_fields(fields, line.back() == ',');
          break;
        case Block::surface_nodes:
          add_surface_nodes(fields);
          break;
        case Block::none:
        case Block::ignored:
          break;
      }
    }
    finish_element();
    return assemble();
  }

 private:
  enum class Block { none, node, element, surface_nodes, ignored };

  [[noreturn]] void fail(size_t line, const std::string& what) const {
    throw InputError(where_, "line " + std::to_string(line) + ": " + what);
  }

  bool next_line(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const size_t eol = text_.find('\n', pos_);
    const size_t end = eol == std::string::npos ? text_.size() : eol;
    line = std::string_view(text_).substr(pos_, end - pos_);
    pos_ = end + 1;
    ++line_no_;
    return true;
  }

  std::int64_t int_field(std::string_view f, const char* what) const {
    std::int64_t v = 0;
    if (!parse_int(f, v))
      fail(line_no_, std::string("malformed ") + what + " '" + std::string(f) + "'");
    return v;
  }

  void start_block(const Keyword& k) {
    block_ = Block::ignored;
    if (k.name == "INCLUDE") fail(line_no_, "*INCLUDE is not supported: merge the included file");
    if ((k.name == "NODE" || k.name == "ELEMENT") && k.param("INPUT") != nullptr) {
      fail(line_no_, "*" + k.name + ", INPUT=... is not supported");
    }
    if (k.name == "NODE") {
      if (const std::string* system = k.param("SYSTEM"); system != nullptr && *system != "R") {
        fail(line_no_, "*NODE, SYSTEM=" + *system + " is not supported (only rectangular)");
      }
      block_ = Block::node;
    } else if (k.name == "ELEMENT") {
      const std::string* type = k.param("TYPE");
      if (type == nullptr || type->empty()) fail(line_no_, "*ELEMENT without TYPE=");
      element_nodes_ = type->rfind("C3D8", 0) == 0 ? 8 : type->rfind("C3D20", 0) == 0 ? 20 : 0;
      element_type_ = *type;
      block_ = Block::element;
    } else if (k.name == "NSET") {
      const std::string* name = k.param("NSET");
      if (name != nullptr && *name == "NSURF") {
        block_ = Block::surface_nodes;
        generate_ = k.param("GENERATE") != nullptr;
      }
    }
  }

  void add_node(const std::vector<std::string_view>& fields) {
    node_ids_.push_back(int_field(fields[0], "node id"));
    Vec3 x = Vec3::Zero();
    for (size_t d = 0; d < 3 && d + 1 < fields.size(); ++d) {
      const std::string_view f = fields[d + 1];
      if (f.empty()) continue;  // a blank field is zero
      if (!parse_real(f, x[static_cast<Eigen::Index>(d)])) {
        fail(line_no_, "malformed number '" + std::string(f) + "'");
      }
      if (!std::isfinite(x[static_cast<Eigen::Index>(d)])) {
        fail(line_no_, "coordinate '" + std::string(f) + "' is not finite");
      }
    }
    nodes_.push_back(x);
    node_lines_.push_back(line_no_);
  }

  void add_element_fields(const std::vector<std::string_view>& fields, bool continues) {
    if (element_nodes_ == 0) {  // a skipped type: one record per line not ending with ','
      if (!continues) ++num_skipped_;
      skipped_open_ = continues;
      return;
    }
    if (record_.empty()) record_line_ = line_no_;
    for (std::string_view f : fields) {
      record_.push_back(int_field(f, record_.empty() ? "element id" : "node id"));
    }
    const size_t wanted = 1 + static_cast<size_t>(element_nodes_);
    if (record_.size() > wanted) {
      fail(record_line_, "element " + std::to_string(record_[0]) + " of type " + element_type_ +
                             " has " + std::to_string(record_.size() - 1) + " nodes, expected " +
                             std::to_string(element_nodes_));
    }
    if (record_.size() == wanted) {
      element_node_ids_.insert(element_node_ids_.end(), record_.begin() + 1, record_.begin() + 9);
      element_ids_.push_back(record_[0]);
      element_lines_.push_back(record_line_);
      record_.clear();
    }
  }

  // Called where an element record must be complete: at a keyword and at the end.
  void finish_element() {
    if (!record_.empty()) {
      fail(record_line_, "element " + std::to_string(record_[0]) + " of type " + element_type_ +
                             " has " + std::to_string(record_.size() - 1) + " nodes, expected " +
                             std::to_string(element_nodes_));
    }
    if (skipped_open_) ++num_skipped_;
    skipped_open_ = false;
  }

  void add_surface_nodes(const std::vector<std::string_view>& fields) {
    if (!generate_) {
      for (std::string_view f : fields) {
        if (!f.empty()) surface_ids_.emplace_back(int_field(f, "node id"), line_no_);
      }
      return;
    }
    if (fields.size() < 2 || fields.size() > 3)
      fail(line_no_, "GENERATE needs first, last[, step]");
    const std::int64_t first = int_field(fields[0], "node id"),
                       last = int_field(fields[1], "node id");
    const std::int64_t step = fields.size() == 3 ? int_field(fields[2], "step") : 1;
    if (step <= 0 || last < first || (last - first) / step > 100'000'000) {
      fail(line_no_, "bad GENERATE range");
    }
    for (std::int64_t id = first; id <= last; id += step) surface_ids_.emplace_back(id, line_no_);
  }

  // Node id -> index, with the line of each node for messages.
  class NodeIndex {
   public:
    explicit NodeIndex(std::vector<std::pair<std::int64_t, Index>> sorted)
        : sorted_(std::move(sorted)) {
      if (sorted_.empty()) return;
      min_ = sorted_.front().first;
      const std::int64_t span = sorted_.back().first - min_;
      if (span < 4 * static_cast<std::int64_t>(sorted_.size()) + 1024) {  // dense ids: a table
        table_.assign(static_cast<size_t>(span) + 1, -1);
        for (const auto& [id, index] : sorted_) table_[static_cast<size_t>(id - min_)] = index;
      }
    }
    Index find(std::int64_t id) const {
      if (!table_.empty()) {
        const std::int64_t k = id - min_;
        return k < 0 || k >= static_cast<std::int64_t>(table_.size())
                   ? -1
                   : table_[static_cast<size_t>(k)];
      }
      const auto it =
          std::lower_bound(sorted_.begin(), sorted_.end(), std::make_pair(id, Index{-1}));
      return it != sorted_.end() && it->first == id ? it->second : -1;
    }

   private:
    std::vector<std::pair<std::int64_t, Index>> sorted_;
    std::vector<Index> table_;
    std::int64_t min_ = 0;
  };

  HexMeshReadResult assemble() {
    HexMeshReadResult r;
    r.num_skipped_cells = static_cast<Index>(num_skipped_);
    if (nodes_.size() > static_cast<size_t>(std::numeric_limits<Index>::max())) {
      throw InputError(where_, "too many nodes");
    }
    std::vector<std::pair<std::int64_t, Index>> ids(nodes_.size());
    for (size_t i = 0; i < nodes_.size(); ++i) ids[i] = {node_ids_[i], static_cast<Index>(i)};
    std::sort(ids.begin(), ids.end());
    for (size_t i = 1; i < ids.size(); ++i) {
      if (ids[i].first == ids[i - 1].first) {
        const auto [a, b] = std::minmax(ids[i - 1].second, ids[i].second);
        fail(node_lines_[static_cast<size_t>(b)],
             "node " + std::to_string(ids[i].first) + " is defined twice (first on line " +
                 std::to_string(node_lines_[static_cast<size_t>(a)]) + ")");
      }
    }
    const NodeIndex index(std::move(ids));

    HexMesh& mesh = r.mesh;
    mesh.nodes = std::move(nodes_);
    mesh.hexes.resize(element_ids_.size());
    for (size_t e = 0; e < element_ids_.size(); ++e) {
      for (size_t k = 0; k < 8; ++k) {
        const std::int64_t id = element_node_ids_[8 * e + k];
        const Index n = index.find(id);
        if (n < 0) {
          fail(element_lines_[e], "element " + std::to_string(element_ids_[e]) +
                                      " refers to undefined node " + std::to_string(id));
        }
        mesh.hexes[e][k] = n;
      }
    }
    if (!surface_ids_.empty()) {
      mesh.node_on_surface.assign(mesh.nodes.size(), 0);
      for (const auto& [id, line] : surface_ids_) {
        const Index n = index.find(id);
        if (n < 0) fail(line, "NSET NSURF refers to undefined node " + std::to_string(id));
        mesh.node_on_surface[static_cast<size_t>(n)] = 1;
      }
    }
    return r;
  }

  std::string where_;
  std::string text_;
  size_t pos_ = 0;
  size_t line_no_ = 0;

  Block block_ = Block::none;
  int element_nodes_ = 0;  // 8, 20, or 0 for a skipped type
  std::string element_type_;
  bool generate_ = false;
  bool skipped_open_ = false;  // a skipped element continues on the next line
  size_t num_skipped_ = 0;

  std::vector<std::int64_t> record_;  // the element being read: id, node ids
  size_t record_line_ = 0;

  std::vector<Vec3> nodes_;
  std::vector<std::int64_t> node_ids_;
  std::vector<size_t> node_lines_;
  std::vector<std::int64_t> element_node_ids_;  // 8 per hex
  std::vector<std::int64_t> element_ids_;
  std::vector<size_t> element_lines_;
  std::vector<std::pair<std::int64_t, size_t>> surface_ids_;  // id, line
};

}  // namespace

HexMeshReadResult read_inp(const std::filesystem::path& path) {
  return InpParser(path, read_input_file(path)).parse();
}

}  // namespace femesh
