// NRRD images (.nrrd, .nhdr); see read_image.hpp.
//
// Read here, header and voxels (VTK 9.1's vtkNrrdReader takes any volume
// whose first size is 9 or less, or whose "space directions" vectors hold
// spaces, for vector data, and supports neither line nor byte skips).
// The header (up to the first blank line; key: value fields, "#" comments
// and key:=value pairs skipped):
//   NRRD000N              the first line
//   dimension             3 (else refused)
//   type                  signed/unsigned 8, 16, 32, 64-bit integers, float,
//                         double (every spelling of the NRRD spec)
//   sizes                 nx ny nz, i fastest
//   kinds                 if given, every axis domain / space (a vector or
//                         list axis is refused)
//   endian                little / big (required for multi-byte types,
//                         except in ascii)
//   encoding              raw, gzip (gz), ascii (text, txt); others refused
//   data file             detached data (relative to the header's folder);
//                         without it the data follows the header's blank
//                         line. Lists and file patterns are refused.
//   line skip, byte skip  lines, then bytes skipped before the data; for
//                         gzip the bytes are of the decompressed stream;
//                         byte skip -1 (raw only): the data ends the file
//   space                 "left-posterior-superior" / "LPS" (the default) or
//                         "right-anterior-superior" / "RAS"; others refused
//   space directions      three vectors "(x,y,z)": the physical step of one
//                         voxel along i, j, k (spacing times direction)
//   space origin          "(x,y,z)": the centre of voxel (0,0,0)
//   spacings              without space directions: the spacing alone
// Voxel data shorter than the header says is refused (data after it is
// ignored). Memory: the float image plus a 1 MiB buffer.
#include <vtk_zlib.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <optional>

#include "femesh/core/error.hpp"
#include "femesh/image/image_header_fields.hpp"
#include "femesh/image/image_readers.hpp"

namespace femesh::detail {
namespace {

enum class VoxelType { i8, u8, i16, u16, i32, u32, i64, u64, f32, f64 };

struct TypeInfo {
  VoxelType type;
  int bytes;
};

std::optional<TypeInfo> parse_type(const std::string& name) {
  struct Spellings {
    TypeInfo info;
    std::array<const char*, 7> names;  // nullptr-padded
  };
  static constexpr std::array<Spellings, 10> table = {{
      {{VoxelType::i8, 1}, {"signed char", "int8", "int8_t", "char"}},
      {{VoxelType::u8, 1}, {"uchar", "unsigned char", "uint8", "uint8_t"}},
      {{VoxelType::i16, 2},
       {"short", "short int", "signed short", "signed short int", "int16", "int16_t"}},
      {{VoxelType::u16, 2},
       {"ushort", "unsigned short", "unsigned short int", "uint16", "uint16_t"}},
      {{VoxelType::i32, 4}, {"int", "signed int", "int32", "int32_t"}},
      {{VoxelType::u32, 4}, {"uint", "unsigned int", "uint32", "uint32_t"}},
      {{VoxelType::i64, 8},
       {"longlong", "long long", "long long int", "signed long long", "signed long long int",
        "int64", "int64_t"}},
      {{VoxelType::u64, 8},
       {"ulonglong", "unsigned long long", "unsigned long long int", "uint64", "uint64_t"}},
      {{VoxelType::f32, 4}, {"float"}},
      {{VoxelType::f64, 8}, {"double"}},
  }};
  for (const Spellings& s : table) {
    for (const char* n : s.names) {
      if (n != nullptr && name == n) return s.info;
    }
  }
  return std::nullopt;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> out;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    size_t j = i;
    while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
    if (j > i) out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

// The first of `keys` (NRRD's alternative spellings) the header has.
std::optional<std::string> field(const HeaderFields& h, std::initializer_list<const char*> keys) {
  for (const char* key : keys) {
    if (auto v = h.get(key)) return v;
  }
  return std::nullopt;
}

// A whole number field ("line skip: 2"); `min` the smallest valid value.
long long whole_number(const std::string& text, const std::string& where, const std::string& key,
                       long long min) {
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || v < min) {
    throw InputError(where,
                     key + ": '" + text + "' is not a whole number >= " + std::to_string(min));
  }
  return v;
}

// The byte offset just past the header's blank line (an attached header's
// data starts there), or nullopt if the file has no blank line.
std::optional<std::uintmax_t> data_offset_after_header(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::uintmax_t offset = 0;
  while (std::getline(in, line)) {
    offset += line.size() + 1;
    if (line.find_first_not_of(" \t\r") == std::string::npos) return offset;
  }
  return std::nullopt;
}

// Bytes of the voxel data, raw or gzip-decompressed, read on demand.
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  // Reads up to `n` bytes into `dst`; fewer only at the end of the data.
  virtual size_t read(unsigned char* dst, size_t n) = 0;
};

class RawSource final : public ByteSource {
 public:
  explicit RawSource(std::ifstream& in) : in_(in) {}
  size_t read(unsigned char* dst, size_t n) override {
    in_.read(reinterpret_cast<char*>(dst), static_cast<std::streamsize>(n));
    return static_cast<size_t>(in_.gcount());
  }

 private:
  std::ifstream& in_;
};

// gzip (or zlib) streams, concatenated members included.
class GzipSource final : public ByteSource {
 public:
  GzipSource(std::ifstream& in, std::string where, std::string data_name)
      : in_(in), where_(std::move(where)), data_name_(std::move(data_name)), input_(1u << 16) {
    std::memset(&zs_, 0, sizeof(zs_));
    if (inflateInit2(&zs_, 15 + 32) != Z_OK) {  // 32: gzip or zlib header, detected
      throw InputError(where_, "zlib cannot start decompressing " + data_name_);
    }
  }
  ~GzipSource() override { inflateEnd(&zs_); }

  // Decompresses the rest of the gzip member, so that its CRC is checked
  // (garbled data of the right length is refused too).
  void finish() {
    std::array<unsigned char, 4096> scratch;
    while (!ended_) {
      if (zs_.avail_in == 0 && !refill()) {
        throw InputError(where_, "the gzip data of " + data_name_ +
                                     " is truncated (it ends before its gzip trailer)");
      }
      zs_.next_out = scratch.data();
      zs_.avail_out = static_cast<uInt>(scratch.size());
      const int rc = inflate(&zs_, Z_NO_FLUSH);
      if (rc == Z_STREAM_END) {
        ended_ = true;
      } else if (rc != Z_OK && !(rc == Z_BUF_ERROR && zs_.avail_in == 0)) {
        throw_corrupt(rc);
      }
    }
  }
  GzipSource(const GzipSource&) = delete;
  GzipSource& operator=(const GzipSource&) = delete;

  size_t read(unsigned char* dst, size_t n) override {
    zs_.next_out = dst;
    zs_.avail_out = static_cast<uInt>(n);
    while (zs_.avail_out > 0) {
      if (zs_.avail_in == 0 && !refill()) break;
      if (ended_) {  // another gzip member follows the last one
        if (inflateReset(&zs_) != Z_OK) break;
        ended_ = false;
      }
      const int rc = inflate(&zs_, Z_NO_FLUSH);
      if (rc == Z_STREAM_END) {
        ended_ = true;
      } else if (rc != Z_OK && !(rc == Z_BUF_ERROR && zs_.avail_in == 0)) {
        throw_corrupt(rc);
      }
    }
    return n - zs_.avail_out;
  }

 private:
  [[noreturn]] void throw_corrupt(int rc) const {
    throw InputError(where_, "the gzip data of " + data_name_ + " is corrupt (zlib: " +
                                 (zs_.msg ? zs_.msg : "error " + std::to_string(rc)) + ")");
  }
  bool refill() {
    in_.read(reinterpret_cast<char*>(input_.data()), static_cast<std::streamsize>(input_.size()));
    const auto got = static_cast<uInt>(in_.gcount());
    zs_.next_in = input_.data();
    zs_.avail_in = got;
    return got > 0;
  }

  std::ifstream& in_;
  std::string where_, data_name_;
  std::vector<unsigned char> input_;
  z_stream zs_;
  bool ended_ = false;
};

template <class T>
T load(const unsigned char* p, bool swap) {
  std::array<unsigned char, sizeof(T)> b;
  std::memcpy(b.data(), p, sizeof(T));
  if (swap) std::reverse(b.begin(), b.end());
  T v;
  std::memcpy(&v, b.data(), sizeof(T));
  return v;
}

void convert(const unsigned char* src, size_t count, VoxelType type, bool swap, float* dst) {
  auto run = [&](auto tag) {
    using T = decltype(tag);
    for (size_t v = 0; v < count; ++v)
      dst[v] = static_cast<float>(load<T>(src + v * sizeof(T), swap));
  };
  switch (type) {
    case VoxelType::i8:
      return run(std::int8_t{});
    case VoxelType::u8:
      return run(std::uint8_t{});
    case VoxelType::i16:
      return run(std::int16_t{});
    case VoxelType::u16:
      return run(std::uint16_t{});
    case VoxelType::i32:
      return run(std::int32_t{});
    case VoxelType::u32:
      return run(std::uint32_t{});
    case VoxelType::i64:
      return run(std::int64_t{});
    case VoxelType::u64:
      return run(std::uint64_t{});
    case VoxelType::f32:
      return run(float{});
    case VoxelType::f64:
      return run(double{});
  }
}

// unit_note follows the byte counts in a truncation error (" decompressed").
void read_binary(ByteSource& source, const TypeInfo& type, bool swap, long long byte_skip,
                 CtImage& image, const std::string& where, const std::string& data_name,
                 const char* unit_note) {
  std::vector<unsigned char> buffer(size_t{1} << 20);
  while (byte_skip > 0) {
    const size_t n = static_cast<size_t>(std::min<long long>(byte_skip, buffer.size()));
    if (source.read(buffer.data(), n) != n) {
      throw InputError(where, "the data of " + data_name + " ends inside its byte skip");
    }
    byte_skip -= static_cast<long long>(n);
  }
  const size_t total = image.values.size();
  const size_t per_chunk = buffer.size() / static_cast<size_t>(type.bytes);
  for (size_t done = 0; done < total;) {
    const size_t count = std::min(per_chunk, total - done);
    const size_t want = count * static_cast<size_t>(type.bytes);
    const size_t got = source.read(buffer.data(), want);
    if (got != want) {
      const auto have = static_cast<std::uintmax_t>(done * type.bytes + got);
      throw InputError(where, "the voxel data in " + data_name + " is truncated (" +
                                  std::to_string(have) + " of " +
                                  std::to_string(total * type.bytes) + " bytes" + unit_note + ")");
    }
    convert(buffer.data(), count, type.type, swap, image.values.data() + done);
    done += count;
  }
}

void read_ascii(std::ifstream& in, long long byte_skip, CtImage& image, const std::string& where,
                const std::string& data_name) {
  if (byte_skip > 0) in.ignore(byte_skip);
  const size_t total = image.values.size();
  std::string token;
  for (size_t v = 0; v < total; ++v) {
    token.clear();
    int c = 0;
    while ((c = in.get()) != EOF && (std::isspace(c) || c == ',')) {
    }
    while (c != EOF && !std::isspace(c) && c != ',') {
      token.push_back(static_cast<char>(c));
      c = in.get();
    }
    if (token.empty()) {
      throw InputError(where, "the ascii voxel data in " + data_name + " is truncated (" +
                                  std::to_string(v) + " of " + std::to_string(total) + " values)");
    }
    double value = 0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || ptr != token.data() + token.size()) {
      throw InputError(where, "cannot read '" + token + "' in " + data_name + " as a number");
    }
    image.values[v] = static_cast<float>(value);
  }
}

}  // namespace

RawImage read_nrrd(const std::filesystem::path& path) {
  const std::string where = path.string();
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(where, "cannot open the file");
    char magic[4] = {};
    in.read(magic, 4);
    if (in.gcount() != 4 || std::memcmp(magic, "NRRD", 4) != 0) {
      throw InputError(where, "not a NRRD file (it does not start with NRRD000N)");
    }
  }
  const HeaderFields h = read_header_fields(path, ':', "");
  const auto dimension = h.get("dimension");
  if (!dimension) throw InputError(where, "not a NRRD header (no dimension)");
  if (*dimension != "3") {
    throw InputError(where, "dimension: " + *dimension + "; a CT image has 3 dimensions");
  }
  RawImage raw;
  raw.frame_of_file = Frame::lps;
  if (auto space = h.get("space")) {
    if (*space == "left-posterior-superior" || *space == "LPS") {
      raw.frame_of_file = Frame::lps;
    } else if (*space == "right-anterior-superior" || *space == "RAS") {
      raw.frame_of_file = Frame::ras;
    } else {
      throw InputError(where, "space: '" + *space +
                                  "' (valid: left-posterior-superior, right-anterior-superior)");
    }
  }

  // Voxel grid and type.
  const auto sizes_text = h.get("sizes");
  if (!sizes_text) throw InputError(where, "no sizes in the NRRD header");
  const std::vector<std::string> sizes = words(*sizes_text);
  if (sizes.size() != 3) {
    throw InputError(
        where, "sizes: expected 3 numbers (dimension 3), found " + std::to_string(sizes.size()));
  }
  CtImage& image = raw.image;
  for (int a = 0; a < 3; ++a) {
    const long long n = whole_number(sizes[a], where, "sizes", 1);
    if (n > (1ll << 20)) throw InputError(where, "sizes: " + sizes[a] + " is too large");
    image.dims[a] = static_cast<Index>(n);
  }
  if (image.num_voxels() > (std::int64_t{1} << 36)) {
    throw InputError(where, "sizes: " + *sizes_text + " is too many voxels");
  }
  if (auto kinds = h.get("kinds")) {
    const std::vector<std::string> k = words(*kinds);
    if (k.size() != 3) {
      throw InputError(where, "kinds: expected 3 (dimension 3), found " + std::to_string(k.size()));
    }
    for (int a = 0; a < 3; ++a) {
      const std::string kind = lower(k[a]);
      if (kind != "domain" && kind != "space" && kind != "none" && kind != "???") {
        throw InputError(where, "kinds: axis " + std::to_string(a) + " is '" + k[a] +
                                    "'; a CT image has 3 spatial (domain) axes");
      }
    }
  }
  const auto type_text = h.get("type");
  if (!type_text) throw InputError(where, "no type in the NRRD header");
  const std::optional<TypeInfo> type = parse_type(lower(*type_text));
  if (!type) {
    throw InputError(where, "type: '" + *type_text +
                                "' (valid: int8, uint8, int16, uint16, int32, uint32, int64, "
                                "uint64, float, double)");
  }
  const std::string encoding = lower(h.get("encoding").value_or(""));
  enum class Encoding { raw, gzip, ascii } enc;
  if (encoding == "raw") {
    enc = Encoding::raw;
  } else if (encoding == "gzip" || encoding == "gz") {
    enc = Encoding::gzip;
  } else if (encoding == "ascii" || encoding == "text" || encoding == "txt") {
    enc = Encoding::ascii;
  } else if (encoding.empty()) {
    throw InputError(where, "no encoding in the NRRD header");
  } else {
    throw InputError(where,
                     "encoding: '" + encoding + "' is not supported (valid: raw, gzip, ascii)");
  }
  bool swap = false;
  if (auto endian = h.get("endian")) {
    const std::string e = lower(*endian);
    if (e != "little" && e != "big") {
      throw InputError(where, "endian: '" + *endian + "' (valid: little, big)");
    }
    const bool host_little = std::endian::native == std::endian::little;
    swap = (e == "little") != host_little;
  } else if (type->bytes > 1 && enc != Encoding::ascii) {
    throw InputError(where, "no endian in the NRRD header (needed for " + *type_text + " voxels)");
  }
  const long long line_skip =
      whole_number(field(h, {"line skip", "lineskip"}).value_or("0"), where, "line skip", 0);
  const long long byte_skip =
      whole_number(field(h, {"byte skip", "byteskip"}).value_or("0"), where, "byte skip", -1);
  if (byte_skip == -1 && enc != Encoding::raw) {
    throw InputError(where, "byte skip: -1 is valid only with raw encoding");
  }

  // Geometry.
  Mat3 steps = Mat3::Identity();
  if (auto dirs = field(h, {"space directions", "spacedirections"})) {
    if (dirs->find("none") != std::string::npos) {
      throw InputError(where,
                       "space directions: a non-spatial axis; a CT image has 3 spatial axes");
    }
    const std::vector<double> n = parse_header_numbers(*dirs, where, "space directions");
    if (n.size() != 9) throw InputError(where, "space directions: expected 3 vectors of 3");
    for (int axis = 0; axis < 3; ++axis)
      for (int r = 0; r < 3; ++r) steps(r, axis) = n[3 * axis + r];
  } else if (auto spacings = h.get("spacings")) {
    const std::vector<double> n = parse_header_numbers(*spacings, where, "spacings");
    if (n.size() != 3) throw InputError(where, "spacings: expected 3 numbers");
    steps = Vec3(n[0], n[1], n[2]).asDiagonal();
  }
  set_axes_from_matrix(image, steps, where);
  image.origin = Vec3::Zero();
  if (auto origin = field(h, {"space origin", "spaceorigin"})) {
    const std::vector<double> n = parse_header_numbers(*origin, where, "space origin");
    if (n.size() != 3) throw InputError(where, "space origin: expected 3 numbers");
    image.origin = Vec3(n[0], n[1], n[2]);
  }

  // Where the voxels are: a data file, or after the header's blank line.
  std::filesystem::path data_path = path;
  std::uintmax_t offset = 0;
  std::string data_name = "the file";
  if (auto data_file = field(h, {"data file", "datafile"})) {
    const std::vector<std::string> w = words(*data_file);
    if (w.empty()) throw InputError(where, "data file: empty");
    if (w[0] == "LIST" || (w.size() >= 4 && w[0].find('%') != std::string::npos)) {
      throw InputError(where, "data file: '" + *data_file +
                                  "'; a list or pattern of data files is not supported (one data "
                                  "file only)");
    }
    data_path = std::filesystem::path(*data_file);
    if (data_path.is_relative()) data_path = path.parent_path() / data_path;
    data_name = "the data file '" + *data_file + "'";
  } else {
    const auto after_header = data_offset_after_header(path);
    if (!after_header) {
      throw InputError(where, "no blank line ends the header and no data file is named");
    }
    offset = *after_header;
  }
  std::ifstream in(data_path, std::ios::binary);
  if (!in) throw InputError(where, "cannot open " + data_name);
  in.seekg(static_cast<std::streamoff>(offset));
  std::string skipped;
  for (long long l = 0; l < line_skip; ++l) {
    if (!std::getline(in, skipped)) {
      throw InputError(where, data_name + " ends inside its line skip");
    }
  }
  const std::uintmax_t needed = static_cast<std::uintmax_t>(image.num_voxels()) * type->bytes;
  long long skip = byte_skip;
  if (enc == Encoding::raw) {
    // The bytes there are, before allocating the image: a wrong "sizes" is
    // refused as truncated data, not as an out-of-memory.
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(data_path, ec);
    const auto here = static_cast<std::uintmax_t>(in.tellg());
    const std::uintmax_t skipped_bytes = byte_skip > 0 ? static_cast<std::uintmax_t>(byte_skip) : 0;
    const std::uintmax_t available =
        ec || size < here + skipped_bytes ? 0 : size - here - skipped_bytes;
    if (available < needed) {
      throw InputError(where, "the voxel data in " + data_name + " is truncated (" +
                                  std::to_string(available) + " of " + std::to_string(needed) +
                                  " bytes)");
    }
    if (byte_skip == -1)
      skip = static_cast<long long>(size - needed - here);  // the data ends the file
  } else {
    // gzip expands at most about 1032 times (deflate's limit); ASCII takes
    // two bytes a value at least ("0 "): a "sizes" the file cannot back is
    // refused before its voxels are allocated.
    std::error_code ec;
    const auto size = static_cast<long double>(std::filesystem::file_size(data_path, ec));
    const long double most = enc == Encoding::gzip ? size * 1100 : size / 2 + 1;
    const long double declared = enc == Encoding::gzip
                                     ? static_cast<long double>(needed)
                                     : static_cast<long double>(image.num_voxels());
    if (ec || declared > most) {
      throw InputError(where, "sizes: " + std::to_string(image.num_voxels()) +
                                  " voxels, more than " + data_name + " (" +
                                  std::to_string(static_cast<long long>(size)) + " bytes, " +
                                  encoding + ") can hold");
    }
  }
  image.values.assign(static_cast<size_t>(image.num_voxels()), 0.0f);
  switch (enc) {
    case Encoding::raw: {
      RawSource source(in);
      read_binary(source, *type, swap, skip, image, where, data_name, "");
      break;
    }
    case Encoding::gzip: {
      GzipSource source(in, where, data_name);
      read_binary(source, *type, swap, byte_skip, image, where, data_name, " decompressed");
      source.finish();
      break;
    }
    case Encoding::ascii:
      read_ascii(in, byte_skip, image, where, data_name);
      break;
  }
  for (float v : image.values) {
    if (!std::isfinite(v)) throw InputError(where, "a voxel value is not a finite number");
  }
  return raw;
}

}  // namespace femesh::detail
