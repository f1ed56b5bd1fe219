femesh_add_test_exe(test_blocks
  fit_block_test.cpp
  block_divisions_test.cpp
  block_structure_test.cpp
  edits_test.cpp
  ogrid_test.cpp)
