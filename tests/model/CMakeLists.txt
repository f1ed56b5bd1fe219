femesh_add_test_exe(test_model
  element_faces_test.cpp)
