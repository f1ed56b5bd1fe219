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
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT ${FEMESH_TEST_DISCOVERY_TIMEOUT}
                       PROPERTIES TIMEOUT ${FEMESH_TEST_TIMEOUT})
endfunction()

# Under AddressSanitizer + UndefinedBehaviorSanitizer (make sanitize) the code
# runs several times slower, though the whole-pipeline tests run smaller cases
# there (FEMESH_TEST_SANITIZED, support/sanitized_run.hpp): every timeout is
# three times the Release one (the script-driven tests' too, below).
if(FEMESH_SANITIZE OR FEMESH_FUZZ)
  set(FEMESH_TEST_TIMEOUT_FACTOR 3)
else()
  set(FEMESH_TEST_TIMEOUT_FACTOR 1)
endif()
math(EXPR FEMESH_TEST_TIMEOUT "300 * ${FEMESH_TEST_TIMEOUT_FACTOR}")
math(EXPR FEMESH_TEST_DISCOVERY_TIMEOUT "60 * ${FEMESH_TEST_TIMEOUT_FACTOR}")
# For the folders whose tests are scripts (add_test): called at the end of
# their CMakeLists.txt, it scales the TIMEOUT each of their tests was given.
function(femesh_scale_test_timeouts)
  if(FEMESH_TEST_TIMEOUT_FACTOR GREATER 1)
    get_property(folder_tests DIRECTORY PROPERTY TESTS)
    foreach(t IN LISTS folder_tests)
      get_test_property(${t} TIMEOUT timeout)
      if(timeout)
        math(EXPR timeout "${timeout} * ${FEMESH_TEST_TIMEOUT_FACTOR}")
        set_tests_properties(${t} PROPERTIES TIMEOUT ${timeout})
      endif()
    endforeach()
  endif()
endfunction()

foreach(area core surface blocks mesh quality image model io server integration solver cli python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
