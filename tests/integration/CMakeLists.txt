femesh_add_test_exe(test_integration
  mesh_bones_test.cpp
  multiblock_test.cpp
  sphere_ogrid_test.cpp
  refit_test.cpp)
