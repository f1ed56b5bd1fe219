// MetaImage images (.mha, .mhd); see read_image.hpp.
//
// vtkMetaImageReader reads the voxels (any compression, a separate data file
// for .mhd) in file order, i fastest. VTK 9.1 keeps the origin and spacing
// but drops the direction, so the geometry is read from the header here:
//   Offset (or Origin, Position)         the centre of voxel (0,0,0)
//   ElementSpacing                       along i, j, k
//   TransformMatrix (Rotation, Orientation)  9 numbers, row r = the physical
//                                        direction of index axis r (ITK's
//                                        MetaImageIO: SetDirection(r, row r))
// AnatomicalOrientation describes the axes' directions, not the frame: ITK
// writes physical coordinates in LPS whatever it says.
#include <vtkImageData.h>
#include <vtkMetaImageReader.h>
#include <vtkNew.h>

#include <fstream>
#include <map>

#include "femesh/core/error.hpp"
#include "femesh/core/vtk_messages.hpp"
#include "femesh/image/image_header_fields.hpp"
#include "femesh/image/image_readers.hpp"

namespace femesh::detail {
namespace {

std::vector<double> numbers_of(const HeaderFields& h, std::initializer_list<const char*> keys,
                               size_t count, const std::string& where) {
  for (const char* key : keys) {
    if (auto v = h.get(key)) {
      std::vector<double> n = parse_header_numbers(*v, where, key);
      if (n.size() != count) {
        throw InputError(where, std::string(key) + ": expected " + std::to_string(count) +
                                    " numbers, found " + std::to_string(n.size()));
      }
      return n;
    }
  }
  return {};
}

// MetaIO reports a short data block on std::cerr and carries on: check the
// bytes available first (LOCAL data: the rest of the file after the header;
// else the named data file), against CompressedDataSize or the raw size.
void check_data_size(const std::filesystem::path& path, const HeaderFields& h) {
  const std::string where = path.string();
  const auto data_file = h.get("elementdatafile");
  if (!data_file) throw InputError(where, "no ElementDataFile in the MetaImage header");
  std::uintmax_t available = 0;
  std::error_code ec;
  if (*data_file == "LOCAL") {
    std::ifstream in(path, std::ios::binary);
    std::string line;
    std::uintmax_t header = 0;
    while (std::getline(in, line)) {
      header += line.size() + 1;
      if (line.rfind("ElementDataFile", 0) == 0) break;
    }
    available = std::filesystem::file_size(path, ec) - header;
  } else if (data_file->find('%') == std::string::npos && data_file->rfind("LIST", 0) != 0) {
    const std::filesystem::path data = path.parent_path() / *data_file;
    available = std::filesystem::file_size(data, ec);
    if (ec) throw InputError(data.string(), "the MetaImage data file cannot be read");
  } else {
    return;  // a file list or pattern: VTK checks each
  }
  const auto compressed = h.get("compresseddata");
  std::uintmax_t needed = 0;
  if (compressed && (*compressed == "True" || *compressed == "true")) {
    if (auto size = h.get("compresseddatasize")) needed = std::stoull(*size);
  } else {
    static const std::map<std::string, int> bytes = {
        {"MET_CHAR", 1}, {"MET_UCHAR", 1}, {"MET_SHORT", 2},     {"MET_USHORT", 2},
        {"MET_INT", 4},  {"MET_UINT", 4},  {"MET_FLOAT", 4},     {"MET_DOUBLE", 8},
        {"MET_LONG", 4}, {"MET_ULONG", 4}, {"MET_LONG_LONG", 8}, {"MET_ULONG_LONG", 8}};
    const auto type = h.get("elementtype");
    const auto it = type ? bytes.find(*type) : bytes.end();
    const std::vector<double> size = numbers_of(h, {"dimsize"}, 3, where);
    if (it != bytes.end()) {
      needed = static_cast<std::uintmax_t>(size[0] * size[1] * size[2]) * it->second;
    }
  }
  if (available < needed) {
    throw InputError(where, "the voxel data is truncated (" + std::to_string(available) + " of " +
                                std::to_string(needed) + " bytes)");
  }
}

}  // namespace

RawImage read_metaimage(const std::filesystem::path& path) {
  const std::string where = path.string();
  const HeaderFields h = read_header_fields(path, '=', "elementdatafile");
  const auto ndims = h.get("ndims");
  if (!ndims || !h.get("dimsize"))
    throw InputError(where, "not a MetaImage header (no NDims / DimSize)");
  if (*ndims != "3") throw InputError(where, "NDims = " + *ndims + "; a CT image has 3 dimensions");
  if (auto channels = h.get("elementnumberofchannels"); channels && *channels != "1") {
    throw InputError(where, "ElementNumberOfChannels = " + *channels + "; a CT image has 1");
  }

  check_data_size(path, h);
  VtkMessages vtk_messages;
  vtkNew<vtkMetaImageReader> reader;
  vtk_messages.watch(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  detail::check_vtk_read(where, vtk_messages, reader->GetErrorCode(), "MetaImage");
  vtkImageData* data = reader->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  RawImage raw;
  raw.frame_of_file = Frame::lps;
  CtImage& image = raw.image;
  image.dims = {dims[0], dims[1], dims[2]};
  const std::vector<double> size = numbers_of(h, {"dimsize"}, 3, where);
  for (int a = 0; a < 3; ++a) {
    if (static_cast<int>(size[a]) != dims[a]) {
      throw InputError(where, "the voxels read do not match DimSize (truncated or corrupt?)");
    }
  }
  if (image.num_voxels() == 0) throw InputError(where, "the image has no voxels");

  std::vector<double> spacing = numbers_of(h, {"elementspacing", "elementsize"}, 3, where);
  if (spacing.empty()) spacing = {1, 1, 1};
  std::vector<double> offset = numbers_of(h, {"offset", "origin", "position"}, 3, where);
  if (offset.empty()) offset = {0, 0, 0};
  std::vector<double> tm = numbers_of(h, {"transformmatrix", "rotation", "orientation"}, 9, where);
  Mat3 direction = Mat3::Identity();
  if (!tm.empty()) {
    for (int axis = 0; axis < 3; ++axis)
      for (int r = 0; r < 3; ++r) direction(r, axis) = tm[3 * axis + r];
  }
  set_axes_from_matrix(image, direction * Vec3(spacing[0], spacing[1], spacing[2]).asDiagonal(),
                       where);
  image.origin = Vec3(offset[0], offset[1], offset[2]);
  copy_vtk_scalars(*data, image, 1.0, 0.0, where);
  return raw;
}

}  // namespace femesh::detail
