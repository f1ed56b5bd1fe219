// See batch_manifest.hpp.
#include "femesh/project/batch_manifest.hpp"

#include <fmt/format.h>

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "femesh/core/error.hpp"

namespace femesh {

namespace fs = std::filesystem;

namespace {

struct Field {
  std::string text;
  int column = 1;  // 1-based character where it starts
};

// Splits one CSV record; throws on a stray quote. `where` is "FILE:LINE".
std::vector<Field> split_record(const std::string& line, const std::string& where) {
  std::vector<Field> fields;
  std::size_t i = 0;
  while (true) {
    Field f;
    f.column = static_cast<int>(i) + 1;
    if (i < line.size() && line[i] == '"') {
      ++i;
      bool closed = false;
      while (i < line.size()) {
        if (line[i] == '"') {
          if (i + 1 < line.size() && line[i + 1] == '"') {
            f.text += '"';
            i += 2;
            continue;
          }
          closed = true;
          ++i;
          break;
        }
        f.text += line[i++];
      }
      if (!closed) {
        throw InputError(fmt::format("{}:{}", where, f.column), "quoted field is not closed");
      }
      if (i < line.size() && line[i] != ',') {
        throw InputError(fmt::format("{}:{}", where, i + 1),
                         "text after the closing quote of a field; quote the whole field");
      }
    } else {
      while (i < line.size() && line[i] != ',') {
        if (line[i] == '"') {
          throw InputError(fmt::format("{}:{}", where, i + 1),
                           "a quote inside an unquoted field; quote the field and double it");
        }
        f.text += line[i++];
      }
    }
    fields.push_back(std::move(f));
    if (i >= line.size()) break;
    ++i;  // the comma
  }
  return fields;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

double positive_number(const Field& f, const std::string& where, const char* name) {
  const std::string t = trim(f.text);
  double v = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || ec != std::errc() || ptr != t.data() + t.size() || !std::isfinite(v) || v <= 0) {
    throw InputError(fmt::format("{}:{}", where, f.column),
                     fmt::format("{} \"{}\" is not a number > 0", name, f.text));
  }
  return v;
}

fs::path resolve(const std::string& p, const fs::path& dir) {
  const fs::path q(p);
  return q.is_absolute() || dir.empty() ? q : dir / q;
}

const std::array<const char*, 6> kColumns = {"id",       "surface", "scale",
                                             "template", "image",   "element_size"};

}  // namespace

bool valid_subject_id(const std::string& id) {
  if (id.empty() || id.size() > 64 || id[0] == '.') return false;
  for (char c : id) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

int BatchManifest::find(const std::string& id) const {
  for (std::size_t i = 0; i < subjects.size(); ++i) {
    if (subjects[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

BatchManifest parse_batch_manifest(const std::string& text, const fs::path& path) {
  BatchManifest m;
  m.path = path;
  const fs::path dir = path.parent_path();
  const std::string name = path.string();
  std::istringstream in(text);
  std::string line;
  int number = 0;
  std::map<std::string, int> column_of;  // header name -> field index
  std::vector<std::string> header;
  std::map<std::string, int> line_of_id;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    const std::string where = fmt::format("{}:{}", name, number);
    const std::vector<Field> fields = split_record(line, where);
    if (header.empty()) {
      for (std::size_t i = 0; i < fields.size(); ++i) {
        const std::string h = trim(fields[i].text);
        bool known = false;
        for (const char* c : kColumns) known = known || h == c;
        if (!known) {
          throw InputError(fmt::format("{}:{}", where, fields[i].column),
                           fmt::format("unknown column \"{}\"; valid: id, surface, scale, "
                                       "template, image, element_size",
                                       h));
        }
        if (column_of.count(h)) {
          throw InputError(fmt::format("{}:{}", where, fields[i].column),
                           fmt::format("column \"{}\" appears twice", h));
        }
        column_of[h] = static_cast<int>(i);
        header.push_back(h);
      }
      for (const char* required : {"id", "surface"}) {
        if (!column_of.count(required)) {
          throw InputError(
              where + ":1",
              fmt::format("the header has no \"{}\" column (required: id, surface)", required));
        }
      }
      continue;
    }
    if (fields.size() != header.size()) {
      const int col = fields.size() > header.size() ? fields[header.size()].column
                                                    : static_cast<int>(line.size()) + 1;
      throw InputError(
          fmt::format("{}:{}", where, col),
          fmt::format("{} fields where the header has {}", fields.size(), header.size()));
    }
    auto field = [&](const char* c) -> const Field* {
      const auto it = column_of.find(c);
      return it == column_of.end() ? nullptr : &fields[it->second];
    };
    BatchSubject s;
    s.line = number;
    const Field& id = *field("id");
    s.id = trim(id.text);
    if (!valid_subject_id(s.id)) {
      throw InputError(fmt::format("{}:{}", where, id.column),
                       fmt::format("id \"{}\" is not valid: 1 to 64 letters, digits, '_', '-' "
                                   "or '.', not starting with '.'",
                                   id.text));
    }
    if (const auto it = line_of_id.find(s.id); it != line_of_id.end()) {
      throw InputError(fmt::format("{}:{}", where, id.column),
                       fmt::format("id \"{}\" repeats line {}", s.id, it->second));
    }
    line_of_id[s.id] = number;
    const Field& surface = *field("surface");
    if (trim(surface.text).empty()) {
      throw InputError(fmt::format("{}:{}", where, surface.column), "surface is empty");
    }
    s.surface = resolve(trim(surface.text), dir);
    if (const Field* f = field("scale"); f && !trim(f->text).empty()) {
      s.scale = positive_number(*f, where, "scale");
    }
    if (const Field* f = field("element_size"); f && !trim(f->text).empty()) {
      s.element_size = positive_number(*f, where, "element_size");
    }
    if (const Field* f = field("template"); f && !trim(f->text).empty()) {
      s.templ = resolve(trim(f->text), dir);
    }
    if (const Field* f = field("image"); f && !trim(f->text).empty()) {
      s.image = resolve(trim(f->text), dir);
    }
    m.subjects.push_back(std::move(s));
  }
  if (header.empty()) throw InputError(name, "is empty: no header line (id,surface,...)");
  if (m.subjects.empty()) throw InputError(name, "has a header but no subject");
  return m;
}

BatchManifest read_batch_manifest(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_batch_manifest(s.str(), path);
}

}  // namespace femesh
