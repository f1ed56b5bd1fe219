find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per area; the shared data lives beside the checkout.
set(FEMESH_SHARED_DATA ${PROJECT_SOURCE_DIR}/../shared/data)
function(femesh_add_test_exe name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE femesh_lib GTest::gtest_main)
  # Helpers shared across areas: #include "support/<name>.hpp".
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    FEMESH_SHARED_DATA="${FEMESH_SHARED_DATA}"
    FEMESH_EXE="$<TARGET_FILE:femesh>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

foreach(area core surface blocks mesh quality image model io server integration solver cli python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
