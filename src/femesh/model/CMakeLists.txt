# sources of femesh/model
target_sources(femesh_lib PRIVATE
  element_faces.cpp)
