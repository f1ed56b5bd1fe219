# sources of femesh/quality
target_sources(femesh_lib PRIVATE
  check_hex_topology.cpp
  hex_quality.cpp)
# Verdict's C functions are called directly (see verdict_api.hpp).
target_link_libraries(femesh_lib PRIVATE VTK::verdict)
