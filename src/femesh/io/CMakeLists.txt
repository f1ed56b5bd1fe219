# io: mesh and model readers and writers (Abaqus/CalculiX, FEBio, Gmsh, VTK).
femesh_layer(io
  format_inp_number.cpp
  iafemesh_blocks.cpp
  inp_lines.cpp
  read_hex_mesh.cpp
  read_inp.cpp
  read_vtk_hex_mesh.cpp
  read_vtu_appended.cpp
  vtu_appended_layout.cpp
  text_chunks.cpp
  write_feb.cpp
  write_inp.cpp
  write_inp_model.cpp
  write_model_vtu.cpp
  write_msh.cpp
  write_surface_mesh.cpp
  write_surface_stl.cpp
  write_vtu.cpp
  write_by_extension.cpp
  PRIVATE_LIBS ${VTK_LIBRARIES})
