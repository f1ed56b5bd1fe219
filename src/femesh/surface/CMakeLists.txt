# sources of femesh/surface
target_sources(femesh_lib PRIVATE
  clean_surface.cpp
  closest_point_index.cpp
  diagnose_surface.cpp
  orient_outward.cpp
  read_surface.cpp
  sample_phalanx.cpp
  signed_volume.cpp)
