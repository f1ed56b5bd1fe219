// The format readers behind read_image (read_image.hpp), and what they share.
// Each returns the image in the file's own frame (`frame_of_file`); read_image
// converts to LPS. Internal to the image area.
#pragma once

#include <filesystem>
#include <string>

#include "femesh/core/vtk_messages.hpp"
#include "femesh/image/ct_image.hpp"
#include "femesh/image/image_frame.hpp"

class vtkImageData;

namespace femesh::detail {

struct RawImage {
  CtImage image;  // geometry in frame_of_file
  Frame frame_of_file = Frame::lps;
};

RawImage read_nifti(const std::filesystem::path& path);
RawImage read_metaimage(const std::filesystem::path& path);
RawImage read_nrrd(const std::filesystem::path& path);
RawImage read_dicom_series(const std::filesystem::path& folder);

// Sets image.spacing and image.direction from the linear part of the index ->
// physical map (columns: the physical step of one voxel along i, j, k).
// Throws InputError naming `where` for a singular or sheared grid.
void set_axes_from_matrix(CtImage& image, const Mat3& index_to_physical, const std::string& where);

// Copies the single-component scalars of `data` into image.values (dims
// already set), applying value = slope * raw + intercept. Throws InputError
// naming `where` if the sizes disagree or there are no scalars.
void copy_vtk_scalars(const vtkImageData& data, CtImage& image, double slope, double intercept,
                      const std::string& where);

// After a VTK reader's Update(): throws InputError naming `where` ("VTK could
// not read the <format> file: <VTK's first error>") if the reader reported an
// error code or printed an error.
void check_vtk_read(const std::string& where, const VtkMessages& messages, unsigned long error_code,
                    const char* format);

}  // namespace femesh::detail
