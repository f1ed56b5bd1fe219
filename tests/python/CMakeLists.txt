# The Python module's tests (python/): unittest scripts run by Debian's
# /usr/bin/python3 with PYTHONPATH=build/python, against the CLI.
if(NOT TARGET _femesh)
  return()
endif()
foreach(name mesh errors project gil materials docs_example)
  add_test(NAME Python.${name}
    COMMAND ${FEMESH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${name}_test.py
            --femesh $<TARGET_FILE:femesh> --data ${FEMESH_SHARED_DATA})
  set_tests_properties(Python.${name} PROPERTIES TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
endforeach()
