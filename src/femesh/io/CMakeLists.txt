# sources of femesh/io
target_sources(femesh_lib PRIVATE
  format_inp_number.cpp
  iafemesh_blocks.cpp
  project_description.cpp
  project_json.cpp
  read_hex_mesh.cpp
  read_inp.cpp
  read_vtk_hex_mesh.cpp
  inp_lines.cpp
  text_chunks.cpp
  write_inp.cpp
  write_feb.cpp
  write_inp_model.cpp
  write_model_vtu.cpp
  write_msh.cpp
  write_surface_mesh.cpp
  write_surface_stl.cpp
  write_vtu.cpp)
