# blocks: block structures, fitting, edits and their history.
femesh_layer(blocks
  apply_edit.cpp
  block_divisions.cpp
  block_structure.cpp
  block_topology.cpp
  blocks_json.cpp
  check_block_structure.cpp
  edge_chains.cpp
  extrude_face.cpp
  fit_block.cpp
  history.cpp
  mirror_blocks.cpp
  move_edits.cpp
  ogrid.cpp
  set_chain_seeds.cpp
  split_block.cpp)
