# sources of femesh/model
target_sources(femesh_lib PRIVATE
  add_part.cpp
  build_project_model.cpp
  ct_cell_arrays.cpp
  check_model_definition.cpp
  distribute_force.cpp
  evaluate_model.cpp
  model_json.cpp
  part_topology.cpp
  select_elements.cpp
  select_faces.cpp
  select_nodes.cpp
  check_fe_model.cpp
  element_faces.cpp)
