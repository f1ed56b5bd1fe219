femesh_add_test_exe(test_quality
  check_hex_topology_test.cpp
  hex_quality_test.cpp
  jacobian_bernstein_test.cpp
  iafemesh_quality_test.cpp)
# The cross-check against vtkMeshQuality needs VTK in the test itself.
target_link_libraries(test_quality PRIVATE VTK::FiltersVerdict VTK::CommonDataModel)
