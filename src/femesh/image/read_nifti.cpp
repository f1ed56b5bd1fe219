// NIfTI images (.nii, .nii.gz); see read_image.hpp.
//
// vtkNIFTIImageReader reads the voxels. It reverses the slice order when
// qfac = -1 (VTK wants right-handed indices) and hands back the sform and
// qform already adjusted to its own slice order, with pixdim factored out:
// physical = M * (spacing .* ijk + vtk_origin). So the index -> RAS map of the
// image VTK returns is M3 * diag(spacing), offset M3 * vtk_origin + t.
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageHeader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <limits>

#include "femesh/core/error.hpp"
#include "femesh/core/vtk_messages.hpp"
#include "femesh/image/image_readers.hpp"

namespace femesh::detail {
namespace {

// Refuses dimensions whose voxels the file cannot hold, before VTK allocates
// them: an uncompressed file must hold them after vox_offset; a gzip file can
// expand at most about 1032 times (deflate's limit).
void check_declared_size(const std::filesystem::path& path, vtkNIFTIImageHeader& header) {
  const std::string where = path.string();
  long double voxels = 1;
  std::string dims;
  const int num_dims = std::clamp(static_cast<int>(header.GetDim(0)), 1, 7);
  for (int d = 1; d <= num_dims; ++d) {
    const auto n = header.GetDim(d);
    if (n < 1) throw InputError(where, "dimension " + std::to_string(d) + " is " + std::to_string(n));
    voxels *= static_cast<long double>(n);
    dims += (d > 1 ? "x" : "") + std::to_string(n);
  }
  if (voxels > static_cast<long double>(std::numeric_limits<std::int32_t>::max())) {
    throw InputError(where, "declares " + dims + " voxels, more than 2^31 (a CT image has far fewer)");
  }
  const long double bytes = voxels * std::max(1, static_cast<int>(header.GetBitPix())) / 8;
  std::error_code ec;
  const auto size = static_cast<long double>(std::filesystem::file_size(path, ec));
  if (ec) throw InputError(where, "cannot be read: " + ec.message());
  std::string name = path.filename().string();
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool gzip = name.size() > 3 && name.compare(name.size() - 3, 3, ".gz") == 0;
  const long double limit = gzip ? size * 1100 : size - static_cast<long double>(header.GetVoxOffset());
  if (bytes > limit) {
    throw InputError(where, "declares " + dims + " voxels of " +
                                std::to_string(header.GetBitPix()) + " bits (" +
                                std::to_string(static_cast<long long>(bytes)) +
                                " bytes), more than the file's " +
                                std::to_string(static_cast<long long>(size)) + " bytes" +
                                (gzip ? " can expand to" : " hold"));
  }
}

}  // namespace

RawImage read_nifti(const std::filesystem::path& path) {
  const std::string where = path.string();
  VtkMessages vtk_messages;
  vtkNew<vtkNIFTIImageReader> reader;
  vtk_messages.watch(reader);
  if (reader->CanReadFile(path.c_str()) == 0) throw InputError(where, "not a NIfTI file");
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();  // the header only
  detail::check_vtk_read(where, vtk_messages, reader->GetErrorCode(), "NIfTI");
  check_declared_size(path, *reader->GetNIFTIHeader());
  reader->Update();
  detail::check_vtk_read(where, vtk_messages, reader->GetErrorCode(), "NIfTI");
  vtkNIFTIImageHeader* header = reader->GetNIFTIHeader();
  for (int d = 4; d <= 7 && d <= header->GetDim(0); ++d) {
    if (header->GetDim(d) > 1) {
      throw InputError(where, "a " + std::to_string(header->GetDim(0)) +
                                  "-D image; a CT image has 3 dimensions");
    }
  }
  vtkImageData* data = reader->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  RawImage raw;
  raw.frame_of_file = Frame::ras;
  CtImage& image = raw.image;
  image.dims = {dims[0], dims[1], dims[2]};
  if (image.num_voxels() == 0) throw InputError(where, "the image has no voxels");

  Mat3 m3 = Mat3::Identity();
  Vec3 t = Vec3::Zero();
  vtkMatrix4x4* form = nullptr;
  if (header->GetSFormCode() > 0) {
    form = reader->GetSFormMatrix();
  } else if (header->GetQFormCode() > 0) {
    form = reader->GetQFormMatrix();
  }
  if (form != nullptr) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m3(r, c) = form->GetElement(r, c);
      t[r] = form->GetElement(r, 3);
    }
  }
  const double* vtk_spacing = data->GetSpacing();
  const double* vtk_origin = data->GetOrigin();
  const Vec3 spacing(vtk_spacing[0], vtk_spacing[1], vtk_spacing[2]);
  // Lengths to mm (NIFTI_UNITS_METER 1, _MM 2, _MICRON 3; 0 unknown: mm).
  double to_mm = 1.0;
  switch (header->GetXYZTUnits() & 7) {
    case 1:
      to_mm = 1000.0;
      break;
    case 3:
      to_mm = 1e-3;
      break;
    default:
      break;
  }
  set_axes_from_matrix(image, to_mm * m3 * spacing.asDiagonal(), where);
  image.origin = to_mm * (m3 * Vec3(vtk_origin[0], vtk_origin[1], vtk_origin[2]) + t);
  copy_vtk_scalars(*data, image, reader->GetRescaleSlope(), reader->GetRescaleIntercept(), where);
  return raw;
}

}  // namespace femesh::detail
