// Text headers of MetaImage ("Key = value") and NRRD ("key: value") files:
// the fields femesh needs for geometry, which VTK 9.1's readers drop.
//
// read_header_fields(path, separator, end_key) reads lines up to the first
// blank line, the line whose key is `end_key` (MetaImage's ElementDataFile,
// kept) or 1 MiB, whichever comes first, and returns key -> value with both
// trimmed (keys as written; lookups are case-insensitive). Lines starting
// with '#' and lines without the separator are skipped. Throws InputError
// naming `path` if the file cannot be opened.
// parse_header_numbers reads whitespace / comma / parenthesis separated
// numbers ("(1,0,0) (0,1,0)", "3 3 3"); throws InputError naming
// "where: key" on anything else.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace femesh::detail {

struct HeaderFields {
  std::map<std::string, std::string> fields;  // keys lower-cased
  std::optional<std::string> get(const std::string& key_lower) const;
};

HeaderFields read_header_fields(const std::filesystem::path& path, char separator,
                                const std::string& end_key_lower);

std::vector<double> parse_header_numbers(const std::string& text, const std::string& where,
                                         const std::string& key);

}  // namespace femesh::detail
