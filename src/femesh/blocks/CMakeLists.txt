target_sources(femesh_lib PRIVATE
  fit_block.cpp
  block_divisions.cpp
  block_structure.cpp
  block_topology.cpp
  edge_chains.cpp
  check_block_structure.cpp
  move_edits.cpp
  split_block.cpp
  extrude_face.cpp
  mirror_blocks.cpp
  ogrid.cpp
  set_chain_seeds.cpp
  apply_edit.cpp
  history.cpp
  blocks_json.cpp)
