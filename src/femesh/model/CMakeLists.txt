# model: the FE model (parts, sets, surfaces, materials, BCs, steps) and its definition by rules.
femesh_layer(model
  add_part.cpp
  check_fe_model.cpp
  check_model_definition.cpp
  ct_material_sections.cpp
  distribute_force.cpp
  evaluate_model.cpp
  model_json.cpp
  part_topology.cpp
  select_elements.cpp
  select_faces.cpp
  select_nodes.cpp)
