target_sources(femesh_lib PRIVATE
  block_grid.cpp
  node_adjacency.cpp
  fill_transfinite.cpp)
target_sources(femesh_lib PRIVATE
  ray_surface_index.cpp
  project_nodes.cpp
  smooth_surface_nodes.cpp
  improve_surface_quads.cpp
  equalize_edge_chain.cpp
  untangle_hexes.cpp
  harmonic_nodes.cpp
  guarded_smoothing.cpp
  sharp_edges.cpp
  winslow_nodes.cpp
  generate_multiblock_mesh.cpp
  insert_boundary_layer.cpp
  mesh_block_structure.cpp
  mesh_surface.cpp
  surface_fit.cpp
  quadratic_hexes.cpp
  build_project.cpp
  result_json.cpp)
target_sources(femesh_lib PRIVATE
  node_hex_incidence.cpp
  hexes_within_rings.cpp
  hex_barrier_energy.cpp
  minimize_lbfgs.cpp
  hex_region_energy.cpp
  optimize_hexes.cpp
  restore_validity.cpp)
