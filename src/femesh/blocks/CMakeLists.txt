target_sources(femesh_lib PRIVATE
  fit_block.cpp
  block_divisions.cpp)
