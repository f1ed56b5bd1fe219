find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE femesh_lib benchmark::benchmark)
  # The synthetic meshes the tests use: #include "support/<name>.hpp".
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endforeach()
# CGAL's AABB tree is the peer the closest-point benchmark compares against;
# the library itself uses its own BVH.
target_link_libraries(closest_point_bench PRIVATE CGAL::CGAL)
# vtkMeshQuality is the peer the quality benchmark compares against, through
# the tests' helper (tests/quality/vtk_mesh_quality.hpp).
target_link_libraries(quality_metrics_bench PRIVATE VTK::FiltersVerdict VTK::CommonDataModel)
