# server: the editor's session and JSON API (plain library code, no HTTP) ...
femesh_layer(server
  api.cpp
  editor_session.cpp
  evaluated_sets.cpp
  mesh_buffers.cpp
  quality_arrays.cpp
  safe_path.cpp
  web_files.cpp)
# ... and the HTTP layer over them, a library of its own: only it, the CLI and
# the server's tests link cpp-httplib.
add_library(femesh_http STATIC http_server.cpp bounded_http_server.cpp)
target_compile_options(femesh_http PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(femesh_http PUBLIC femesh_server PRIVATE httplib::httplib)
