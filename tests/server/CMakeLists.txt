femesh_add_test_exe(test_server
  mesh_buffers_test.cpp
  safe_path_test.cpp
  editor_session_test.cpp
  api_test.cpp
  api_sets_materials_test.cpp
  api_frustum_set_test.cpp
  http_server_test.cpp
  hardening_test.cpp)
# The round trip runs the real HTTP server and a cpp-httplib client.
target_link_libraries(test_server PRIVATE femesh_http httplib::httplib)
