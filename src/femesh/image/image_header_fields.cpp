// Text header fields of MetaImage and NRRD files; see image_header_fields.hpp.
#include "femesh/image/image_header_fields.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <fstream>

#include "femesh/core/error.hpp"

namespace femesh::detail {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

}  // namespace

std::optional<std::string> HeaderFields::get(const std::string& key_lower) const {
  const auto it = fields.find(key_lower);
  if (it == fields.end()) return std::nullopt;
  return it->second;
}

HeaderFields read_header_fields(const std::filesystem::path& path, char separator,
                                const std::string& end_key_lower) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open the file");
  HeaderFields h;
  std::string line;
  size_t total = 0;
  while (total < (1u << 20) && std::getline(in, line)) {
    total += line.size() + 1;
    const std::string t = trim(line);
    if (t.empty()) break;
    if (t[0] == '#') continue;
    const auto sep = t.find(separator);
    if (sep == std::string::npos) continue;
    std::string key = trim(t.substr(0, sep));
    std::transform(key.begin(), key.end(), key.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    // NRRD's key/value pairs use ":=": keep the value clean.
    std::string value = t.substr(sep + 1);
    if (!value.empty() && value[0] == '=') value.erase(0, 1);
    h.fields[key] = trim(value);
    if (key == end_key_lower) break;
  }
  return h;
}

std::vector<double> parse_header_numbers(const std::string& text, const std::string& where,
                                         const std::string& key) {
  std::vector<double> out;
  size_t i = 0;
  auto is_sep = [](char c) {
    return c == ' ' || c == '\t' || c == ',' || c == '(' || c == ')' || c == '\r';
  };
  while (i < text.size()) {
    if (is_sep(text[i])) {
      ++i;
      continue;
    }
    size_t j = i;
    while (j < text.size() && !is_sep(text[j])) ++j;
    double v = 0;
    const auto [ptr, ec] = std::from_chars(text.data() + i, text.data() + j, v);
    if (ec != std::errc() || ptr != text.data() + j) {
      throw InputError(where, key + ": cannot read '" + text.substr(i, j - i) + "' as a number");
    }
    out.push_back(v);
    i = j;
  }
  return out;
}

}  // namespace femesh::detail
