target_sources(femesh_lib PRIVATE
  block_grid.cpp
  node_adjacency.cpp
  fill_transfinite.cpp)
if(FEMESH_LEAD_BUILD)
target_sources(femesh_lib PRIVATE
  project_nodes.cpp
  smooth_surface_nodes.cpp
  generate_block_mesh.cpp
  mesh_surface.cpp
  result_json.cpp)
endif()
