// A cohort's batch manifest: CSV with a header line, one subject a row
// (docs/batch.md).
//
// Columns: `id` and `surface` required; `scale` (> 0, default 1), `template`
// (a project file to re-fit to the subject), `image` (a CT for materials) and
// `element_size` (> 0) optional, in any order; no other column. Fields follow
// RFC 4180: separated by commas, optionally in double quotes (a quoted field
// may hold commas and "" for a quote); blank lines and lines starting with '#'
// are skipped; a UTF-8 byte-order mark and CR line ends are accepted. Paths
// are relative to the manifest's directory unless absolute. An id is 1 to 64
// letters, digits, '_', '-' or '.', not starting with '.', unique.
//
// read_batch_manifest throws InputError whose where is "MANIFEST:LINE:COLUMN"
// (1-based; the column is the character where the bad field starts) and names
// the field: one line per error, the first found.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace femesh {

struct BatchSubject {
  std::string id;
  std::filesystem::path surface;  // resolved against the manifest's directory
  double scale = 1.0;
  std::optional<std::filesystem::path> templ;  // project to re-fit ("template" column)
  std::optional<std::filesystem::path> image;  // CT for materials
  std::optional<double> element_size;
  int line = 0;  // line number in the manifest
};

struct BatchManifest {
  std::filesystem::path path;
  std::vector<BatchSubject> subjects;
  // The index of the subject of that id, or -1.
  int find(const std::string& id) const;
};

BatchManifest parse_batch_manifest(const std::string& text, const std::filesystem::path& path);
BatchManifest read_batch_manifest(const std::filesystem::path& path);

// True if `id` is a valid subject id (see above).
bool valid_subject_id(const std::string& id);

}  // namespace femesh
