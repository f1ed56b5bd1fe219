// Choosing the image reader and converting to LPS; see read_image.hpp.
#include "femesh/image/read_image.hpp"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <new>

#include "femesh/core/error.hpp"
#include "femesh/core/input_file.hpp"
#include "femesh/image/image_readers.hpp"

namespace femesh {
namespace {

enum class ImageKind { nifti, metaimage, nrrd, dicom, unknown };

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

ImageKind kind_of(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return ImageKind::dicom;
  const std::string name = lower(path.filename().string());
  auto ends_with = [&](std::string_view suffix) {
    return name.size() >= suffix.size() &&
           name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends_with(".nii") || ends_with(".nii.gz")) return ImageKind::nifti;
  if (ends_with(".mha") || ends_with(".mhd")) return ImageKind::metaimage;
  if (ends_with(".nrrd") || ends_with(".nhdr")) return ImageKind::nrrd;
  return ImageKind::unknown;
}

void read_raw(const std::filesystem::path& path, detail::RawImage& raw, ImageReadResult& r) {
  const std::string where = path.string();
  switch (kind_of(path)) {
    case ImageKind::nifti:
      raw = detail::read_nifti(path);
      r.format = "nifti";
      break;
    case ImageKind::metaimage:
      raw = detail::read_metaimage(path);
      r.format = "metaimage";
      break;
    case ImageKind::nrrd:
      raw = detail::read_nrrd(path);
      r.format = "nrrd";
      break;
    case ImageKind::dicom:
      raw = detail::read_dicom_series(path);
      r.format = "dicom";
      break;
    case ImageKind::unknown:
      throw InputError(where,
                       "unknown image format (valid: .nii, .nii.gz, .mha, .mhd, .nrrd, .nhdr, or "
                       "a folder of DICOM files)");
  }
}

}  // namespace

bool is_image_path(const std::filesystem::path& path) {
  return kind_of(path) != ImageKind::unknown;
}

ImageReadResult read_image_with_report(const std::filesystem::path& path,
                                       const ImageReadOptions& options) {
  const std::string where = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(where, "no such file or folder");
  if (!std::filesystem::is_directory(path, ec)) check_input_file(path);  // not a FIFO
  detail::RawImage raw;
  ImageReadResult r;
  try {
    read_raw(path, raw, r);
  } catch (const std::bad_alloc&) {
    throw InputError(where, "too large to read: out of memory (its declared size is too big)");
  }
  r.file_frame = options.file_frame.value_or(raw.frame_of_file);
  r.file_frame = options.file_frame.value_or(raw.frame_of_file);
  r.image = std::move(raw.image);
  const Mat3 to_lps = frame_change(r.file_frame, Frame::lps);
  r.image.origin = to_lps * r.image.origin;
  r.image.direction = to_lps * r.image.direction;
  return r;
}

CtImage read_image(const std::filesystem::path& path, const ImageReadOptions& options) {
  return read_image_with_report(path, options).image;
}

namespace detail {

void set_axes_from_matrix(CtImage& image, const Mat3& m, const std::string& where) {
  for (int c = 0; c < 3; ++c) {
    const double s = m.col(c).norm();
    if (!(s > 0) || !std::isfinite(s)) {
      throw InputError(
          where, "the voxel spacing along axis " + std::to_string(c) + " is zero or not a number");
    }
    image.spacing[c] = s;
    image.direction.col(c) = m.col(c) / s;
  }
  const Mat3 gram = image.direction.transpose() * image.direction;
  if (!gram.isIdentity(1e-4)) {
    throw InputError(where,
                     "the voxel axes are not orthogonal (a sheared grid), which femesh does not "
                     "support; resample the image first");
  }
}

namespace {

template <class T>
void copy_values(const T* src, CtImage& image, double slope, double intercept) {
  const std::int64_t n = image.num_voxels();
  image.values.resize(static_cast<size_t>(n));
  if (slope == 1.0 && intercept == 0.0) {
    for (std::int64_t v = 0; v < n; ++v) image.values[v] = static_cast<float>(src[v]);
  } else {
    for (std::int64_t v = 0; v < n; ++v)
      image.values[v] = static_cast<float>(slope * static_cast<double>(src[v]) + intercept);
  }
}

}  // namespace

void copy_vtk_scalars(const vtkImageData& data_in, CtImage& image, double slope, double intercept,
                      const std::string& where) {
  auto& data = const_cast<vtkImageData&>(data_in);  // VTK's getters are not const
  vtkDataArray* scalars = data.GetPointData() ? data.GetPointData()->GetScalars() : nullptr;
  if (scalars == nullptr) throw InputError(where, "the file holds no voxel values");
  if (scalars->GetNumberOfComponents() != 1) {
    throw InputError(where, "voxels have " + std::to_string(scalars->GetNumberOfComponents()) +
                                " components; a CT image has one");
  }
  if (scalars->GetNumberOfTuples() != image.num_voxels()) {
    throw InputError(where, "the file holds " + std::to_string(scalars->GetNumberOfTuples()) +
                                " voxel values for " + std::to_string(image.num_voxels()) +
                                " voxels (truncated?)");
  }
  if (slope == 0.0) slope = 1.0;  // NIfTI and DICOM: 0 means no rescale
  void* p = scalars->GetVoidPointer(0);
  switch (scalars->GetDataType()) {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
      copy_values(static_cast<const signed char*>(p), image, slope, intercept);
      break;
    case VTK_UNSIGNED_CHAR:
      copy_values(static_cast<const unsigned char*>(p), image, slope, intercept);
      break;
    case VTK_SHORT:
      copy_values(static_cast<const short*>(p), image, slope, intercept);
      break;
    case VTK_UNSIGNED_SHORT:
      copy_values(static_cast<const unsigned short*>(p), image, slope, intercept);
      break;
    case VTK_INT:
      copy_values(static_cast<const int*>(p), image, slope, intercept);
      break;
    case VTK_UNSIGNED_INT:
      copy_values(static_cast<const unsigned int*>(p), image, slope, intercept);
      break;
    case VTK_FLOAT:
      copy_values(static_cast<const float*>(p), image, slope, intercept);
      break;
    case VTK_DOUBLE:
      copy_values(static_cast<const double*>(p), image, slope, intercept);
      break;
    case VTK_LONG_LONG:
      copy_values(static_cast<const long long*>(p), image, slope, intercept);
      break;
    default:
      throw InputError(where,
                       std::string("unsupported voxel type ") + scalars->GetDataTypeAsString());
  }
  for (float v : image.values) {
    if (!std::isfinite(v)) throw InputError(where, "a voxel value is not a finite number");
  }
}

void check_vtk_read(const std::string& where, const VtkMessages& messages, unsigned long error_code,
                    const char* format) {
  if (!messages.has_errors() && error_code == 0) return;
  std::string reason = messages.error_summary();
  if (reason.empty()) reason = "unreadable (truncated or corrupt?)";
  throw InputError(where, std::string("VTK could not read the ") + format + " file: " + reason);
}

}  // namespace detail
}  // namespace femesh
