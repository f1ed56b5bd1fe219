add_executable(femesh
  main.cpp
  cli_common.cpp
  mesh_outputs.cpp
  output_checks.cpp
  option_values.cpp
  cmd_mesh.cpp
  cmd_info.cpp
  label_map_cli.cpp
  cmd_quality.cpp
  cmd_demo.cpp
  ct_material_options.cpp
  cmd_materials.cpp
  cmd_project_materials.cpp
  cmd_project.cpp
  cmd_project_model.cpp
  cmd_serve.cpp
  cmd_batch.cpp
  cmd_project_refit.cpp
  meshing_flags.cpp
  cmd_options.cpp
  cmd_stages.cpp)
target_compile_options(femesh PRIVATE -Wall -Wextra -Wpedantic)
# femesh_http: `femesh serve`'s HTTP server (cpp-httplib), on top of femesh_lib.
target_link_libraries(femesh PRIVATE femesh_lib femesh_http CLI11::CLI11)
# `make` builds build/femesh: put the executable at the top of the build tree.
set_target_properties(femesh PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
