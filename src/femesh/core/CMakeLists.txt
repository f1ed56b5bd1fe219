target_sources(femesh_lib PRIVATE
  atomic_write.cpp
  vtk_messages.cpp)
