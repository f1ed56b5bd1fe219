# The femesh library, one static library per folder. Each folder is a layer
# that sees only its own headers and those of the layers below it:
#
#   core < surface < blocks < quality < mesh < image < model < io < project < server
#
# A layer's headers are reachable only through an include root of its own
# (build/layer-include/<layer>/femesh/<layer>, a link to the folder), which a
# layer passes on to the layers that link it. So `#include "femesh/model/..."`
# in mesh/ is a compile error, and a call upwards is a link error: the layout
# of the folders is the architecture, checked by every build.
set(FEMESH_LAYER_INCLUDE ${PROJECT_BINARY_DIR}/layer-include)
set(femesh_layer_below "")

# femesh_layer(NAME sources... [PRIVATE_LIBS libs...] [PUBLIC_LIBS libs...]):
# the library femesh_NAME, on top of the layer declared before it.
function(femesh_layer name)
  cmake_parse_arguments(L "" "" "PRIVATE_LIBS;PUBLIC_LIBS" ${ARGN})
  set(root ${FEMESH_LAYER_INCLUDE}/${name})
  file(MAKE_DIRECTORY ${root}/femesh)
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${root}/femesh/${name} SYMBOLIC)
  add_library(femesh_${name} STATIC ${L_UNPARSED_ARGUMENTS})
  target_include_directories(femesh_${name} PUBLIC $<BUILD_INTERFACE:${root}>)
  # -Wno-restrict: GCC 12 false positive on std::string concatenation (GCC bug 105329).
  target_compile_options(femesh_${name} PRIVATE -Wall -Wextra -Wpedantic
                         $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
  target_link_libraries(femesh_${name}
    PUBLIC ${femesh_layer_below} Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json TBB::tbb
           ${L_PUBLIC_LIBS}
    PRIVATE ${L_PRIVATE_LIBS})
  # The Python module (python/) is a shared object that links these static
  # libraries: their code must be position independent. Without semantic
  # interposition the code is what -fPIE gives the CLI (calls within the
  # library stay direct and inlinable).
  if(FEMESH_BUILD_PYTHON)
    set_target_properties(femesh_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    target_compile_options(femesh_${name} PRIVATE -fno-semantic-interposition)
  endif()
endfunction()

foreach(layer core surface blocks quality mesh image model io project server)
  add_subdirectory(${layer})
  set(femesh_layer_below femesh_${layer})
endforeach()

# The whole library, for the CLI, the tests and the benchmarks.
add_library(femesh_lib INTERFACE)
target_link_libraries(femesh_lib INTERFACE femesh_server)
