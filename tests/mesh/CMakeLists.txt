femesh_add_test_exe(test_mesh
  block_grid_test.cpp
  fill_transfinite_test.cpp
  smoothing_test.cpp
  untangle_hexes_test.cpp
  mesh_surface_test.cpp
  guarded_smoothing_test.cpp
  winslow_nodes_test.cpp
  multiblock_grading_test.cpp
  quadratic_hexes_test.cpp
  project_along_test.cpp
  restore_validity_test.cpp
  insert_boundary_layer_test.cpp
  layer_thickness_test.cpp
  boundary_layer_options_test.cpp
  improve_surface_quads_test.cpp
  variant_acceptance_test.cpp)
femesh_add_test_exe(test_optimize_hexes optimize_hexes_test.cpp edge_length_bounds_test.cpp)
femesh_add_test_exe(test_default_pipeline default_pipeline_bones_test.cpp)
femesh_add_test_exe(test_grid_method grid_method_test.cpp)
