// read_image for NRRD (.nrrd, .nhdr) and DICOM series (a folder): synthetic
// volumes written here (NRRD by hand, DICOM with GDCM, uncompressed and
// compressed), read back with their exact voxels and LPS geometry, compared
// with a MetaImage copy; bad inputs; the shared CT converted to NRRD.
#include <gdcmAttribute.h>
#include <gdcmImageChangeTransferSyntax.h>
#include <gdcmImageReader.h>
#include <gdcmImageWriter.h>
#include <gdcmReader.h>
#include <gdcmUIDGenerator.h>
#include <gdcmWriter.h>
#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "femesh/core/error.hpp"
#include "femesh/image/read_image.hpp"
#include "image_test_support.hpp"

namespace femesh {
namespace {

namespace fs = std::filesystem;
const fs::path kData = FEMESH_SHARED_DATA;

struct TempDir {
  fs::path path =
      fs::temp_directory_path() /
      ("femesh_nrrd_dicom_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
  static inline int counter = 0;
};

// ---------------------------------------------------------------- volumes

float test_value(Index i, Index j, Index k) { return float(3 * i + 17 * j + 101 * k - 1000); }

const Vec3 kSpacing(0.5, 0.75, 2.0);
const Vec3 kOrigin(10.25, -20.5, 30.75);

// i along +y, j along -z, k = i x j along -x: a permutation with flips, det +1
// (what a DICOM series can hold: k is row x column).
Mat3 rotated_direction() {
  Mat3 d;
  d.col(0) = Vec3(0, 1, 0);
  d.col(1) = Vec3(0, 0, -1);
  d.col(2) = Vec3(-1, 0, 0);
  return d;
}

// i along -y, j along +x, k along -z: det -1 (NRRD and MetaImage hold it).
Mat3 mirrored_direction() {
  Mat3 d;
  d << 0, 1, 0, -1, 0, 0, 0, 0, -1;
  return d;
}

CtImage test_volume(const Mat3& direction) {
  return test::make_image({7, 6, 5}, kSpacing, kOrigin, direction, test_value);
}

// The values, origin, spacing and direction of `im` are those of
// test_volume(direction); physical_to_index inverts index_to_physical.
void expect_test_volume(const CtImage& im, const Mat3& direction) {
  ASSERT_EQ(im.dims, (std::array<Index, 3>{7, 6, 5}));
  ASSERT_EQ(im.values.size(), size_t{7 * 6 * 5});
  EXPECT_EQ(im.at(0, 0, 0), -1000.0f);
  EXPECT_EQ(im.at(6, 0, 0), -982.0f);
  EXPECT_EQ(im.at(0, 5, 0), -915.0f);
  EXPECT_EQ(im.at(0, 0, 4), -596.0f);
  EXPECT_EQ(im.at(3, 2, 1), -856.0f);
  EXPECT_EQ(im.at(6, 5, 4), -493.0f);
  for (Index k = 0; k < 5; ++k)
    for (Index j = 0; j < 6; ++j)
      for (Index i = 0; i < 7; ++i) ASSERT_EQ(im.at(i, j, k), test_value(i, j, k)) << i << j << k;
  EXPECT_TRUE(im.origin.isApprox(kOrigin, 1e-9)) << im.origin.transpose();
  EXPECT_TRUE(im.spacing.isApprox(kSpacing, 1e-9)) << im.spacing.transpose();
  EXPECT_TRUE(im.direction.isApprox(direction, 1e-9)) << im.direction;
  // Voxel (1, 2, 3) by hand: origin + 0.5 i + 1.5 j + 6 k along the axes.
  const Vec3 p = kOrigin + 0.5 * direction.col(0) + 1.5 * direction.col(1) + 6.0 * direction.col(2);
  EXPECT_TRUE(im.index_to_physical(Vec3(1, 2, 3)).isApprox(p, 1e-9));
  for (const Vec3& ijk : {Vec3(0, 0, 0), Vec3(6, 5, 4), Vec3(1.25, 4.5, 2.75)}) {
    EXPECT_LT((im.physical_to_index(im.index_to_physical(ijk)) - ijk).norm(), 1e-9);
  }
}

void expect_same_image(const CtImage& a, const CtImage& b) {
  EXPECT_EQ(a.dims, b.dims);
  EXPECT_TRUE(a.origin.isApprox(b.origin, 1e-9))
      << a.origin.transpose() << " vs " << b.origin.transpose();
  EXPECT_TRUE(a.spacing.isApprox(b.spacing, 1e-9));
  EXPECT_TRUE(a.direction.isApprox(b.direction, 1e-9)) << a.direction << "\nvs\n" << b.direction;
  EXPECT_EQ(a.values, b.values);
}

// The reason of the InputError `f` throws, which must name `where`.
template <class F>
std::string input_error(F&& f, const fs::path& where) {
  try {
    f();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), where.string()) << e.what();
    return e.reason();
  }
  ADD_FAILURE() << "no InputError for " << where;
  return "";
}

#define EXPECT_CONTAINS(text, part) \
  EXPECT_NE(std::string(text).find(part), std::string::npos) << "'" << (text) << "'"

// ---------------------------------------------------------------- writers

std::string gzip(const std::string& bytes) {
  z_stream zs{};
  EXPECT_EQ(deflateInit2(&zs, Z_BEST_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY),
            Z_OK);
  std::string out(deflateBound(&zs, bytes.size()) + 32, '\0');
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  zs.avail_in = static_cast<uInt>(bytes.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data());
  zs.avail_out = static_cast<uInt>(out.size());
  EXPECT_EQ(deflate(&zs, Z_FINISH), Z_STREAM_END);
  out.resize(zs.total_out);
  deflateEnd(&zs);
  return out;
}

struct NrrdOptions {
  std::string type = "short";    // the NRRD type: short, ushort, int, uint, float, double, ...
  std::string encoding = "raw";  // raw, gzip, ascii
  std::string endian = "little";
  bool detached = false;  // .nhdr + a data file
  std::string space = "left-posterior-superior";
  int line_skip = 0;  // junk lines before the data (counted in the header)
  int byte_skip = 0;  // junk bytes before the data; -1: junk, then the data ends the file
  std::string eol = "\n";
  std::string extra;  // more header lines, each ending in eol
  std::string sizes;  // the sizes line, if not the image's
  std::string dimension = "3";
};

template <class T>
std::string voxel_bytes(const CtImage& im, bool big_endian) {
  std::string out;
  for (float v : im.values) {
    const T t = static_cast<T>(v);
    EXPECT_EQ(static_cast<float>(t), v) << "not representable in the NRRD type";
    char b[sizeof(T)];
    std::memcpy(b, &t, sizeof(T));
    if (big_endian == (std::endian::native == std::endian::little)) std::reverse(b, b + sizeof(T));
    out.append(b, sizeof(T));
  }
  return out;
}

std::string nrrd_voxels(const CtImage& im, const NrrdOptions& o) {
  if (o.encoding == "ascii") {
    std::ostringstream s;
    for (size_t v = 0; v < im.values.size(); ++v) s << im.values[v] << (v % 7 == 6 ? "\n" : " ");
    return s.str();
  }
  const bool big = o.endian == "big";
  if (o.type == "short") return voxel_bytes<std::int16_t>(im, big);
  if (o.type == "ushort") return voxel_bytes<std::uint16_t>(im, big);
  if (o.type == "int") return voxel_bytes<std::int32_t>(im, big);
  if (o.type == "uint") return voxel_bytes<std::uint32_t>(im, big);
  if (o.type == "signed char") return voxel_bytes<std::int8_t>(im, big);
  if (o.type == "uchar") return voxel_bytes<std::uint8_t>(im, big);
  if (o.type == "float") return voxel_bytes<float>(im, big);
  if (o.type == "double") return voxel_bytes<double>(im, big);
  ADD_FAILURE() << "no writer for type " << o.type;
  return "";
}

// Writes `im` as NRRD at `path` (.nrrd attached; with o.detached, the header
// at `path` names `path`.raw / .raw.gz beside it). Coordinates are written
// in o.space (LPS or RAS), the image being in LPS.
void write_nrrd(const fs::path& path, const CtImage& im, const NrrdOptions& o = {}) {
  const bool ras = o.space == "right-anterior-superior" || o.space == "RAS";
  const Mat3 to_file = ras ? frame_change(Frame::lps, Frame::ras) : Mat3::Identity();
  const Mat3 steps = to_file * im.index_to_physical_matrix();
  const Vec3 origin = to_file * im.origin;
  const std::string& e = o.eol;
  std::ostringstream h;
  h.precision(17);
  h << "NRRD0004" << e << "# written by femesh's tests" << e << "type: " << o.type << e
    << "dimension: " << o.dimension << e;
  if (!o.space.empty()) h << "space: " << o.space << e;
  if (o.sizes.empty()) {
    h << "sizes: " << im.dims[0] << " " << im.dims[1] << " " << im.dims[2] << e;
  } else {
    h << "sizes: " << o.sizes << e;
  }
  h << "space directions:";
  for (int axis = 0; axis < 3; ++axis)
    h << " (" << steps(0, axis) << "," << steps(1, axis) << "," << steps(2, axis) << ")";
  h << e << "kinds: domain domain domain" << e;
  if (!o.endian.empty()) h << "endian: " << o.endian << e;
  h << "encoding: " << o.encoding << e << "space origin: (" << origin[0] << "," << origin[1] << ","
    << origin[2] << ")" << e;
  if (o.line_skip) h << "line skip: " << o.line_skip << e;
  if (o.byte_skip) h << "byte skip: " << o.byte_skip << e;
  h << "Segmentation_Label:=bone" << e << o.extra;

  std::string data;
  for (int l = 0; l < o.line_skip; ++l) data += "junk line " + std::to_string(l) + "\n";
  std::string voxels = nrrd_voxels(im, o);
  const std::string junk =
      o.byte_skip ? std::string(o.byte_skip > 0 ? o.byte_skip : 13, '\x7f') : std::string();
  voxels = (o.byte_skip > 0 ? junk : "") + voxels;
  if (o.encoding == "gzip") voxels = gzip(voxels);
  data += (o.byte_skip < 0 ? junk : "") + voxels;

  std::ofstream out(path, std::ios::binary);
  if (o.detached) {
    const std::string name = path.stem().string() + (o.encoding == "gzip" ? ".raw.gz" : ".raw");
    out << h.str() << "data file: " << name << e;
    std::ofstream(path.parent_path() / name, std::ios::binary) << data;
  } else {
    out << h.str() << e << data;
  }
}

// One file per slice, written with GDCM as CT Image Storage (without the
// SOP class, gdcm::ImageWriter writes Secondary Capture, with no Image
// Position / Orientation at all): Image Position and Orientation (Patient),
// Pixel Spacing, Rescale Slope 0.5 / Intercept -24 (int16 stored values
// 2 HU + 48, negative here), in the transfer syntax `ts` (compressed through
// ImageChangeTransferSyntax). Slice k goes to "slice_<(3k + 2) mod nz>.dcm"
// (nz not a multiple of 3), so the names do not give the order.
struct DicomOptions {
  gdcm::TransferSyntax::TSType ts = gdcm::TransferSyntax::ExplicitVRLittleEndian;
  std::function<Vec3(Index)> position;  // of slice k; default: the image's
  std::string series_uid;               // default: one for the series
};

void write_dicom_series(const fs::path& folder, const CtImage& im, const DicomOptions& o = {}) {
  fs::create_directories(folder);
  ASSERT_TRUE(im.direction.col(2).isApprox(im.direction.col(0).cross(im.direction.col(1))))
      << "a DICOM series has k = row x column";
  gdcm::UIDGenerator uid;
  const std::string study = uid.Generate(), frame = uid.Generate();
  const std::string series = o.series_uid.empty() ? uid.Generate() : o.series_uid;
  const double slope = 0.5, intercept = -24;
  const Index nx = im.dims[0], ny = im.dims[1], nz = im.dims[2];
  for (Index k = 0; k < nz; ++k) {
    gdcm::SmartPointer<gdcm::Image> slice = new gdcm::Image;
    gdcm::Image& img = *slice;
    img.SetNumberOfDimensions(2);
    img.SetDimension(0, static_cast<unsigned>(nx));
    img.SetDimension(1, static_cast<unsigned>(ny));
    img.SetPixelFormat(gdcm::PixelFormat::INT16);
    img.SetPhotometricInterpretation(gdcm::PhotometricInterpretation::MONOCHROME2);
    img.SetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
    const Vec3 p = o.position ? o.position(k) : im.index_to_physical(Vec3(0, 0, double(k)));
    // SetOrigin(double[3]) keeps only NumberOfDimensions (2) values: z would be 0.
    for (unsigned c = 0; c < 3; ++c) img.SetOrigin(c, p[c]);
    const double dircos[6] = {im.direction(0, 0), im.direction(1, 0), im.direction(2, 0),
                              im.direction(0, 1), im.direction(1, 1), im.direction(2, 1)};
    img.SetDirectionCosines(dircos);
    img.SetSpacing(0, im.spacing[0]);
    img.SetSpacing(1, im.spacing[1]);
    img.SetSpacing(2, im.spacing[2]);
    img.SetSlope(slope);
    img.SetIntercept(intercept);
    std::vector<std::int16_t> stored(static_cast<size_t>(nx * ny));
    for (Index j = 0; j < ny; ++j)
      for (Index i = 0; i < nx; ++i) {
        const double s = (im.at(i, j, k) - intercept) / slope;
        ASSERT_EQ(s, std::round(s));
        stored[static_cast<size_t>(i + nx * j)] = static_cast<std::int16_t>(s);
      }
    gdcm::DataElement pixels(gdcm::Tag(0x7fe0, 0x0010));
    pixels.SetByteValue(reinterpret_cast<const char*>(stored.data()),
                        static_cast<uint32_t>(stored.size() * sizeof(std::int16_t)));
    img.SetDataElement(pixels);

    gdcm::ImageWriter writer;
    if (o.ts != gdcm::TransferSyntax::ExplicitVRLittleEndian) {
      gdcm::ImageChangeTransferSyntax change;
      change.SetTransferSyntax(o.ts);
      change.SetInput(img);
      ASSERT_TRUE(change.Change()) << "GDCM cannot compress to " << gdcm::TransferSyntax(o.ts);
      writer.SetImage(change.GetOutput());
    } else {
      writer.SetImage(img);
    }
    gdcm::DataSet& ds = writer.GetFile().GetDataSet();
    auto set = [&ds](auto attribute) { ds.Replace(attribute.GetAsDataElement()); };
    set(gdcm::Attribute<0x0008, 0x0016>{
        gdcm::MediaStorage::GetMSString(gdcm::MediaStorage::CTImageStorage)});
    set(gdcm::Attribute<0x0008, 0x0060>{"CT"});
    set(gdcm::Attribute<0x0020, 0x000d>{study.c_str()});
    set(gdcm::Attribute<0x0020, 0x000e>{series.c_str()});
    set(gdcm::Attribute<0x0020, 0x0052>{frame.c_str()});
    set(gdcm::Attribute<0x0020, 0x0013>{static_cast<int>(k + 1)});
    const Index name = (3 * k + 2) % nz;  // a permutation for nz = 5
    char file[32];
    std::snprintf(file, sizeof(file), "slice_%02d.dcm", static_cast<int>(name));
    writer.SetFileName((folder / file).c_str());
    ASSERT_TRUE(writer.Write()) << folder / file;
  }
}

// The transfer syntax UID a DICOM file was written with.
std::string transfer_syntax_of(const fs::path& file) {
  gdcm::ImageReader reader;
  reader.SetFileName(file.c_str());
  if (!reader.Read()) return "unreadable";
  return reader.GetFile().GetHeader().GetDataSetTransferSyntax().GetString();
}

// ---------------------------------------------------------------- NRRD

TEST(ReadNrrd, AttachedRawHeaderGivesTheExactVolume) {
  TempDir dir;
  const CtImage im = test_volume(mirrored_direction());
  write_nrrd(dir.path / "v.nrrd", im);
  const ImageReadResult r = read_image_with_report(dir.path / "v.nrrd");
  EXPECT_EQ(r.format, "nrrd");
  EXPECT_EQ(r.file_frame, Frame::lps);
  expect_test_volume(r.image, mirrored_direction());
}

TEST(ReadNrrd, GzipAndDetachedHeadersMatchTheMetaImageCopy) {
  TempDir dir;
  const CtImage im = test_volume(mirrored_direction());
  test::write_mha(dir.path / "v.mha", im);
  const CtImage mha = read_image(dir.path / "v.mha");
  expect_test_volume(mha, mirrored_direction());
  struct Case {
    const char* name;
    NrrdOptions options;
  };
  const Case cases[] = {
      {"gzip.nrrd", {.encoding = "gzip"}},
      {"raw.nhdr", {.detached = true}},
      {"gzip.nhdr", {.encoding = "gzip", .detached = true}},
      {"skips.nhdr", {.detached = true, .line_skip = 2, .byte_skip = 5}},
      {"gzip_skips.nhdr", {.encoding = "gzip", .detached = true, .line_skip = 1, .byte_skip = 6}},
      {"skips.nrrd", {.line_skip = 1, .byte_skip = 3}},
      {"end_of_file.nrrd", {.byte_skip = -1}},
      {"crlf.nrrd", {.eol = "\r\n"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    write_nrrd(dir.path / c.name, im, c.options);
    const CtImage nrrd = read_image(dir.path / c.name);
    expect_test_volume(nrrd, mirrored_direction());
    expect_same_image(nrrd, mha);
  }
}

TEST(ReadNrrd, EveryVoxelTypeEndianAndAscii) {
  TempDir dir;
  const CtImage im = test_volume(rotated_direction());
  // Types too small for the test values hold a smaller volume.
  const CtImage small =
      test::make_image({7, 6, 5}, kSpacing, kOrigin, rotated_direction(),
                       [](Index i, Index j, Index k) { return float(i + 2 * j + 5 * k) - 10.0f; });
  const CtImage small_unsigned =
      test::make_image({7, 6, 5}, kSpacing, kOrigin, rotated_direction(),
                       [](Index i, Index j, Index k) { return float(i + 2 * j + 50 * k); });
  struct Case {
    const char* name;
    const CtImage* image;
    NrrdOptions options;
  };
  const Case cases[] = {
      {"short_big.nrrd", &im, {.endian = "big"}},
      {"int.nrrd", &im, {.type = "int"}},
      {"int_big_gzip.nrrd", &im, {.type = "int", .encoding = "gzip", .endian = "big"}},
      {"float.nrrd", &im, {.type = "float"}},
      {"double_big.nrrd", &im, {.type = "double", .endian = "big"}},
      {"ascii.nrrd", &im, {.encoding = "ascii", .endian = ""}},
      {"ascii.nhdr", &im, {.type = "float", .encoding = "ascii", .detached = true}},
      {"char.nrrd", &small, {.type = "signed char", .endian = ""}},
      {"uchar_gzip.nrrd", &small_unsigned, {.type = "uchar", .encoding = "gzip", .endian = ""}},
      {"ushort.nrrd", &small_unsigned, {.type = "ushort"}},
      {"uint_big.nrrd", &small_unsigned, {.type = "uint", .endian = "big"}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    write_nrrd(dir.path / c.name, *c.image, c.options);
    expect_same_image(read_image(dir.path / c.name), *c.image);
  }
  // "int8" is a spelling of "signed char".
  write_nrrd(dir.path / "int8.nrrd", small, {.type = "signed char", .endian = ""});
  {
    std::ifstream in(dir.path / "int8.nrrd", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    const auto at = bytes.find("type: signed char");
    ASSERT_NE(at, std::string::npos);
    bytes.replace(at, 17, "type: int8");
    std::ofstream(dir.path / "int8.nrrd", std::ios::binary) << bytes;
  }
  expect_same_image(read_image(dir.path / "int8.nrrd"), small);
}

TEST(ReadNrrd, RasSpaceIsConvertedToLps) {
  TempDir dir;
  const CtImage im = test_volume(mirrored_direction());
  write_nrrd(dir.path / "ras.nrrd", im, {.space = "right-anterior-superior"});
  const ImageReadResult r = read_image_with_report(dir.path / "ras.nrrd");
  EXPECT_EQ(r.file_frame, Frame::ras);
  expect_test_volume(r.image, mirrored_direction());
}

TEST(ReadNrrd, SlicerStyleHeaderWithSpacesInTheVectors) {
  // As 3D Slicer writes it (vtkNrrdReader took "(0, 1, 0)" for a vector axis).
  TempDir dir;
  const CtImage im = test_volume(rotated_direction());
  const fs::path path = dir.path / "slicer.nrrd";
  {
    std::ofstream out(path, std::ios::binary);
    out << "NRRD0004\n# Complete NRRD file format specification at:\n"
           "# http://teem.sourceforge.net/nrrd/format.html\n"
           "type: short\ndimension: 3\nspace: left-posterior-superior\nsizes: 7 6 5\n"
           "space directions: (0, 0.5, 0) (0, 0, -0.75) (-2, 0, 0)\n"
           "kinds: domain domain domain\nendian: little\nencoding: gzip\n"
           "space origin: (10.25, -20.5, 30.75)\n\n"
        << gzip(voxel_bytes<std::int16_t>(im, false));
  }
  expect_same_image(read_image(path), im);
}

TEST(ReadNrrd, BadFilesGiveAClearError) {
  TempDir dir;
  const CtImage im = test_volume(mirrored_direction());
  auto reason = [&](const std::string& name, const NrrdOptions& o) {
    write_nrrd(dir.path / name, im, o);
    return input_error([&] { read_image(dir.path / name); }, dir.path / name);
  };
  auto cut = [](const fs::path& file, size_t bytes_off) {
    const auto size = fs::file_size(file);
    fs::resize_file(file, size - bytes_off);
  };
  // Truncated data: attached raw, detached raw, gzip.
  write_nrrd(dir.path / "cut.nrrd", im);
  cut(dir.path / "cut.nrrd", 21);
  std::string r = input_error([&] { read_image(dir.path / "cut.nrrd"); }, dir.path / "cut.nrrd");
  EXPECT_CONTAINS(r, "truncated (399 of 420 bytes)");
  write_nrrd(dir.path / "cut.nhdr", im, {.detached = true});
  cut(dir.path / "cut.raw", 100);
  r = input_error([&] { read_image(dir.path / "cut.nhdr"); }, dir.path / "cut.nhdr");
  EXPECT_CONTAINS(r, "the data file 'cut.raw' is truncated");
  write_nrrd(dir.path / "cut_gzip.nrrd", im, {.encoding = "gzip"});
  cut(dir.path / "cut_gzip.nrrd", 40);
  r = input_error([&] { read_image(dir.path / "cut_gzip.nrrd"); }, dir.path / "cut_gzip.nrrd");
  EXPECT_CONTAINS(r, "is truncated");
  // Corrupt gzip data: zlib's reason kept.
  write_nrrd(dir.path / "bad_gzip.nrrd", im, {.encoding = "gzip"});
  {
    std::fstream f(dir.path / "bad_gzip.nrrd", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(-60, std::ios::end);
    f.write("\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff\xff", 16);
  }
  r = input_error([&] { read_image(dir.path / "bad_gzip.nrrd"); }, dir.path / "bad_gzip.nrrd");
  EXPECT_CONTAINS(r, "the gzip data of the file is corrupt (zlib: ");
  // Wrong sizes: too many voxels for the data, too few numbers, zero.
  EXPECT_CONTAINS(reason("big.nrrd", {.sizes = "7 6 6"}), "truncated (420 of 504 bytes)");
  EXPECT_CONTAINS(reason("big_gzip.nrrd", {.encoding = "gzip", .sizes = "7 7 5"}),
                  "truncated (420 of 490 bytes decompressed)");
  EXPECT_CONTAINS(reason("two.nrrd", {.sizes = "7 6"}), "sizes: expected 3 numbers");
  EXPECT_CONTAINS(reason("zero.nrrd", {.sizes = "7 0 5"}), "sizes: '0' is not a whole number >= 1");
  // Not 3-D.
  EXPECT_CONTAINS(reason("4d.nrrd", {.sizes = "7 6 5 1", .dimension = "4"}),
                  "dimension: 4; a CT image has 3 dimensions");
  EXPECT_CONTAINS(reason("2d.nrrd", {.sizes = "7 30", .dimension = "2"}),
                  "dimension: 2; a CT image has 3 dimensions");
  // A vector axis, an unknown encoding, no endian, a missing data file.
  {
    write_nrrd(dir.path / "vector.nrrd", im);
    std::ifstream in(dir.path / "vector.nrrd", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    bytes.replace(bytes.find("kinds: domain"), 13, "kinds: vector");
    std::ofstream(dir.path / "vector.nrrd", std::ios::binary) << bytes;
    r = input_error([&] { read_image(dir.path / "vector.nrrd"); }, dir.path / "vector.nrrd");
    EXPECT_CONTAINS(r, "kinds: axis 0 is 'vector'");
  }
  EXPECT_CONTAINS(reason("bz.nrrd", {.encoding = "bzip2"}), "encoding: 'bzip2' is not supported");
  EXPECT_CONTAINS(reason("no_endian.nrrd", {.endian = ""}), "no endian");
  write_nrrd(dir.path / "lost.nhdr", im, {.detached = true});
  fs::remove(dir.path / "lost.raw");
  r = input_error([&] { read_image(dir.path / "lost.nhdr"); }, dir.path / "lost.nhdr");
  EXPECT_CONTAINS(r, "cannot open the data file 'lost.raw'");
  // Not NRRD at all.
  std::ofstream(dir.path / "text.nrrd") << "type: short\n";
  r = input_error([&] { read_image(dir.path / "text.nrrd"); }, dir.path / "text.nrrd");
  EXPECT_CONTAINS(r, "not a NRRD file");
}

// ---------------------------------------------------------------- DICOM

TEST(ReadDicomSeries, UncompressedSeriesGivesTheExactVolume) {
  TempDir dir;
  const CtImage im = test_volume(rotated_direction());
  write_dicom_series(dir.path / "ct", im);
  ASSERT_EQ(transfer_syntax_of(dir.path / "ct/slice_00.dcm"), "1.2.840.10008.1.2.1");
  const ImageReadResult r = read_image_with_report(dir.path / "ct");
  EXPECT_EQ(r.format, "dicom");
  EXPECT_EQ(r.file_frame, Frame::lps);
  expect_test_volume(r.image, rotated_direction());
}

TEST(ReadDicomSeries, CompressedSeriesAndNrrdMatchTheMetaImageCopy) {
  TempDir dir;
  const CtImage im = test_volume(rotated_direction());
  test::write_mha(dir.path / "v.mha", im);
  write_nrrd(dir.path / "v.nrrd", im, {.encoding = "gzip"});
  const CtImage mha = read_image(dir.path / "v.mha");
  expect_same_image(read_image(dir.path / "v.nrrd"), mha);
  write_dicom_series(dir.path / "raw", im);
  expect_same_image(read_image(dir.path / "raw"), mha);
  const std::pair<gdcm::TransferSyntax::TSType, const char*> compressed[] = {
      {gdcm::TransferSyntax::JPEGLosslessProcess14_1, "1.2.840.10008.1.2.4.70"},
      {gdcm::TransferSyntax::RLELossless, "1.2.840.10008.1.2.5"},
  };
  for (const auto& [ts, uid] : compressed) {
    SCOPED_TRACE(uid);
    const fs::path folder = dir.path / uid;
    write_dicom_series(folder, im, {.ts = ts});
    ASSERT_EQ(transfer_syntax_of(folder / "slice_03.dcm"), uid);
    const CtImage dcm = read_image(folder);
    expect_test_volume(dcm, rotated_direction());
    expect_same_image(dcm, mha);
  }
}

// Rows x Columns are allocated before the pixels are read: a slice declaring
// 65535 x 65535 in a few kilobytes is refused, not allocated (issue 20).
TEST(ReadDicomSeries, DeclaredSizesBeyondTheFileAreRefused) {
  TempDir dir;
  write_dicom_series(dir.path / "huge", test_volume(rotated_direction()));
  for (const auto& e : fs::directory_iterator(dir.path / "huge")) {
    std::string bytes;
    {
      std::ifstream in(e.path(), std::ios::binary);
      bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    int patched = 0;
    for (const char element : {'\x10', '\x11'}) {  // (0028,0010) Rows, (0028,0011) Columns
      for (const std::string tag :
           {std::string("\x28\x00", 2) + element + std::string("\x00US\x02\x00", 5),
            std::string("\x28\x00", 2) + element + std::string("\x00\x02\x00\x00\x00", 5)}) {
        const std::size_t at = bytes.find(tag);
        if (at == std::string::npos) continue;
        bytes[at + tag.size()] = '\xff';
        bytes[at + tag.size() + 1] = '\xff';
        ++patched;
        break;
      }
    }
    ASSERT_EQ(patched, 2) << e.path();
    std::ofstream(e.path(), std::ios::binary) << bytes;
  }
  try {
    read_image(dir.path / "huge");
    ADD_FAILURE() << "allocated 65535 x 65535 slices";
  } catch (const InputError& e) {
    EXPECT_EQ(fs::path(e.where()).parent_path(), dir.path / "huge") << e.what();  // the slice
    EXPECT_CONTAINS(e.reason(), "65535 x 65535");
  }
}

TEST(ReadDicomSeries, BadFoldersGiveAClearError) {
  TempDir dir;
  const CtImage im = test_volume(rotated_direction());
  // A non-DICOM file among the slices: named.
  write_dicom_series(dir.path / "notes", im);
  std::ofstream(dir.path / "notes/notes.txt") << "slice thickness 2 mm\n";
  std::string r =
      input_error([&] { read_image(dir.path / "notes"); }, dir.path / "notes/notes.txt");
  EXPECT_CONTAINS(r, "not a DICOM file");
  // Uneven spacing: the last slice 3 mm further than the grid.
  const Vec3 k_step = im.direction.col(2) * im.spacing[2];
  write_dicom_series(dir.path / "uneven", im, {.position = [&](Index k) {
                       return Vec3(im.origin + k_step * double(k) + (k == 4 ? 1.5 : 0.0) * k_step);
                     }});
  r = input_error([&] { read_image(dir.path / "uneven"); }, dir.path / "uneven");
  EXPECT_CONTAINS(r, "not evenly spaced (gaps from 2 mm");
  EXPECT_CONTAINS(r, "to 5 mm");
  // A missing slice.
  write_dicom_series(dir.path / "missing", im);
  fs::remove(dir.path / "missing/slice_00.dcm");  // slice k = 1 (3 * 1 + 2 = 0 mod 5)
  r = input_error([&] { read_image(dir.path / "missing"); }, dir.path / "missing");
  EXPECT_CONTAINS(r, "not evenly spaced");
  // Two slices at one position.
  write_dicom_series(dir.path / "twice", im, {.position = [&](Index k) {
                       return Vec3(im.origin + k_step * double(std::min<Index>(k, 3)));
                     }});
  r = input_error([&] { read_image(dir.path / "twice"); }, dir.path / "twice");
  EXPECT_CONTAINS(r, "two slices at one position");
  // Two series in one folder.
  write_dicom_series(dir.path / "two", im);
  write_dicom_series(dir.path / "two/b", im, {.series_uid = "1.2.3.4.5"});
  for (const auto& e : fs::directory_iterator(dir.path / "two/b"))
    fs::rename(e.path(), dir.path / "two" / ("b_" + e.path().filename().string()));
  fs::remove(dir.path / "two/b");
  r = input_error([&] { read_image(dir.path / "two"); }, dir.path / "two");
  EXPECT_CONTAINS(r, "more than one series");
  // A slice without Image Position (Patient).
  write_dicom_series(dir.path / "no_ipp", im);
  {
    const fs::path f = dir.path / "no_ipp/slice_02.dcm";
    gdcm::Reader reader;
    reader.SetFileName(f.c_str());
    ASSERT_TRUE(reader.Read());
    reader.GetFile().GetDataSet().Remove(gdcm::Tag(0x0020, 0x0032));
    gdcm::Writer writer;
    writer.SetFile(reader.GetFile());
    writer.SetFileName(f.c_str());
    ASSERT_TRUE(writer.Write());
    r = input_error([&] { read_image(dir.path / "no_ipp"); }, f);
    EXPECT_CONTAINS(r, "no Image Position (Patient)");
  }
  // A gantry tilt: slices shifted within their plane.
  write_dicom_series(
      dir.path / "tilt", im, {.position = [&](Index k) {
        return Vec3(im.origin + k_step * double(k) + im.direction.col(1) * (0.2 * double(k)));
      }});
  EXPECT_CONTAINS(
      input_error([&] { read_image(dir.path / "tilt"); }, dir.path / "tilt/slice_00.dcm"),
      "gantry tilt");
  // No files.
  fs::create_directories(dir.path / "empty");
  EXPECT_CONTAINS(input_error([&] { read_image(dir.path / "empty"); }, dir.path / "empty"),
                  "holds no files");
}

// ---------------------------------------------------------------- shared CT

TEST(ReadNrrdDicom, SharedCtAsNrrdAndJpegDicomReadsTheSame) {
  const fs::path mha_path = kData / "ct/example_ct_LPS.mha";
  if (!fs::exists(mha_path)) GTEST_SKIP() << "shared CT not found in " << kData;
  const CtImage mha = read_image(mha_path);
  TempDir dir;
  write_nrrd(dir.path / "ct.nrrd", mha, {.encoding = "gzip"});
  expect_same_image(read_image(dir.path / "ct.nrrd"), mha);
  write_nrrd(dir.path / "ct.nhdr", mha, {.detached = true});
  expect_same_image(read_image(dir.path / "ct.nhdr"), mha);
  write_dicom_series(dir.path / "dicom", mha,
                     {.ts = gdcm::TransferSyntax::JPEGLosslessProcess14_1});
  expect_same_image(read_image(dir.path / "dicom"), mha);
}

}  // namespace
}  // namespace femesh
