// The meshing pipeline's stages as one table of data: what each does and
// why, the phases it records in the PhaseLog (the --json `phases` keys), the
// meshing options it reads (keys of project/meshing_option_table) and where
// its report stands in `femesh mesh --json`.
//
// From this one table come `femesh stages` (its list, --json and --markdown),
// the --json `stages` array (each stage's time, in pipeline order), the
// timing lines of the printed summary and docs/pipeline.md's stage list (a
// generated section a test keeps equal to `femesh stages --markdown`). Tests
// check that every phase a run records belongs to a row, that every option
// named is in the option table and that every report path is in the --json.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "femesh/core/phase_log.hpp"

namespace femesh {

enum class StageMethod { all, block, grid };

struct PipelineStage {
  std::string_view name;
  StageMethod method;                     // which mesher runs it
  std::vector<std::string_view> phases;   // PhaseLog names it records (may be none)
  std::string_view code;                  // where it is (src/femesh/...)
  std::string_view what;                  // what it does
  std::string_view why;                   // why it is there and there
  std::vector<std::string_view> options;  // meshing option keys it reads
  std::vector<std::string_view> report;   // its fields' paths in `femesh mesh --json`
  std::string_view cost;
};

// In pipeline order.
std::span<const PipelineStage> pipeline_stages();

// "all", "block" or "grid".
const char* stage_method_name(StageMethod m);

// The stage that records the phase, or nullptr.
const PipelineStage* stage_of_phase(std::string_view phase);

// The table as docs/pipeline.md's generated section.
std::string pipeline_stages_markdown();

// One entry per stage that recorded time in log, in table order: name,
// seconds (summed over its phases and repeats) and runs; then the phases no
// stage claims (reading, writing, the model), by their own names.
struct StageTime {
  std::string name;
  double seconds = 0;
  int runs = 0;
};
std::vector<StageTime> stage_times(const PhaseLog& log);

}  // namespace femesh
