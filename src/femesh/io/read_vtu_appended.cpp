// Raw-appended .vtu files read into HexMesh directly; see read_vtu_appended.hpp.
#include "femesh/io/read_vtu_appended.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <tbb/parallel_for.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "femesh/core/error.hpp"
#include "femesh/core/huge_pages.hpp"
#include "femesh/io/vtk_hex_cells.hpp"
#include "femesh/io/vtu_appended_layout.hpp"

namespace femesh {
namespace {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be 3 packed doubles");
static_assert(sizeof(Hex) == 8 * sizeof(Index), "Hex must be 8 packed indices");

// The XML part of every file femesh writes is a few kB; a larger one (many
// arrays) is still far below this. A file whose appended data starts later
// goes to VTK.
constexpr size_t kMaxHeaderBytes = size_t{1} << 20;
constexpr size_t kChunkBytes = size_t{1} << 20;  // conversions go through a buffer this big

class InputFile {
 public:
  explicit InputFile(const std::filesystem::path& path) : where_(path.string()) {
    fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0) throw InputError(where_, std::string("cannot open: ") + std::strerror(errno));
    struct stat st {};
    if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
      ::close(fd_);
      throw InputError(where_, "not a regular file");
    }
    size_ = static_cast<std::uint64_t>(st.st_size);
  }
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  ~InputFile() { ::close(fd_); }

  std::uint64_t size() const { return size_; }
  const std::string& where() const { return where_; }

  // Exactly n bytes at pos; the caller has checked that they lie in the file,
  // so a short read means it shrank meanwhile.
  void read(void* into, size_t n, std::uint64_t pos) const {
    auto* out = static_cast<char*>(into);
    while (n > 0) {
      const ssize_t got = ::pread(fd_, out, n, static_cast<off_t>(pos));
      if (got < 0 && errno == EINTR) continue;
      if (got < 0) throw InputError(where_, std::string("cannot read: ") + std::strerror(errno));
      if (got == 0) throw InputError(where_, "the file ended before its declared data");
      out += got;
      n -= static_cast<size_t>(got);
      pos += static_cast<std::uint64_t>(got);
    }
  }

 private:
  std::string where_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

bool is_integer(VtuScalar t) { return t != VtuScalar::float32 && t != VtuScalar::float64; }

// The file position of the values of array a, which must hold num_tuples
// tuples: its block's byte count says exactly that many bytes and they lie
// inside the file. nullopt otherwise.
std::optional<std::uint64_t> values_at(const InputFile& f, const VtuAppendedLayout& layout,
                                       const VtuAppendedArray& a, std::uint64_t num_tuples) {
  const std::uint64_t size = f.size();
  if (a.offset == UINT64_MAX || layout.data_start > size || a.offset > size - layout.data_start) {
    return std::nullopt;
  }
  const std::uint64_t pos = layout.data_start + a.offset;
  const std::uint64_t header = layout.header_uint64 ? 8 : 4;
  if (size - pos < header) return std::nullopt;
  std::uint64_t num_bytes = 0;
  if (layout.header_uint64) {
    f.read(&num_bytes, 8, pos);
  } else {
    std::uint32_t n = 0;
    f.read(&n, 4, pos);
    num_bytes = n;
  }
  // num_tuples <= the file's size (checked by callers' counts below 2^31 or a
  // file offset), so the product cannot overflow.
  const std::uint64_t expected =
      num_tuples * static_cast<std::uint64_t>(a.num_components) * vtu_scalar_size(a.type);
  if (num_tuples > size || num_bytes != expected || size - pos - header < num_bytes) {
    return std::nullopt;
  }
  return pos + header;
}

// Calls sink(i, value) for the count values of type t at pos, in order,
// reading through a buffer.
template <class Sink>
void for_each_value(const InputFile& f, std::uint64_t pos, VtuScalar t, std::uint64_t count,
                    Sink&& sink) {
  const size_t value_size = vtu_scalar_size(t);
  std::vector<unsigned char> buffer(std::min<std::uint64_t>(count * value_size, kChunkBytes));
  const std::uint64_t per_chunk = buffer.size() / value_size;
  for (std::uint64_t first = 0; first < count; first += per_chunk) {
    const std::uint64_t n = std::min(per_chunk, count - first);
    f.read(buffer.data(), n * value_size, pos + first * value_size);
    auto convert = [&]<class T>(T) {
      for (std::uint64_t i = 0; i < n; ++i) {
        T v;
        std::memcpy(&v, buffer.data() + i * sizeof(T), sizeof(T));
        sink(first + i, v);
      }
    };
    switch (t) {
      case VtuScalar::int8:
        convert(std::int8_t{});
        break;
      case VtuScalar::uint8:
        convert(std::uint8_t{});
        break;
      case VtuScalar::int16:
        convert(std::int16_t{});
        break;
      case VtuScalar::uint16:
        convert(std::uint16_t{});
        break;
      case VtuScalar::int32:
        convert(std::int32_t{});
        break;
      case VtuScalar::uint32:
        convert(std::uint32_t{});
        break;
      case VtuScalar::int64:
        convert(std::int64_t{});
        break;
      case VtuScalar::uint64:
        convert(std::uint64_t{});
        break;
      case VtuScalar::float32:
        convert(float{});
        break;
      case VtuScalar::float64:
        convert(double{});
        break;
    }
  }
}

// A point index from the file as VTK would hold it (vtkIdType is 64 bits; an
// unsigned value beyond that range is out of range anyway).
template <class T>
std::int64_t as_id(T v) {
  if constexpr (std::is_floating_point_v<T>) {
    return -1;  // not reached: connectivity is of an integer type
  } else if constexpr (std::is_unsigned_v<T> && sizeof(T) == 8) {
    return v > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())
               ? -1
               : static_cast<std::int64_t>(v);
  } else {
    return static_cast<std::int64_t>(v);
  }
}

[[noreturn]] void throw_point_outside(const std::string& where, std::int64_t cell, std::int64_t p,
                                      std::int64_t num_points) {
  throw InputError(where, "cell " + std::to_string(cell) + " refers to point " + std::to_string(p) +
                              " outside the " + std::to_string(num_points) + " points");
}

const VtuAppendedArray* find_array(const std::vector<VtuAppendedArray>& arrays,
                                   std::string_view name) {
  for (const VtuAppendedArray& a : arrays)
    if (a.name == name) return &a;  // the first, as vtkFieldData::GetArray(name)
  return nullptr;
}

// Component 0..num_components-1 of each tuple as double, tuple-major.
std::optional<std::vector<double>> read_as_doubles(const InputFile& f,
                                                   const VtuAppendedLayout& layout,
                                                   const VtuAppendedArray& a,
                                                   std::uint64_t num_tuples) {
  const auto pos = values_at(f, layout, a, num_tuples);
  if (!pos) return std::nullopt;
  std::vector<double> v(num_tuples * static_cast<std::uint64_t>(a.num_components));
  for_each_value(f, *pos, a.type, v.size(),
                 [&](std::uint64_t i, auto x) { v[i] = static_cast<double>(x); });
  return v;
}

}  // namespace

std::optional<HexMeshReadResult> read_vtu_appended(const std::filesystem::path& path) {
  const InputFile f(path);
  std::string header(std::min<std::uint64_t>(f.size(), kMaxHeaderBytes), '\0');
  f.read(header.data(), header.size(), 0);
  const std::optional<VtuAppendedLayout> parsed = parse_vtu_appended_layout(header);
  if (!parsed) return std::nullopt;
  const VtuAppendedLayout& layout = *parsed;
  const std::string& where = f.where();
  const std::int64_t num_points = layout.num_points, num_cells = layout.num_cells;
  if (num_points >= std::numeric_limits<Index>::max() ||
      num_cells >= std::numeric_limits<Index>::max()) {
    return std::nullopt;
  }
  const VtuAppendedArray& conn = layout.connectivity;
  const VtuAppendedArray& offs = layout.offsets;
  const VtuAppendedArray& types_array = layout.types;
  if (is_integer(layout.points.type) || !is_integer(conn.type) || !is_integer(offs.type) ||
      types_array.type != VtuScalar::uint8 || conn.num_components != 1 ||
      offs.num_components != 1 || types_array.num_components != 1) {
    return std::nullopt;
  }
  // Every array is located before anything large is allocated.
  const auto points_at =
      values_at(f, layout, layout.points, static_cast<std::uint64_t>(num_points));
  const auto types_at = values_at(f, layout, types_array, static_cast<std::uint64_t>(num_cells));
  const auto offsets_at = values_at(f, layout, offs, static_cast<std::uint64_t>(num_cells));
  if (!points_at || !types_at || !offsets_at) return std::nullopt;

  std::vector<std::uint8_t> types(static_cast<size_t>(num_cells));
  f.read(types.data(), types.size(), *types_at);
  std::vector<std::int64_t> offsets;
  resize_with_huge_pages(offsets, static_cast<size_t>(num_cells));
  bool increasing = true;
  for_each_value(f, *offsets_at, offs.type, offsets.size(), [&](std::uint64_t i, auto v) {
    const std::int64_t o = as_id(v);
    offsets[i] = o;
    increasing = increasing && o >= (i == 0 ? 0 : offsets[i - 1]);
  });
  if (!increasing) return std::nullopt;
  const auto num_ids = static_cast<std::uint64_t>(offsets.back());
  const auto connectivity_at = values_at(f, layout, conn, num_ids);
  if (!connectivity_at) return std::nullopt;

  HexMeshReadResult r;
  HexMesh& mesh = r.mesh;
  resize_with_huge_pages(mesh.nodes, static_cast<size_t>(num_points));
  if (layout.points.type == VtuScalar::float64) {
    // In chunks on every core: the kernel's copy from the page cache is most
    // of the read.
    auto* into = reinterpret_cast<char*>(mesh.nodes.data());
    const std::uint64_t num_bytes = mesh.nodes.size() * sizeof(Vec3);
    tbb::parallel_for(
        std::uint64_t{0}, (num_bytes + kChunkBytes - 1) / kChunkBytes, [&](std::uint64_t chunk) {
          const std::uint64_t first = chunk * kChunkBytes;
          f.read(into + first, std::min<std::uint64_t>(kChunkBytes, num_bytes - first),
                 *points_at + first);
        });
  } else {
    double* xyz = mesh.nodes.front().data();
    for_each_value(f, *points_at, layout.points.type, 3 * mesh.nodes.size(),
                   [&](std::uint64_t i, auto v) { xyz[i] = static_cast<double>(v); });
  }
  for (size_t i = 0; i < mesh.nodes.size(); ++i) {
    if (!mesh.nodes[i].allFinite()) {
      throw InputError(where, "point " + std::to_string(i) + " has a non-finite coordinate");
    }
  }

  // Cells. The usual file, only hexahedra of 8 nodes, is read straight into
  // the hexes; any other into ids first, then cell by cell like VTK's path.
  bool all_hexes =
      std::all_of(types.begin(), types.end(), [](std::uint8_t t) { return t == VTK_HEXAHEDRON; });
  for (size_t c = 0; all_hexes && c < offsets.size(); ++c) {
    all_hexes = offsets[c] == 8 * static_cast<std::int64_t>(c + 1);
  }
  std::vector<std::int64_t> hex_cell;  // the file's cell of each hex, when not all are
  if (all_hexes) {
    resize_with_huge_pages(mesh.hexes, static_cast<size_t>(num_cells));
    Index* ids = mesh.hexes.front().data();
    // Chunks read and converted on every core; an id outside the points is
    // reported for the first cell that has one, as a serial read would.
    const size_t id_size = vtu_scalar_size(conn.type);
    const std::uint64_t per_chunk = kChunkBytes / id_size;
    std::atomic<std::uint64_t> first_outside{UINT64_MAX};
    tbb::parallel_for(
        std::uint64_t{0}, (num_ids + per_chunk - 1) / per_chunk, [&](std::uint64_t chunk) {
          const std::uint64_t first = chunk * per_chunk;
          const std::uint64_t n = std::min(per_chunk, num_ids - first);
          std::uint64_t outside = UINT64_MAX;
          for_each_value(f, *connectivity_at + first * id_size, conn.type, n,
                         [&](std::uint64_t i, auto v) {
                           const std::int64_t p = as_id(v);
                           if (p < 0 || p >= num_points) {
                             outside = std::min(outside, first + i);
                           }
                           ids[first + i] = static_cast<Index>(p);
                         });
          for (std::uint64_t seen = first_outside.load();
               outside < seen && !first_outside.compare_exchange_weak(seen, outside);) {
          }
        });
    if (const std::uint64_t i = first_outside.load(); i != UINT64_MAX) {
      std::int64_t p = 0;
      for_each_value(f, *connectivity_at + i * id_size, conn.type, 1,
                     [&](std::uint64_t, auto v) { p = as_id(v); });
      throw_point_outside(where, static_cast<std::int64_t>(i / 8), p, num_points);
    }
  } else {
    std::vector<std::int64_t> ids(num_ids);
    for_each_value(f, *connectivity_at, conn.type, num_ids,
                   [&](std::uint64_t i, auto v) { ids[i] = as_id(v); });
    mesh.hexes.reserve(static_cast<size_t>(num_cells));
    hex_cell.reserve(static_cast<size_t>(num_cells));
    for (std::int64_t c = 0; c < num_cells; ++c) {
      const std::int64_t begin = c == 0 ? 0 : offsets[static_cast<size_t>(c - 1)];
      const std::int64_t npts = offsets[static_cast<size_t>(c)] - begin;
      const int* order = vtk_hex_corner_order(types[static_cast<size_t>(c)]);
      if (order == nullptr || npts < 8) {
        ++r.num_skipped_cells;
        continue;
      }
      Hex h;
      for (size_t k = 0; k < 8; ++k) {
        const std::int64_t p = ids[static_cast<size_t>(begin + order[k])];
        if (p < 0 || p >= num_points) throw_point_outside(where, c, p, num_points);
        h[k] = static_cast<Index>(p);
      }
      mesh.hexes.push_back(h);
      hex_cell.push_back(c);
    }
  }
  auto file_cell = [&](size_t h) {
    return hex_cell.empty() ? h : static_cast<size_t>(hex_cell[h]);
  };

  // The arrays femesh writes, restored as read_vtk_hex_mesh restores them.
  if (const VtuAppendedArray* a = find_array(layout.point_data, "on_surface")) {
    const auto v = read_as_doubles(f, layout, *a, static_cast<std::uint64_t>(num_points));
    if (!v) return std::nullopt;
    mesh.node_on_surface.resize(static_cast<size_t>(num_points));
    for (size_t i = 0; i < mesh.node_on_surface.size(); ++i) {
      mesh.node_on_surface[i] = (*v)[i * static_cast<size_t>(a->num_components)] != 0.0 ? 1 : 0;
    }
  }
  if (const VtuAppendedArray* a = find_array(layout.cell_data, "block_id")) {
    const auto v = read_as_doubles(f, layout, *a, static_cast<std::uint64_t>(num_cells));
    if (!v) return std::nullopt;
    mesh.hex_block.resize(mesh.hexes.size());
    for (size_t h = 0; h < mesh.hexes.size(); ++h) {
      mesh.hex_block[h] = static_cast<Index>(
          std::llround((*v)[file_cell(h) * static_cast<size_t>(a->num_components)]));
    }
  }
  if (const VtuAppendedArray* a = find_array(layout.cell_data, "block_ijk")) {
    const auto v = read_as_doubles(f, layout, *a, static_cast<std::uint64_t>(num_cells));
    if (!v) return std::nullopt;
    if (a->num_components == 3) {
      mesh.hex_ijk.resize(mesh.hexes.size());
      for (size_t h = 0; h < mesh.hexes.size(); ++h) {
        for (size_t k = 0; k < 3; ++k) {
          mesh.hex_ijk[h][k] = static_cast<Index>(std::llround((*v)[3 * file_cell(h) + k]));
        }
      }
    }
  }
  return r;
}

}  // namespace femesh
