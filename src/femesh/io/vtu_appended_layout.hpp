// Where the arrays of a VTK XML unstructured grid with raw appended data lie.
//
// parse_vtu_appended_layout(header) reads the XML part of a .vtu file (its
// bytes up to and including the '_' that starts the appended data) and
// returns, for the one piece, its point and cell counts and, for the points,
// the three cell arrays and every point / cell data array, the element type,
// component count and offset into the appended data. It returns nullopt for
// any file it does not fully understand: another data set type, big-endian
// data, compression, several pieces, data that is not raw appended (ascii,
// base64, inline), comments, CDATA, malformed tags or numbers. The caller
// then reads the file with VTK, which reads every layout and reports what is
// wrong. Nothing here trusts the offsets: the reader checks each array
// against the file's size before reading it.
//
// This is the layout femesh writes (write_vtu.hpp) and VTK writes with
// SetDataModeToAppended + EncodeAppendedDataOff and no compressor: reading it
// without VTK's per-cell objects is what makes `femesh quality` fast.
// Cost: O(header size).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace femesh {

// VTK XML's numeric types.
enum class VtuScalar { int8, uint8, int16, uint16, int32, uint32, int64, uint64, float32, float64 };

size_t vtu_scalar_size(VtuScalar t);

struct VtuAppendedArray {
  std::string name;
  VtuScalar type = VtuScalar::float64;
  int num_components = 1;
  std::uint64_t offset = 0;  // of its block (a byte count, then the values) in the appended data
};

struct VtuAppendedLayout {
  bool header_uint64 = false;    // header_type="UInt64": each block's byte count is 8 bytes
  std::uint64_t data_start = 0;  // file position of the byte after '_'
  std::int64_t num_points = 0, num_cells = 0;
  VtuAppendedArray points, connectivity, offsets, types;
  std::vector<VtuAppendedArray> point_data, cell_data;  // in file order
};

std::optional<VtuAppendedLayout> parse_vtu_appended_layout(std::string_view header);

}  // namespace femesh
