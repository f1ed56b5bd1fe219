# The Python module: `import femesh` (python/femesh/__init__.py) over the
# compiled femesh._femesh (pybind11), both in ${CMAKE_BINARY_DIR}/python/femesh,
# so that PYTHONPATH=build/python is all a user sets.
#
# Built for Debian's Python 3.11, /usr/bin/python3, named explicitly: the
# `python3` first on a PATH may be another interpreter (pyenv, conda) whose
# ABI the module would not match.
set(FEMESH_PYTHON /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for")
set(Python_EXECUTABLE ${FEMESH_PYTHON})
find_package(Python 3.11 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(WARNING "femesh: the Python module is not built: it needs ${FEMESH_PYTHON} with its "
                  "headers and pybind11 (run scripts/install-deps.sh)")
  return()
endif()

set(FEMESH_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/femesh)
# NO_EXTRAS: no LTO (the library it links is not LTO) and no strip step.
pybind11_add_module(_femesh MODULE NO_EXTRAS
  src/module.cpp
  src/call_context.cpp
  src/json_bridge.cpp
  src/surface_bindings.cpp
  src/mesh_bindings.cpp
  src/project_bindings.cpp
  src/materials_bindings.cpp)
target_link_libraries(_femesh PRIVATE femesh_project)
target_compile_options(_femesh PRIVATE -Wall -Wextra)
set_target_properties(_femesh PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${FEMESH_PYTHON_DIR})

# The pure-Python part, copied beside the module (again whenever it changes).
foreach(file __init__.py)
  configure_file(femesh/${file} ${FEMESH_PYTHON_DIR}/${file} COPYONLY)
endforeach()
