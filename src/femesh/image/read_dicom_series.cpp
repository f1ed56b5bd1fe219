// DICOM series (a folder) through GDCM; see read_image.hpp.
//
// Every regular file of the folder is a slice (files GDCM cannot read as an
// image are refused, naming the first). Slices are sorted by gdcm::IPPSorter:
// by Image Position (Patient) along the normal row x column of their common
// Image Orientation (Patient); the slice spacing is the constant step it
// finds (an uneven series is refused). One multi-frame file is read as is.
// Geometry, in LPS (DICOM's patient frame):
//   i axis  the row direction (first triple of Image Orientation), step Pixel Spacing[1]
//   j axis  the column direction (second triple), step Pixel Spacing[0]
//   k axis  row x column, step the sorted slices' spacing
//   origin  Image Position (Patient) of the first sorted slice
// GDCM decodes the pixel data of any transfer syntax it supports (JPEG,
// JPEG-LS, JPEG 2000, RLE, deflate); Rescale Slope / Intercept give HU.
#include <gdcmIPPSorter.h>
#include <gdcmImage.h>
#include <gdcmImageReader.h>
#include <gdcmTrace.h>

#include <algorithm>
#include <cstring>

#include "femesh/core/error.hpp"
#include "femesh/image/image_readers.hpp"

namespace femesh::detail {
namespace {

struct Slice {
  std::array<unsigned, 3> dims{};
  Vec3 origin = Vec3::Zero(), row = Vec3::UnitX(), column = Vec3::UnitY();
  Vec3 spacing = Vec3::Ones();
  double slope = 1, intercept = 0;
};

// Reads one file's image and appends its voxels (as HU) to `values`.
Slice read_slice(const std::string& file, std::vector<float>& values) {
  gdcm::ImageReader reader;
  reader.SetFileName(file.c_str());
  if (!reader.Read()) throw InputError(file, "GDCM cannot read it as a DICOM image");
  const gdcm::Image& img = reader.GetImage();
  Slice s;
  const unsigned* d = img.GetDimensions();
  s.dims = {d[0], d[1], img.GetNumberOfDimensions() >= 3 ? d[2] : 1u};
  const double* o = img.GetOrigin();
  const double* c = img.GetDirectionCosines();
  const double* sp = img.GetSpacing();
  s.origin = Vec3(o[0], o[1], o[2]);
  s.row = Vec3(c[0], c[1], c[2]);
  s.column = Vec3(c[3], c[4], c[5]);
  s.spacing = Vec3(sp[0], sp[1], sp[2]);
  s.slope = img.GetSlope();
  s.intercept = img.GetIntercept();
  const gdcm::PixelFormat& pf = img.GetPixelFormat();
  if (pf.GetSamplesPerPixel() != 1) {
    throw InputError(file, "not a grey-scale image (" + std::to_string(pf.GetSamplesPerPixel()) +
                               " samples per pixel)");
  }
  std::vector<char> buffer(img.GetBufferLength());
  if (!img.GetBuffer(buffer.data())) {
    throw InputError(file, "GDCM cannot decode the pixel data (transfer syntax " +
                               std::string(img.GetTransferSyntax().GetString()) + ")");
  }
  const size_t n = size_t{s.dims[0]} * s.dims[1] * s.dims[2];
  const double slope = s.slope == 0 ? 1.0 : s.slope;
  const size_t first = values.size();
  values.resize(first + n);
  auto copy = [&](auto tag) {
    using T = decltype(tag);
    if (buffer.size() < n * sizeof(T)) throw InputError(file, "the pixel data is truncated");
    for (size_t v = 0; v < n; ++v) {
      T raw;
      std::memcpy(&raw, buffer.data() + v * sizeof(T), sizeof(T));
      values[first + v] = static_cast<float>(slope * static_cast<double>(raw) + s.intercept);
    }
  };
  switch (pf.GetScalarType()) {
    case gdcm::PixelFormat::UINT8:
      copy(std::uint8_t{});
      break;
    case gdcm::PixelFormat::INT8:
      copy(std::int8_t{});
      break;
    case gdcm::PixelFormat::UINT12:
    case gdcm::PixelFormat::UINT16:
      copy(std::uint16_t{});
      break;
    case gdcm::PixelFormat::INT12:
    case gdcm::PixelFormat::INT16:
      copy(std::int16_t{});
      break;
    case gdcm::PixelFormat::UINT32:
      copy(std::uint32_t{});
      break;
    case gdcm::PixelFormat::INT32:
      copy(std::int32_t{});
      break;
    case gdcm::PixelFormat::FLOAT32:
      copy(float{});
      break;
    case gdcm::PixelFormat::FLOAT64:
      copy(double{});
      break;
    default:
      throw InputError(file, std::string("unsupported pixel type ") + pf.GetScalarTypeAsString());
  }
  return s;
}

}  // namespace

RawImage read_dicom_series(const std::filesystem::path& folder) {
  const std::string where = folder.string();
  // GDCM prints its warnings and errors on stderr: the library never prints.
  gdcm::Trace::SetWarning(false);
  gdcm::Trace::SetError(false);
  gdcm::Trace::SetDebug(false);
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.is_regular_file()) files.push_back(entry.path().string());
  }
  if (files.empty()) throw InputError(where, "the folder holds no files (expected a DICOM series)");
  std::sort(files.begin(), files.end());
  double slice_spacing = 0;
  if (files.size() > 1) {
    gdcm::IPPSorter sorter;
    sorter.SetComputeZSpacing(true);
    sorter.SetZSpacingTolerance(1e-3);
    if (!sorter.Sort(files)) {
      throw InputError(where,
                       "the files are not one DICOM series with a common orientation and even "
                       "slice positions (GDCM's IPPSorter failed)");
    }
    files = sorter.GetFilenames();
    slice_spacing = sorter.GetZSpacing();
    if (!(slice_spacing > 0)) throw InputError(where, "the slices are not evenly spaced");
  }
  RawImage raw;
  raw.frame_of_file = Frame::lps;
  CtImage& image = raw.image;
  Slice first;
  for (size_t f = 0; f < files.size(); ++f) {
    const Slice s = read_slice(files[f], image.values);
    if (f == 0) {
      first = s;
    } else if (s.dims[0] != first.dims[0] || s.dims[1] != first.dims[1] || s.dims[2] != 1) {
      throw InputError(files[f], "its size differs from the series' first slice");
    }
  }
  const Index nk =
      files.size() > 1 ? static_cast<Index>(files.size()) : static_cast<Index>(first.dims[2]);
  image.dims = {static_cast<Index>(first.dims[0]), static_cast<Index>(first.dims[1]), nk};
  const double dz = files.size() > 1 ? slice_spacing : first.spacing[2];
  Mat3 steps;
  steps.col(0) = first.row * first.spacing[0];
  steps.col(1) = first.column * first.spacing[1];
  steps.col(2) = first.row.cross(first.column).normalized() * (dz > 0 ? dz : 1.0);
  set_axes_from_matrix(image, steps, where);
  image.origin = first.origin;
  if (static_cast<std::int64_t>(image.values.size()) != image.num_voxels()) {
    throw InputError(where, "the slices do not add up to the image's voxels");
  }
  return raw;
}

}  // namespace femesh::detail
