// libFuzzer target: handle_api, the editor's API, on a live session.
//
// An input is "METHOD TARGET\nBODY": the first line names the method and the
// target (path and query), the rest is the body, sent as application/json.
// The session is one two-block project in a private folder, kept across
// inputs (edits accumulate, as in a real session; every 1000 inputs it is
// opened afresh). A 5xx answer ("internal error") is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "blocks/block_test_support.hpp"
#include "femesh/project/project_json.hpp"
#include "femesh/server/api.hpp"
#include "femesh/server/editor_session.hpp"

namespace fs = std::filesystem;

namespace {

std::unique_ptr<femesh::EditorSession> fresh_session() {
  const fs::path dir =
      fs::temp_directory_path() / ("femesh-fuzz-api-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  femesh::ProjectFile p;
  p.name = "blocks";
  p.history = femesh::History(femesh::test::block_grid(2, 1, 1, 2));  // two unit blocks
  femesh::write_project(dir / "blocks.femesh.json", p);
  return std::make_unique<femesh::EditorSession>(dir / "blocks.femesh.json");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static std::unique_ptr<femesh::EditorSession> session;
  static int uses = 0;
  if (!session || ++uses % 1000 == 0) session = fresh_session();
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t nl = input.find('\n');
  const std::string line = input.substr(0, nl);
  const std::string body = nl == std::string::npos ? std::string() : input.substr(nl + 1);
  const std::size_t space = line.find(' ');
  if (space == std::string::npos) return 0;
  const std::string method = line.substr(0, space);
  const std::string target = line.substr(space + 1);
  if (target.rfind("/api", 0) != 0) return 0;
  // Endpoints that mesh (build, mesh, quality, sets, export) are left out:
  // a fuzzed edit can ask for millions of hexes, which is slow, not wrong,
  // and would drown the run in timeouts. Their query parsing is the shared
  // check_query / query_bool that the other endpoints exercise.
  for (const char* meshing :
       {"/api/build", "/api/mesh", "/api/quality", "/api/sets", "/api/export"}) {
    if (target.rfind(meshing, 0) == 0 && target.rfind("/api/build/status", 0) != 0) return 0;
  }
  const femesh::ApiResponse r =
      femesh::handle_api(*session, femesh::make_api_request(method, target, body));
  if (r.status >= 500) {
    std::fprintf(stderr, "handle_api answered %d: %s\n", r.status, r.body.c_str());
    std::abort();
  }
  return 0;
}
