add_test(NAME Solver.CalculixCompression
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/calculix_test.py
          --femesh $<TARGET_FILE:femesh> --data ${FEMESH_SHARED_DATA})
set_tests_properties(Solver.CalculixCompression PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
