// DICOM series (a folder) through GDCM; see read_image.hpp.
//
// Every regular file of the folder is a slice, except hidden files (".*")
// and DICOMDIR; a file GDCM cannot read as a DICOM image is refused, naming
// it. A series of several files is read in two passes: first each file's
// header (up to the pixel data), then the pixel data, slice by slice, in
// the sorted order. Sorting is femesh's own (gdcm::IPPSorter wants every
// Image Orientation exactly equal, silently skips the files it cannot read
// or that have no Image Position, and ignores in-plane offsets):
//   - every file needs Image Position (Patient) and Image Orientation
//     (Patient), one frame, the Rows x Columns, Pixel Spacing, orientation
//     (to 1e-4) and Series Instance UID of the first file;
//   - slices are sorted by their position along the normal row x column;
//     two at one position, or slices offset within their plane (a gantry
//     tilt: a sheared grid), are refused;
//   - the gaps between neighbours must agree to 1% of their mean, which is
//     the slice spacing (a missing slice or uneven spacing is refused, with
//     the smallest and largest gap and the files around them).
// One file alone (e.g. a multi-frame image) is read as GDCM gives it.
// Geometry, in LPS (DICOM's patient frame):
//   i axis  the row direction (first triple of Image Orientation), step Pixel Spacing[1]
//   j axis  the column direction (second triple), step Pixel Spacing[0]
//   k axis  row x column, step the slice spacing
//   origin  Image Position (Patient) of the first sorted slice
// GDCM decodes the pixel data of any transfer syntax it supports (JPEG,
// JPEG-LS, JPEG 2000, RLE, deflate); each slice's Rescale Slope / Intercept
// give HU. Memory: the float image plus one slice.
#include <gdcmDataSet.h>
#include <gdcmImage.h>
#include <gdcmImageHelper.h>
#include <gdcmImageReader.h>
#include <gdcmReader.h>
#include <gdcmTrace.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <numeric>
#include <set>

#include "femesh/core/error.hpp"
#include "femesh/image/check_dicom_file.hpp"
#include "femesh/image/image_readers.hpp"

namespace femesh::detail {
namespace {

// What the first pass needs of one file.
struct SliceHeader {
  std::string file;
  unsigned columns = 0, rows = 0, frames = 1;
  bool has_position = false, has_orientation = false;
  Vec3 position = Vec3::Zero(), row = Vec3::UnitX(), column = Vec3::UnitY();
  Vec3 spacing = Vec3::Ones();  // along a row (x), along a column (y), z
  std::string series_uid;
};

std::string string_value(const gdcm::DataSet& ds, const gdcm::Tag& tag) {
  if (!ds.FindDataElement(tag)) return "";
  const gdcm::DataElement& de = ds.GetDataElement(tag);
  const gdcm::ByteValue* bv = de.GetByteValue();
  if (bv == nullptr) return "";
  std::string s(bv->GetPointer(), bv->GetLength());
  while (!s.empty() && (s.back() == '\0' || s.back() == ' ')) s.pop_back();
  return s;
}

bool has_value(const gdcm::DataSet& ds, const gdcm::Tag& tag) {
  return ds.FindDataElement(tag) && !ds.GetDataElement(tag).IsEmpty();
}

SliceHeader read_slice_header(const std::string& file) {
  check_dicom_file(file);
  gdcm::Reader reader;
  reader.SetFileName(file.c_str());
  const std::set<gdcm::Tag> no_skip;
  if (!reader.ReadUpToTag(gdcm::Tag(0x7fe0, 0x0010), no_skip)) {
    throw InputError(file, "not a DICOM file (GDCM cannot read it)");
  }
  const gdcm::File& f = reader.GetFile();
  const gdcm::DataSet& ds = f.GetDataSet();
  if (!has_value(ds, gdcm::Tag(0x0028, 0x0010)) || !has_value(ds, gdcm::Tag(0x0028, 0x0011))) {
    throw InputError(file, "not a DICOM image (no Rows / Columns)");
  }
  // GDCM assert()s on pixel formats outside DICOM's (found by fuzz_dicom:
  // SamplesPerPixel, 8 bits allocated of which 2 stored), ending the
  // process: a CT slice is one sample of 8, 16 or 32 bits, checked here first.
  auto us_value = [&](std::uint16_t element) -> long {
    const gdcm::Tag tag(0x0028, element);
    if (!ds.FindDataElement(tag)) return -1;
    const gdcm::ByteValue* bv = ds.GetDataElement(tag).GetByteValue();
    if (bv == nullptr || bv->GetLength() < 2) return -2;
    const auto* b = reinterpret_cast<const unsigned char*>(bv->GetPointer());
    return long{b[0]} | long{b[1]} << 8;
  };
  const long samples = us_value(0x0002), allocated = us_value(0x0100);
  const long stored = us_value(0x0101), high = us_value(0x0102), sign = us_value(0x0103);
  if ((samples != -1 && samples != 1) || (allocated != 8 && allocated != 16 && allocated != 32) ||
      (stored != -1 && (stored < 1 || stored > allocated)) ||
      // GDCM's RAW codec assert()s that 8 bits allocated are 8 stored (fuzz_dicom).
      (allocated == 8 && stored != -1 && stored != 8) ||
      (high != -1 && (high < 0 || high >= allocated)) || (sign != -1 && sign != 0 && sign != 1)) {
    throw InputError(file, "not a CT slice's pixel format (samples per pixel " +
                               std::to_string(samples) + ", bits allocated " +
                               std::to_string(allocated) + ", stored " + std::to_string(stored) +
                               ", high bit " + std::to_string(high) + ", representation " +
                               std::to_string(sign) + ")");
  }
  SliceHeader h;
  h.file = file;
  const std::vector<unsigned> dims = gdcm::ImageHelper::GetDimensionsValue(f);
  h.columns = dims.size() > 0 ? dims[0] : 0;
  h.rows = dims.size() > 1 ? dims[1] : 0;
  h.frames = dims.size() > 2 ? dims[2] : 1;
  // Rows x Columns x frames are allocated before the pixels are read: refuse
  // more than 2^31 voxels, or more than even a compressed file could hold
  // (1100 voxels a byte, beyond what JPEG or RLE reach on CT).
  const long double voxels = static_cast<long double>(h.columns) * h.rows * h.frames;
  std::error_code size_error;
  const auto bytes = static_cast<long double>(std::filesystem::file_size(file, size_error));
  if (voxels > 2147483647.0L || (!size_error && voxels > 1100 * bytes)) {
    throw InputError(file, "declares " + std::to_string(h.columns) + " x " +
                               std::to_string(h.rows) + " x " + std::to_string(h.frames) +
                               " voxels, more than a file of " +
                               std::to_string(static_cast<long long>(bytes)) + " bytes can hold");
  }
  h.has_position = has_value(ds, gdcm::Tag(0x0020, 0x0032));
  h.has_orientation = has_value(ds, gdcm::Tag(0x0020, 0x0037));
  const std::vector<double> o = gdcm::ImageHelper::GetOriginValue(f);
  const std::vector<double> c = gdcm::ImageHelper::GetDirectionCosinesValue(f);
  const std::vector<double> s = gdcm::ImageHelper::GetSpacingValue(f);
  if (o.size() >= 3) h.position = Vec3(o[0], o[1], o[2]);
  if (c.size() >= 6) {
    h.row = Vec3(c[0], c[1], c[2]);
    h.column = Vec3(c[3], c[4], c[5]);
  }
  if (s.size() >= 3) h.spacing = Vec3(s[0], s[1], s[2]);
  h.series_uid = string_value(ds, gdcm::Tag(0x0020, 0x000e));
  return h;
}

struct Slice {
  std::array<unsigned, 3> dims{};
  Vec3 origin = Vec3::Zero(), row = Vec3::UnitX(), column = Vec3::UnitY();
  Vec3 spacing = Vec3::Ones();
};

// Reads one file's image and writes its voxels (as HU) to values[first...].
Slice read_slice(const std::string& file, std::vector<float>& values, size_t first) {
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
  const gdcm::PixelFormat& pf = img.GetPixelFormat();
  if (pf.GetSamplesPerPixel() != 1) {
    throw InputError(file, "not a grey-scale image (" + std::to_string(pf.GetSamplesPerPixel()) +
                               " samples per pixel)");
  }
  const size_t n = size_t{s.dims[0]} * s.dims[1] * s.dims[2];
  if (first + n > values.size()) {
    throw InputError(file, "its size differs from the series' first slice");
  }
  std::vector<char> buffer(img.GetBufferLength());
  if (!img.GetBuffer(buffer.data())) {
    throw InputError(file, "GDCM cannot decode the pixel data (transfer syntax " +
                               std::string(img.GetTransferSyntax().GetString()) + ")");
  }
  const double slope = img.GetSlope() == 0 ? 1.0 : img.GetSlope();
  const double intercept = img.GetIntercept();
  auto copy = [&](auto tag) {
    using T = decltype(tag);
    if (buffer.size() < n * sizeof(T)) throw InputError(file, "the pixel data is truncated");
    for (size_t v = 0; v < n; ++v) {
      T raw;
      std::memcpy(&raw, buffer.data() + v * sizeof(T), sizeof(T));
      const double hu = slope * static_cast<double>(raw) + intercept;
      if (!std::isfinite(hu)) throw InputError(file, "a voxel value is not a finite number");
      values[first + v] = static_cast<float>(hu);
    }
  };
  // The buffer holds BitsAllocated per voxel (GetScalarType goes by BitsStored).
  const bool is_signed = pf.GetPixelRepresentation() == 1;
  if (pf.GetScalarType() == gdcm::PixelFormat::FLOAT32) {
    copy(float{});
  } else if (pf.GetScalarType() == gdcm::PixelFormat::FLOAT64) {
    copy(double{});
  } else {
    switch (pf.GetBitsAllocated()) {
      case 8:
        is_signed ? copy(std::int8_t{}) : copy(std::uint8_t{});
        break;
      case 12:  // GDCM unpacks 12-bit data to 16 bits
      case 16:
        is_signed ? copy(std::int16_t{}) : copy(std::uint16_t{});
        break;
      case 32:
        is_signed ? copy(std::int32_t{}) : copy(std::uint32_t{});
        break;
      default:
        throw InputError(file, "unsupported pixel type (" + std::to_string(pf.GetBitsAllocated()) +
                                   " bits allocated)");
    }
  }
  return s;
}

std::string mm(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4g", v);
  return buf;
}

std::string name_of(const std::string& file) {
  return std::filesystem::path(file).filename().string();
}

// Sorts a series of single-frame files along the slice normal; returns the
// files in order and the slice spacing. Throws InputError (the folder, or
// the file at fault) for anything that is not one regular grid.
std::pair<std::vector<std::string>, double> sort_series(const std::string& where,
                                                        const std::vector<SliceHeader>& slices) {
  const SliceHeader& ref = slices.front();
  for (const SliceHeader& s : slices) {
    if (s.frames != 1) {
      throw InputError(s.file, "a multi-frame file (" + std::to_string(s.frames) +
                                   " frames) among several files; put it alone in a folder");
    }
    if (!s.has_position) {
      throw InputError(s.file,
                       "no Image Position (Patient) (0020,0032): the slice cannot be "
                       "placed in the series");
    }
    if (!s.has_orientation) {
      throw InputError(s.file,
                       "no Image Orientation (Patient) (0020,0037): the slice cannot be "
                       "placed in the series");
    }
    if (!s.series_uid.empty() && !ref.series_uid.empty() && s.series_uid != ref.series_uid) {
      throw InputError(where, "more than one series (Series Instance UID " + ref.series_uid +
                                  " in " + name_of(ref.file) + ", " + s.series_uid + " in " +
                                  name_of(s.file) + "); put one series in a folder");
    }
    if (s.columns != ref.columns || s.rows != ref.rows) {
      throw InputError(s.file, "its size (" + std::to_string(s.columns) + " x " +
                                   std::to_string(s.rows) + ") differs from " + name_of(ref.file) +
                                   "'s (" + std::to_string(ref.columns) + " x " +
                                   std::to_string(ref.rows) + ")");
    }
    if ((s.row - ref.row).cwiseAbs().maxCoeff() > 1e-4 ||
        (s.column - ref.column).cwiseAbs().maxCoeff() > 1e-4) {
      throw InputError(s.file,
                       "its Image Orientation (Patient) differs from " + name_of(ref.file) + "'s");
    }
    if ((s.spacing.head<2>() - ref.spacing.head<2>()).cwiseAbs().maxCoeff() >
        1e-4 * ref.spacing.head<2>().maxCoeff()) {
      throw InputError(s.file, "its Pixel Spacing differs from " + name_of(ref.file) + "'s");
    }
  }
  const Vec3 row = ref.row.normalized(), column = ref.column.normalized();
  const Vec3 normal = row.cross(column).normalized();
  std::vector<size_t> order(slices.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::vector<double> d(slices.size());
  for (size_t f = 0; f < slices.size(); ++f) d[f] = normal.dot(slices[f].position);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return d[a] < d[b]; });
  const size_t n = slices.size();
  const double extent = d[order.back()] - d[order.front()];
  const double mean = extent / static_cast<double>(n - 1);
  const double pixel = std::min(ref.spacing[0], ref.spacing[1]);
  size_t smallest = 0, largest = 0;  // the gaps after order[smallest], order[largest]
  for (size_t k = 0; k + 1 < n; ++k) {
    const double gap = d[order[k + 1]] - d[order[k]];
    if (!(gap > 1e-3 * std::max(pixel, mean))) {
      throw InputError(where, "two slices at one position (" + name_of(slices[order[k]].file) +
                                  " and " + name_of(slices[order[k + 1]].file) +
                                  "): duplicates or more than one series");
    }
    if (gap < d[order[smallest + 1]] - d[order[smallest]]) smallest = k;
    if (gap > d[order[largest + 1]] - d[order[largest]]) largest = k;
  }
  const double min_gap = d[order[smallest + 1]] - d[order[smallest]];
  const double max_gap = d[order[largest + 1]] - d[order[largest]];
  if (max_gap - mean > 0.01 * mean || mean - min_gap > 0.01 * mean) {
    throw InputError(
        where, "the slices are not evenly spaced (gaps from " + mm(min_gap) + " mm, after " +
                   name_of(slices[order[smallest]].file) + ", to " + mm(max_gap) + " mm, after " +
                   name_of(slices[order[largest]].file) +
                   "): a missing slice or uneven spacing; femesh needs a regular grid");
  }
  const Vec3 first = slices[order.front()].position;
  for (size_t k = 1; k < n; ++k) {
    const SliceHeader& s = slices[order[k]];
    const Vec3 offset = s.position - first;
    if ((offset - normal * normal.dot(offset)).norm() > 0.01 * pixel) {
      throw InputError(s.file,
                       "the slice is offset within its plane from " +
                           name_of(slices[order.front()].file) +
                           " (a gantry tilt: a sheared grid), which femesh does not support; "
                           "resample the series first");
    }
  }
  std::vector<std::string> files;
  files.reserve(n);
  for (size_t f : order) files.push_back(slices[f].file);
  return {files, mean};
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
    const std::string name = entry.path().filename().string();
    if (name.empty() || name[0] == '.' || name == "DICOMDIR") continue;
    if (entry.is_regular_file()) files.push_back(entry.path().string());
  }
  if (files.empty()) throw InputError(where, "the folder holds no files (expected a DICOM series)");
  std::sort(files.begin(), files.end());
  RawImage raw;
  raw.frame_of_file = Frame::lps;
  CtImage& image = raw.image;
  if (files.size() == 1) {
    // One file: as GDCM gives it (a single slice, or a multi-frame image).
    const SliceHeader h = read_slice_header(files[0]);
    image.values.resize(size_t{h.columns} * h.rows * h.frames);
    const Slice s = read_slice(files[0], image.values, 0);
    if (size_t{s.dims[0]} * s.dims[1] * s.dims[2] != image.values.size()) {
      throw InputError(files[0], "its pixel data does not match its Rows x Columns x frames");
    }
    image.dims = {static_cast<Index>(s.dims[0]), static_cast<Index>(s.dims[1]),
                  static_cast<Index>(s.dims[2])};
    Mat3 steps;
    steps.col(0) = s.row * s.spacing[0];
    steps.col(1) = s.column * s.spacing[1];
    steps.col(2) = s.row.cross(s.column).normalized() * (s.spacing[2] > 0 ? s.spacing[2] : 1.0);
    set_axes_from_matrix(image, steps, where);
    image.origin = s.origin;
    return raw;
  }
  std::vector<SliceHeader> headers;
  headers.reserve(files.size());
  for (const std::string& f : files) headers.push_back(read_slice_header(f));
  const auto series = sort_series(where, headers);
  const std::vector<std::string>& sorted = series.first;
  const double dz = series.second;
  const SliceHeader& first = *std::find_if(
      headers.begin(), headers.end(), [&](const SliceHeader& h) { return h.file == sorted[0]; });
  image.dims = {static_cast<Index>(first.columns), static_cast<Index>(first.rows),
                static_cast<Index>(sorted.size())};
  image.values.resize(static_cast<size_t>(image.num_voxels()));
  const size_t per_slice = size_t{first.columns} * first.rows;
  for (size_t k = 0; k < sorted.size(); ++k) {
    const Slice s = read_slice(sorted[k], image.values, k * per_slice);
    if (s.dims[0] != first.columns || s.dims[1] != first.rows || s.dims[2] != 1) {
      throw InputError(sorted[k], "its pixel data does not match its Rows x Columns");
    }
  }
  const Vec3 row = first.row.normalized(), column = first.column.normalized();
  Mat3 steps;
  steps.col(0) = row * first.spacing[0];
  steps.col(1) = column * first.spacing[1];
  steps.col(2) = row.cross(column).normalized() * dz;
  set_axes_from_matrix(image, steps, where);
  image.origin = first.position;
  return raw;
}

}  // namespace femesh::detail
