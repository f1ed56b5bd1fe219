// What a batch writes about the whole cohort (docs/batch.md):
//   OUT/summary.csv  one row a subject, in manifest order, with exactly the
//                    columns id,status,hexes,invalid,min_scaled_jacobian,
//                    volume_ratio,seconds,message (RFC 4180 quoting);
//   OUT/report.html  one self-contained page: counts, the cohort's
//                    distributions of minimum scaled Jacobian and volume ratio,
//                    and per subject its row, thumbnail (OUT/<id>/<id>.svg) and
//                    scaled-Jacobian histogram (from OUT/<id>/<id>.json).
// Both written atomically. collect_batch_results reads every subject's stored
// result (batch_subject.hpp): a subject without one is failed, "no result".
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "femesh/project/batch_manifest.hpp"
#include "femesh/project/batch_subject.hpp"

namespace femesh {

std::vector<SubjectResult> collect_batch_results(const BatchManifest& manifest,
                                                 const std::filesystem::path& out);

std::string batch_summary_csv(const std::vector<SubjectResult>& results);
std::string batch_report_html(const BatchManifest& manifest,
                              const std::vector<SubjectResult>& results,
                              const std::filesystem::path& out);

// Writes both files.
void write_batch_summary(const BatchManifest& manifest, const std::vector<SubjectResult>& results,
                         const std::filesystem::path& out);

}  // namespace femesh
