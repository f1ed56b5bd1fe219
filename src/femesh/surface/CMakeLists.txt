# surface: triangle surfaces, their readers, diagnosis and closest-point search.
femesh_layer(surface
  clean_surface.cpp
  closest_point_index.cpp
  diagnose_surface.cpp
  orient_outward.cpp
  read_ply.cpp
  read_surface.cpp
  sample_phalanx.cpp
  signed_volume.cpp
  PRIVATE_LIBS ${VTK_LIBRARIES})
