#include "femesh/surface/read_surface.hpp"

#include <vtkCellType.h>
#include <vtkCellTypes.h>
#include <vtkDataSet.h>
#include <vtkErrorCode.h>
#include <vtkGenericDataObjectReader.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>

#include "femesh/core/check_legacy_vtk.hpp"
#include "femesh/core/error.hpp"
#include "femesh/core/input_file.hpp"
#include "femesh/core/vtk_messages.hpp"
#include "femesh/surface/polygon_soup.hpp"
#include "femesh/surface/read_ply.hpp"

namespace femesh {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSupported = ".stl, .obj, .ply, .vtk, .vtp";

std::string lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string format_number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

// ---- STL -------------------------------------------------------------------

std::uint32_t little_endian_u32(const unsigned char* b) {
  return std::uint32_t{b[0]} | std::uint32_t{b[1]} << 8 | std::uint32_t{b[2]} << 16 |
         std::uint32_t{b[3]} << 24;
}

float little_endian_float(const unsigned char* b) {
  return std::bit_cast<float>(little_endian_u32(b));
}

PolygonSoup read_binary_stl(const std::string& where, const std::string& content,
                            std::uint32_t count) {
  PolygonSoup soup;
  soup.points.reserve(3 * std::size_t{count});
  soup.polygons.reserve(count);
  const auto* data = reinterpret_cast<const unsigned char*>(content.data());
  for (std::uint32_t t = 0; t < count; ++t) {
    const unsigned char* record = data + 84 + 50 * std::size_t{t} + 12;  // after the normal
    std::vector<Index> polygon;
    for (int k = 0; k < 3; ++k) {
      const unsigned char* v = record + 12 * k;
      polygon.push_back(static_cast<Index>(soup.points.size()));
      soup.points.emplace_back(little_endian_float(v), little_endian_float(v + 4),
                               little_endian_float(v + 8));
    }
    soup.polygons.push_back(std::move(polygon));
  }
  if (soup.points.size() > static_cast<std::size_t>(std::numeric_limits<Index>::max())) {
    throw InputError(where, "too many triangles");
  }
  return soup;
}

PolygonSoup soup_from_dataset(const std::string& where, vtkDataSet* data);

PolygonSoup read_ascii_stl(const std::string& where, const std::string& binary_mismatch) {
  VtkMessages messages;
  vtkNew<vtkSTLReader> reader;
  messages.watch(reader);
  reader->SetFileName(where.c_str());
  reader->MergingOff();  // clean_surface welds and counts
  reader->ScalarTagsOff();
  reader->Update();
  if (messages.has_errors() || reader->GetErrorCode() != vtkErrorCode::NoError) {
    std::string reason = messages.has_errors()
                             ? messages.error_summary()
                             : vtkErrorCode::GetStringFromErrorCode(reader->GetErrorCode());
    throw InputError(where, "starts with \"solid\" but does not parse as an ASCII STL (" + reason +
                                ")" + binary_mismatch);
  }
  return soup_from_dataset(where, reader->GetOutput());
}

// Binary if the size matches the header's count exactly, else ASCII if it
// starts with "solid" (binary files may start with "solid" too), else corrupt.
PolygonSoup read_stl(const std::string& where) {
  std::ifstream in(where, std::ios::binary);
  if (!in) throw InputError(where, "cannot be opened for reading");
  const std::string content{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const std::size_t size = content.size();

  std::string mismatch;
  if (size >= 84) {
    const std::uint32_t count =
        little_endian_u32(reinterpret_cast<const unsigned char*>(content.data()) + 80);
    const std::uint64_t expected = 84 + 50 * std::uint64_t{count};
    if (size == expected) return read_binary_stl(where, content, count);
    mismatch = "; as a binary STL its header announces " + std::to_string(count) +
               " triangles, which take " + std::to_string(expected) + " bytes, but the file has " +
               std::to_string(size);
  } else {
    mismatch = "; at " + std::to_string(size) +
               " bytes it is also too short for a binary STL (84 bytes at least)";
  }

  const std::size_t first = content.find_first_not_of(" \t\r\n");
  const bool solid = first != std::string::npos && lowercase(content.substr(first, 5)) == "solid";
  if (solid) {
    // vtkSTLReader takes a file with any byte that is not text for binary and
    // allocates the count at bytes 80..83 (found by fuzzing: "solid ..." with
    // a few NULs asked for 8e8 triangles): an ASCII STL must be all text.
    const auto not_text = std::find_if(content.begin(), content.end(), [](unsigned char c) {
      return !(c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v' ||
               (c >= 32 && c < 127));
    });
    if (not_text != content.end()) {
      throw InputError(where, "starts with \"solid\" but byte " +
                                  std::to_string(not_text - content.begin()) +
                                  " is not text, so it is no ASCII STL" + mismatch);
    }
    return read_ascii_stl(where, mismatch);
  }
  throw InputError(
      where, "truncated or corrupt binary STL (not ASCII: no \"solid\" at the start)" + mismatch);
}

// ---- VTK readers -----------------------------------------------------------

template <class Reader>
vtkSmartPointer<vtkDataSet> run_reader(const std::string& where, const char* format) {
  VtkMessages messages;
  vtkNew<Reader> reader;
  messages.watch(reader);
  if constexpr (requires { reader->CanReadFile(where.c_str()); }) {
    if (!reader->CanReadFile(where.c_str())) {
      throw InputError(where, std::string("is not a readable ") + format + " file");
    }
  }
  reader->SetFileName(where.c_str());
  reader->Update();
  if (messages.has_errors() || reader->GetErrorCode() != vtkErrorCode::NoError) {
    const std::string reason = messages.has_errors()
                                   ? messages.error_summary()
                                   : vtkErrorCode::GetStringFromErrorCode(reader->GetErrorCode());
    throw InputError(where, std::string("cannot be read as ") + format + ": " + reason);
  }
  vtkSmartPointer<vtkDataSet> data = vtkDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  if (!data) {
    throw InputError(where, std::string("holds no dataset that ") + format +
                                " readers understand (expected polydata or an unstructured grid)");
  }
  return data;
}

PolygonSoup soup_from_dataset(const std::string& where, vtkDataSet* data) {
  PolygonSoup soup;
  const vtkIdType num_points = data->GetNumberOfPoints();
  const vtkIdType num_cells = data->GetNumberOfCells();
  if (num_points > std::numeric_limits<Index>::max()) {
    throw InputError(where, "too many points (" + std::to_string(num_points) + ")");
  }
  soup.points.resize(static_cast<std::size_t>(num_points));
  for (vtkIdType i = 0; i < num_points; ++i) data->GetPoint(i, soup.points[i].data());

  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < num_cells; ++c) {
    const int type = data->GetCellType(c);
    data->GetCellPoints(c, ids);
    const vtkIdType n = ids->GetNumberOfIds();
    auto id = [&](vtkIdType k) { return static_cast<Index>(ids->GetId(k)); };
    switch (type) {
      case VTK_TRIANGLE:
      case VTK_QUAD:
      case VTK_POLYGON: {
        std::vector<Index> polygon(static_cast<std::size_t>(n));
        for (vtkIdType k = 0; k < n; ++k) polygon[k] = id(k);
        soup.polygons.push_back(std::move(polygon));
        break;
      }
      case VTK_PIXEL:  // corners in raster order
        soup.polygons.push_back({id(0), id(1), id(3), id(2)});
        break;
      case VTK_TRIANGLE_STRIP:
        for (vtkIdType k = 0; k + 2 < n; ++k) {
          if (k % 2 == 0) {
            soup.polygons.push_back({id(k), id(k + 1), id(k + 2)});
          } else {
            soup.polygons.push_back({id(k + 1), id(k), id(k + 2)});
          }
        }
        break;
      case VTK_EMPTY_CELL:
      case VTK_VERTEX:
      case VTK_POLY_VERTEX:
      case VTK_LINE:
      case VTK_POLY_LINE:
        break;  // not surface cells
      default:
        throw InputError(where, "cell " + std::to_string(c) + " is a " +
                                    vtkCellTypes::GetClassNameFromTypeId(type) +
                                    ", not a surface cell (triangle, quad or polygon)");
    }
  }
  return soup;
}

PolygonSoup read_soup(const fs::path& path, const std::string& extension) {
  const std::string where = path.string();
  if (extension == ".stl") return read_stl(where);
  vtkSmartPointer<vtkDataSet> data;
  if (extension == ".obj") {
    data = run_reader<vtkOBJReader>(where, "Wavefront OBJ");
  } else if (extension == ".ply") {
    return read_ply(where, read_input_file(path));
  } else if (extension == ".vtp") {
    data = run_reader<vtkXMLPolyDataReader>(where, "VTK XML polydata");
  } else if (extension == ".vtk") {
    check_legacy_vtk_file(where);  // every declared size against the bytes present
    data = run_reader<vtkGenericDataObjectReader>(where, "legacy VTK");
  } else {
    throw InputError(where, "unknown surface format \"" + path.extension().string() +
                                "\" (supported: " + kSupported + ")");
  }
  return soup_from_dataset(where, data);
}

// Coordinates so small (or large) that products of three edge lengths, as the
// quality measures take, under- or overflow double precision: at 1e-30 every
// scaled Jacobian came out -1 while the report said "invalid 0".
void check_extent(const std::string& where, const std::vector<Vec3>& points, double scale) {
  if (points.empty()) return;
  Vec3 lo = points.front();
  Vec3 hi = lo;
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double span = (hi - lo).norm();
  const double far = std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff());
  if (span < 1e-6 || span > 1e9 || far > 1e12) {
    throw InputError(where, "its points span " + format_number(span) + " (scale " +
                                format_number(scale) + "), reaching " + format_number(far) +
                                " from the origin: outside 1e-6 .. 1e9, which femesh meshes in "
                                "double precision; use --scale to bring it to millimetres");
  }
}

// OBJ counts vertices from 1 (VTK makes index 0 into -1): name the file's index.
void check_obj_indices(const std::string& where, const PolygonSoup& soup) {
  for (std::size_t f = 0; f < soup.polygons.size(); ++f) {
    for (const Index id : soup.polygons[f]) {
      if (id < 0 || static_cast<std::size_t>(id) >= soup.points.size()) {
        throw InputError(where, "face " + std::to_string(f + 1) + " refers to vertex " +
                                    std::to_string(std::int64_t{id} + 1) + ", not one of the " +
                                    std::to_string(soup.points.size()) +
                                    " vertices (OBJ counts them from 1)");
      }
    }
  }
}

}  // namespace

LoadedSurface read_surface(const fs::path& path, const ReadSurfaceOptions& options) {
  if (!(std::isfinite(options.scale) && options.scale > 0.0)) {
    throw InputError("--scale", "must be a finite number > 0, not " + format_number(options.scale));
  }
  const std::string where = path.string();
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!fs::exists(status)) throw InputError(where, "no such file");
  if (fs::is_directory(status)) throw InputError(where, "is a directory, not a surface file");
  check_input_file(path);  // a FIFO would block the read forever
  const std::string extension = lowercase(path.extension().string());
  if (extension.empty()) {
    throw InputError(
        where, std::string("has no extension to tell its format (supported: ") + kSupported + ")");
  }

  PolygonSoup soup = read_soup(path, extension);
  if (extension == ".obj") check_obj_indices(where, soup);
  for (std::size_t i = 0; i < soup.points.size(); ++i) {
    const Vec3& p = soup.points[i];
    if (!p.allFinite()) {
      throw InputError(where, "point " + std::to_string(i) + " has a non-finite coordinate (" +
                                  format_number(p.x()) + ", " + format_number(p.y()) + ", " +
                                  format_number(p.z()) + ")");
    }
  }
  if (soup.polygons.empty()) {
    throw InputError(where, "no triangles: the file holds " + std::to_string(soup.points.size()) +
                                " points and no surface cells");
  }
  if (options.scale != 1.0) {
    for (auto& p : soup.points) p *= options.scale;
  }
  check_extent(where, soup.points, options.scale);

  CleanedSurface cleaned;
  try {
    cleaned = clean_surface(soup.points, soup.polygons, options.clean);
  } catch (const InputError& e) {
    if (e.where() != "clean_surface") throw;
    throw InputError(where, e.reason());  // a cell refers to a missing point
  }
  if (cleaned.surface.triangles.empty()) {
    throw InputError(where, "no triangles left after cleaning: all " +
                                std::to_string(cleaned.report.num_dropped_triangles) +
                                " were degenerate or duplicates");
  }
  return {std::move(cleaned.surface), cleaned.report};
}

}  // namespace femesh
