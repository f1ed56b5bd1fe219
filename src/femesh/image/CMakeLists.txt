# image: CT images (NIfTI, MetaImage, NRRD, DICOM through GDCM), per-element bone materials,
# label maps and the surfaces of their labels.
femesh_layer(image
  check_dicom_file.cpp
  ct_image.cpp
  ct_materials.cpp
  ct_materials_json.cpp
  density_modulus.cpp
  image_frame.cpp
  image_header_fields.cpp
  label_map.cpp
  label_mask.cpp
  label_surface.cpp
  material_bins.cpp
  read_dicom_series.cpp
  read_image.cpp
  read_metaimage.cpp
  read_nifti.cpp
  read_nrrd.cpp
  sample_elements.cpp
  PRIVATE_LIBS ${VTK_LIBRARIES} gdcmMSFF VTK::zlib)
# DICOM through GDCM's own reader (every transfer syntax it decodes).
target_include_directories(femesh_image PRIVATE ${GDCM_INCLUDE_DIRS})
