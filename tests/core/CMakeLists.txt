femesh_add_test_exe(test_core
  distinct_files_test.cpp
  check_legacy_vtk_test.cpp
  atomic_write_cleanup_test.cpp)
