# core: types, errors, the hex mesh and its conventions, element faces, atomic writes.
femesh_layer(core
  atomic_write.cpp
  input_file.cpp
  check_legacy_vtk.cpp
  distinct_files.cpp
  element_faces.cpp
  vtk_messages.cpp
  PRIVATE_LIBS ${VTK_LIBRARIES})
