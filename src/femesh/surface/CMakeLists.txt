# surface: triangle surfaces, their readers, diagnosis and closest-point search.
femesh_layer(surface
  cap_holes.cpp
  clean_surface.cpp
  closest_point_index.cpp
  diagnose_surface.cpp
  implicit_surface.cpp
  orient_outward.cpp
  read_ascii_stl.cpp
  read_obj.cpp
  read_ply.cpp
  read_surface.cpp
  sample_phalanx.cpp
  sample_shapes.cpp
  signed_volume.cpp
  register_surfaces.cpp
  PRIVATE_LIBS ${VTK_LIBRARIES})
