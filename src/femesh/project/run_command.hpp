// Starting other programs without a shell: the batch's subject processes and
// Slurm's client commands (sbatch, squeue).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace femesh {

struct CommandResult {
  int exit_code = -1;  // the exit status, or 128 + signal if killed; -1 if it did not start
  std::string output;  // stdout
  std::string errors;  // stderr
};

// Runs argv[0] (searched in PATH) with the arguments and waits; captures
// stdout and stderr. Never throws: a program that cannot start gives
// exit_code -1 and the reason in errors.
CommandResult run_command(const std::vector<std::string>& argv);

// Starts argv with stdout and stderr appended to `log` (created), stdin from
// /dev/null; returns its pid, or throws InputError naming argv[0].
int spawn_process(const std::vector<std::string>& argv, const std::filesystem::path& log);

// Waits for any child; returns {pid, exit code as in CommandResult}, or none
// when there is no child left.
std::optional<std::pair<int, int>> wait_any_child();

// The path of the running executable (/proc/self/exe).
std::filesystem::path current_executable();

// `s` quoted for a POSIX shell ('...').
std::string shell_quote(const std::string& s);

}  // namespace femesh
