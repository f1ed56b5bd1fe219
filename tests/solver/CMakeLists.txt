add_test(NAME Solver.CalculixCompression
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/calculix_test.py
          --femesh $<TARGET_FILE:femesh> --data ${FEMESH_SHARED_DATA})
set_tests_properties(Solver.CalculixCompression PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
# Models built in C++ (add_part, write_inp_model) and solved by CalculiX.
femesh_add_test_exe(test_solver calculix_model_test.cpp)
add_test(NAME Solver.CalculixTorusGrid
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/calculix_torus_test.py
          --femesh $<TARGET_FILE:femesh>)
set_tests_properties(Solver.CalculixTorusGrid PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
add_test(NAME Solver.CalculixIterativePhalanx
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/calculix_iterative_test.py
          --femesh $<TARGET_FILE:femesh> --data ${FEMESH_SHARED_DATA})
set_tests_properties(Solver.CalculixIterativePhalanx PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
# The same on the default femur deck (issue 18 saw 0.33 % sideways there).
add_test(NAME Solver.CalculixIterativeFemur
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/calculix_iterative_test.py
          --femesh $<TARGET_FILE:femesh> --data ${FEMESH_SHARED_DATA} --surface femur_r.vtp)
set_tests_properties(Solver.CalculixIterativeFemur PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
femesh_scale_test_timeouts()
