femesh_add_test_exe(test_surface
  clean_surface_test.cpp
  closest_point_index_test.cpp
  diagnose_surface_test.cpp
  read_surface_test.cpp
  hostile_surface_test.cpp
  sample_phalanx_test.cpp
  sample_shapes_test.cpp
  register_surfaces_test.cpp)
# The read tests write their small input files with VTK's writers.
target_link_libraries(test_surface PRIVATE ${VTK_LIBRARIES})
