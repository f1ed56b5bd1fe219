# The femesh library. Each area adds its own sources (target_sources) in its
# CMakeLists.txt, so the layout of the folders is the layout of the library.
add_library(femesh_lib STATIC)
set_target_properties(femesh_lib PROPERTIES OUTPUT_NAME femesh)
target_include_directories(femesh_lib PUBLIC ${PROJECT_SOURCE_DIR}/src)
# -Wno-restrict: GCC 12 false positive on std::string concatenation (GCC bug 105329).
target_compile_options(femesh_lib PRIVATE -Wall -Wextra -Wpedantic -Wno-restrict)
target_link_libraries(femesh_lib
  PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json TBB::tbb
  PRIVATE ${VTK_LIBRARIES})

foreach(area core surface blocks mesh quality image model io server)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
