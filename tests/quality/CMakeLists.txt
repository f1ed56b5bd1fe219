femesh_add_test_exe(test_quality
  check_hex_topology_test.cpp
  hex_element_quality_test.cpp
  hex_quality_test.cpp
  quality_report_test.cpp
  jacobian_bernstein_test.cpp
  iafemesh_quality_test.cpp
  variant_score_test.cpp)
# The cross-checks against Verdict's own functions (verdict_api.hpp) and
# vtkMeshQuality need VTK in the test itself.
target_link_libraries(test_quality PRIVATE VTK::verdict VTK::FiltersVerdict VTK::CommonDataModel)
