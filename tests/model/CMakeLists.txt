femesh_add_test_exe(test_model
  model_definition_test.cpp
  model_selections_test.cpp
  add_part_test.cpp
  element_faces_test.cpp)
