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

#include "femesh/core/error.hpp"
#include "femesh/core/vtk_messages.hpp"
#include "femesh/image/image_readers.hpp"

namespace femesh::detail {

RawImage read_nifti(const std::filesystem::path& path) {
  const std::string where = path.string();
  VtkMessages vtk_messages;
  vtkNew<vtkNIFTIImageReader> reader;
  vtk_messages.watch(reader);
  if (reader->CanReadFile(path.c_str()) == 0) throw InputError(where, "not a NIfTI file");
  reader->SetFileName(path.c_str());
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
