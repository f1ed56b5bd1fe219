# libFuzzer targets (make fuzz): configured only with FEMESH_FUZZ=ON and clang,
# in build-fuzz/ (the library there is instrumented with
# -fsanitize=fuzzer-no-link,address,undefined; these link -fsanitize=fuzzer).
# Each links only the layer it reads with. Seeds: scripts/fuzz-seeds.sh; runs:
# scripts/fuzz-run.sh; docs/security.md.
set(femesh_fuzz_targets "")
# femesh_fuzz(NAME SOURCE LIBRARY [FORMAT]): the target fuzz_NAME.
function(femesh_fuzz name source library)
  add_executable(fuzz_${name} ${source})
  if(ARGC GREATER 3)
    target_compile_definitions(fuzz_${name} PRIVATE FEMESH_FUZZ_FORMAT="${ARGV3}")
  endif()
  target_link_libraries(fuzz_${name} PRIVATE ${library})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set(femesh_fuzz_targets ${femesh_fuzz_targets} fuzz_${name} PARENT_SCOPE)
endfunction()

foreach(format stl obj ply vtk vtp)
  femesh_fuzz(${format} fuzz_surface.cpp femesh_surface ${format})
endforeach()
# The hex-mesh readers (.vtk, .vtu, .inp) need only core too: compiled here on their
# own, so that mesh_vtk does not wait for the layers below io.
set(io_dir ${PROJECT_SOURCE_DIR}/src/femesh/io)
add_library(fuzz_mesh_readers STATIC ${io_dir}/read_hex_mesh.cpp ${io_dir}/read_inp.cpp
                                     ${io_dir}/read_vtk_hex_mesh.cpp ${io_dir}/read_vtu_appended.cpp
                                     ${io_dir}/vtu_appended_layout.cpp)
target_include_directories(fuzz_mesh_readers PUBLIC ${PROJECT_BINARY_DIR}/layer-include/io)
target_link_libraries(fuzz_mesh_readers PUBLIC femesh_core PRIVATE ${VTK_LIBRARIES})
femesh_fuzz(mesh_vtk fuzz_hex_mesh.cpp fuzz_mesh_readers vtk)
# The raw-appended .vtu reader by itself (read_vtu_appended; VTK's reader
# takes the other layouts), seeded with femesh's and VTK's layouts.
femesh_fuzz(vtu fuzz_vtu_appended.cpp fuzz_mesh_readers)
# The image readers need only core: compiled here on their own, so that the
# image targets do not wait for the layers between (mesh, blocks, ...).
set(image_dir ${PROJECT_SOURCE_DIR}/src/femesh/image)
add_library(fuzz_image_readers STATIC
  ${image_dir}/check_dicom_file.cpp ${image_dir}/ct_image.cpp ${image_dir}/image_frame.cpp ${image_dir}/image_header_fields.cpp
  ${image_dir}/read_dicom_series.cpp ${image_dir}/read_image.cpp ${image_dir}/read_metaimage.cpp
  ${image_dir}/read_nifti.cpp ${image_dir}/read_nrrd.cpp)
target_include_directories(fuzz_image_readers PUBLIC ${PROJECT_BINARY_DIR}/layer-include/image
                           PRIVATE ${GDCM_INCLUDE_DIRS})
target_link_libraries(fuzz_image_readers PUBLIC femesh_core PRIVATE ${VTK_LIBRARIES} gdcmMSFF VTK::zlib)
femesh_fuzz(nii fuzz_image.cpp fuzz_image_readers nii)
femesh_fuzz(mha fuzz_image.cpp fuzz_image_readers mha)
femesh_fuzz(nrrd fuzz_image.cpp fuzz_image_readers nrrd)
femesh_fuzz(dicom fuzz_image.cpp fuzz_image_readers dcm)
femesh_fuzz(project_json fuzz_project_json.cpp femesh_project)
femesh_fuzz(handle_api fuzz_handle_api.cpp femesh_server)
target_include_directories(fuzz_handle_api PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_custom_target(fuzz_targets DEPENDS ${femesh_fuzz_targets})
