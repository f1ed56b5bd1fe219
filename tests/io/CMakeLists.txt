femesh_add_test_exe(test_io
  format_inp_number_test.cpp
  iafemesh_blocks_test.cpp
  project_description_test.cpp
  project_json_test.cpp
  hostile_project_test.cpp
  project_v2_test.cpp
  read_hex_mesh_test.cpp
  read_inp_test.cpp
  read_vtu_appended_test.cpp
  write_feb_test.cpp
  write_inp_model_test.cpp
  write_inp_test.cpp
  write_model_vtu_test.cpp
  write_msh_test.cpp
  write_surface_mesh_test.cpp
  write_vtu_test.cpp)
# write_vtu's output is inspected with VTK's own reader.
target_link_libraries(test_io PRIVATE VTK::IOXML VTK::CommonDataModel)
