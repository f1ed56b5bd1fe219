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
#include <vtk_zlib.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>

#include "femesh/core/error.hpp"
#include "femesh/core/vtk_messages.hpp"
#include "femesh/image/image_readers.hpp"

namespace femesh::detail {
namespace {

// The NIfTI-1 header's first fields, read here before VTK sees the file
// (found by fuzz_nii: a header of zero dimensions crashed vtkNIFTIImageReader
// with SIGBUS while it read the header): the header is whole, sizeof_hdr is
// 348 (either byte order) or 540 (NIfTI-2, left to VTK), dim[0] is 1..7 and
// each dimension in use is >= 1.
void check_header_fields(const std::filesystem::path& path) {
  const std::string where = path.string();
  unsigned char h[348] = {};
  gzFile f = gzopen(path.c_str(), "rb");
  if (f == nullptr) throw InputError(where, "cannot be opened for reading");
  const int n = gzread(f, h, sizeof h);
  gzclose(f);
  auto i32 = [&](int at, bool swap) {
    std::uint32_t u = 0;
    for (int b = 0; b < 4; ++b) u |= std::uint32_t{h[at + b]} << (8 * (swap ? 3 - b : b));
    return static_cast<std::int32_t>(u);
  };
  if (n >= 4 && (i32(0, false) == 540 || i32(0, true) == 540)) return;  // NIfTI-2
  if (n < static_cast<int>(sizeof h)) {
    throw InputError(where, "the NIfTI header is truncated (" + std::to_string(std::max(n, 0)) +
                                " of 348 bytes)");
  }
  const bool swap = i32(0, false) != 348;
  if (i32(0, swap) != 348) throw InputError(where, "not a NIfTI-1 file (sizeof_hdr is not 348)");
  auto i16 = [&](int at) {
    const unsigned lo = h[at + (swap ? 1 : 0)], hi = h[at + (swap ? 0 : 1)];
    return static_cast<std::int16_t>(lo | hi << 8);
  };
  const int dims = i16(40);
  if (dims < 1 || dims > 7)
    throw InputError(where, "dim[0] = " + std::to_string(dims) + ", not 1..7");
  for (int d = 1; d <= dims; ++d) {
    if (i16(40 + 2 * d) < 1) {
      throw InputError(where,
                       "dim[" + std::to_string(d) + "] = " + std::to_string(i16(40 + 2 * d)));
    }
  }
  // A single-file NIfTI-1 says so (else VTK reads it as Analyze 7.5, whose
  // unknown datatypes crashed it: fuzz_nii), with a datatype VTK knows.
  if (std::memcmp(h + 344, "n+1", 4) != 0) {
    throw InputError(where, "not a single-file NIfTI-1 (magic is not \"n+1\")");
  }
  const int datatype = i16(70);
  const int bitpix = i16(72);
  static const int kKnown[][2] = {{2, 8},   {4, 16},   {8, 32},   {16, 32},   {64, 64},
                                  {256, 8}, {512, 16}, {768, 32}, {1024, 64}, {1280, 64}};
  bool known = false;
  for (const auto& t : kKnown) known = known || (t[0] == datatype && t[1] == bitpix);
  if (!known) {
    throw InputError(where, "datatype " + std::to_string(datatype) + " with bitpix " +
                                std::to_string(bitpix) +
                                " is not a scalar type of a CT image (integers, float, double)");
  }
  for (int a = 1; a <= 3; ++a) {
    float pixdim = 0;
    unsigned char b[4];
    for (int k = 0; k < 4; ++k) b[k] = h[76 + 4 * a + (swap ? 3 - k : k)];
    std::memcpy(&pixdim, b, 4);
    if (!std::isfinite(pixdim) || pixdim == 0) {
      throw InputError(where, "pixdim[" + std::to_string(a) + "] = " + std::to_string(pixdim) +
                                  ": a voxel size must be a finite non-zero length");
    }
  }
}

// Refuses dimensions whose voxels the file cannot hold, before VTK allocates
// them: an uncompressed file must hold them after vox_offset; a gzip file can
// expand at most about 1032 times (deflate's limit).
void check_declared_size(const std::filesystem::path& path, vtkNIFTIImageHeader& header) {
  const std::string where = path.string();
  // The scalar types of CT images; VTK trusts any other code (found by
  // fuzz_nii: datatype -850 made it throw std::length_error from inside its
  // pipeline, which ends the process).
  static const std::array<std::pair<int, int>, 10> kTypes = {{{2, 8},
                                                              {4, 16},
                                                              {8, 32},
                                                              {16, 32},
                                                              {64, 64},
                                                              {256, 8},
                                                              {512, 16},
                                                              {768, 32},
                                                              {1024, 64},
                                                              {1280, 64}}};
  const auto type = std::find_if(kTypes.begin(), kTypes.end(),
                                 [&](const auto& t) { return t.first == header.GetDataType(); });
  if (type == kTypes.end()) {
    throw InputError(where, "datatype " + std::to_string(header.GetDataType()) +
                                " is not a scalar type of a CT image (integers, float, double)");
  }
  if (header.GetBitPix() != type->second) {
    throw InputError(where, "bitpix " + std::to_string(header.GetBitPix()) + " does not match " +
                                "datatype " + std::to_string(type->first) + " (" +
                                std::to_string(type->second) + " bits)");
  }
  if (header.GetDim(0) < 1 || header.GetDim(0) > 7) {
    throw InputError(where, "dim[0] = " + std::to_string(header.GetDim(0)) + ", not 1..7");
  }
  for (int d = 4; d <= header.GetDim(0); ++d) {
    if (header.GetDim(d) > 1) {
      throw InputError(
          where, "a " + std::to_string(header.GetDim(0)) + "-D image; a CT image has 3 dimensions");
    }
  }
  if (header.GetVoxOffset() < 0) {
    throw InputError(where, "vox_offset " + std::to_string(header.GetVoxOffset()) + " is negative");
  }
  long double voxels = 1;
  std::string dims;
  const int num_dims = std::clamp(static_cast<int>(header.GetDim(0)), 1, 7);
  for (int d = 1; d <= num_dims; ++d) {
    const auto n = header.GetDim(d);
    if (n < 1)
      throw InputError(where, "dimension " + std::to_string(d) + " is " + std::to_string(n));
    voxels *= static_cast<long double>(n);
    dims += (d > 1 ? "x" : "") + std::to_string(n);
  }
  if (voxels > static_cast<long double>(std::numeric_limits<std::int32_t>::max())) {
    throw InputError(where,
                     "declares " + dims + " voxels, more than 2^31 (a CT image has far fewer)");
  }
  const long double bytes = voxels * type->second / 8;
  std::error_code ec;
  const auto size = static_cast<long double>(std::filesystem::file_size(path, ec));
  if (ec) throw InputError(where, "cannot be read: " + ec.message());
  std::string name = path.filename().string();
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool gzip = name.size() > 3 && name.compare(name.size() - 3, 3, ".gz") == 0;
  const long double limit =
      gzip ? size * 1100 : size - static_cast<long double>(header.GetVoxOffset());
  if (bytes > limit) {
    throw InputError(
        where, "declares " + dims + " voxels of " + std::to_string(header.GetBitPix()) + " bits (" +
                   std::to_string(static_cast<long long>(bytes)) +
                   " bytes), more than the file's " + std::to_string(static_cast<long long>(size)) +
                   " bytes" + (gzip ? " can expand to" : " hold"));
  }
}

}  // namespace

RawImage read_nifti(const std::filesystem::path& path) {
  const std::string where = path.string();
  VtkMessages vtk_messages;
  vtkNew<vtkNIFTIImageReader> reader;
  vtk_messages.watch(reader);
  if (reader->CanReadFile(path.c_str()) == 0) throw InputError(where, "not a NIfTI file");
  check_header_fields(path);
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
