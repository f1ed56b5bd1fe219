femesh_add_test_exe(test_mesh
  block_grid_test.cpp
  fill_transfinite_test.cpp
  smoothing_test.cpp
  untangle_hexes_test.cpp
  mesh_surface_test.cpp
  multiblock_grading_test.cpp)
