femesh_add_test_exe(test_image
  ct_materials_test.cpp
  femur_ct_test.cpp
  label_map_test.cpp
  read_image_test.cpp
  huge_image_test.cpp
  image_fuzz_findings_test.cpp
  read_nrrd_dicom_test.cpp
  sample_elements_test.cpp
  voxel_inside_test.cpp
  vertebra_label_test.cpp)
# read_nrrd_dicom_test writes its DICOM series with GDCM.
target_link_libraries(test_image PRIVATE gdcmMSFF)
# label_map_test writes its NIfTI label maps with VTK's writer.
target_link_libraries(test_image PRIVATE VTK::IOImage VTK::CommonDataModel)
