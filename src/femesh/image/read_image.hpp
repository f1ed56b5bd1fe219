// Reading a CT image with its full physical geometry, in femesh's LPS frame.
//
// read_image(path, options) chooses the reader by the path:
//   .nii, .nii.gz   NIfTI-1/2 (vtkNIFTIImageReader for the voxels). Geometry
//                   from the sform when sform_code > 0, else the qform when
//                   qform_code > 0, else pixdim alone (NIfTI's "method 1");
//                   VTK's slice reversal for qfac = -1 is accounted for;
//                   scl_slope / scl_inter applied; xyzt_units metres or
//                   microns converted to mm. Coordinates are RAS by the format.
//   .mha, .mhd      MetaImage (vtkMetaImageReader for the voxels; the header's
//                   Offset, ElementSpacing and TransformMatrix read here,
//                   since VTK 9.1 ignores the direction). LPS, as ITK writes.
//   .nrrd, .nhdr    NRRD, read here (read_nrrd.cpp: VTK 9.1's reader takes
//                   narrow volumes for vector data): raw, gzip, ascii, any
//                   scalar type, detached headers; "space directions",
//                   "space origin" and "space".
//                   LPS unless "space" says right-anterior-superior.
//   a directory     a DICOM series through GDCM (every transfer syntax GDCM
//                   decodes: JPEG, JPEG-LS, JPEG 2000, RLE), slices sorted by
//                   their position along the slice normal; Rescale Slope /
//                   Intercept applied. LPS, as DICOM defines.
// options.file_frame overrides the frame the file's coordinates are in (for
// files written by tools that ignore their format's convention).
//
// The result is always in LPS (ct_image.hpp): a RAS file's origin and
// direction are multiplied by diag(-1, -1, 1); the voxels are not moved.
//
// Errors (InputError naming the file or folder): missing, unknown extension,
// unreadable, truncated or corrupt (VTK's or GDCM's reason kept), more than
// one component or a 4-D image, a sheared or singular voxel grid, a DICOM
// folder without one consistent series. Nothing is printed.
// Cost: O(#voxels) time, 4 bytes a voxel (plus the file's own type while reading).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "femesh/image/ct_image.hpp"
#include "femesh/image/image_frame.hpp"

namespace femesh {

struct ImageReadOptions {
  std::optional<Frame> file_frame;  // none: the format's convention
};

struct ImageReadResult {
  CtImage image;                  // in LPS
  std::string format;             // "nifti", "metaimage", "nrrd", "dicom"
  Frame file_frame = Frame::lps;  // the frame the file's coordinates were taken in
};

ImageReadResult read_image_with_report(const std::filesystem::path& path,
                                       const ImageReadOptions& options = {});

CtImage read_image(const std::filesystem::path& path, const ImageReadOptions& options = {});

// True if read_image would try to read `path` as an image (by its extension,
// or a directory): lets the CLI tell an image from a surface or a mesh.
bool is_image_path(const std::filesystem::path& path);

}  // namespace femesh
