# sources of femesh/image: CT images and per-element bone materials
target_sources(femesh_lib PRIVATE
  ct_image.cpp
  ct_material_sections.cpp
  ct_materials.cpp
  ct_materials_json.cpp
  density_modulus.cpp
  image_frame.cpp
  image_header_fields.cpp
  material_bins.cpp
  read_dicom_series.cpp
  read_image.cpp
  read_metaimage.cpp
  read_nifti.cpp
  read_nrrd.cpp
  sample_elements.cpp)
# DICOM through GDCM's own reader (every transfer syntax it decodes).
target_include_directories(femesh_lib PRIVATE ${GDCM_INCLUDE_DIRS})
target_link_libraries(femesh_lib PRIVATE gdcmMSFF)
# NRRD's gzip encoding through the zlib VTK is built with.
target_link_libraries(femesh_lib PRIVATE VTK::zlib)
