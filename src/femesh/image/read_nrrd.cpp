// NRRD images (.nrrd, .nhdr); see read_image.hpp.
//
// vtkNrrdReader reads the voxels (raw, ascii, gzip encodings) in file order.
// The geometry comes from the header, read here:
//   space                 "left-posterior-superior" / "LPS" (the default) or
//                         "right-anterior-superior" / "RAS"; others refused
//   space directions      three vectors "(x,y,z)": the physical step of one
//                         voxel along i, j, k (spacing times direction)
//   space origin          "(x,y,z)": the centre of voxel (0,0,0)
//   spacings              without space directions: the spacing alone
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkNrrdReader.h>

#include "femesh/core/error.hpp"
#include "femesh/core/vtk_messages.hpp"
#include "femesh/image/image_header_fields.hpp"
#include "femesh/image/image_readers.hpp"

namespace femesh::detail {

RawImage read_nrrd(const std::filesystem::path& path) {
  const std::string where = path.string();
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

  VtkMessages vtk_messages;
  vtkNew<vtkNrrdReader> reader;
  vtk_messages.watch(reader);
  if (reader->CanReadFile(path.c_str()) == 0) throw InputError(where, "not a NRRD file");
  reader->SetFileName(path.c_str());
  reader->Update();
  detail::check_vtk_read(where, vtk_messages, reader->GetErrorCode(), "NRRD");
  vtkImageData* data = reader->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  CtImage& image = raw.image;
  image.dims = {dims[0], dims[1], dims[2]};
  if (image.num_voxels() == 0) throw InputError(where, "the image has no voxels");

  Mat3 steps = Mat3::Identity();
  if (auto dirs = h.get("space directions")) {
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
  if (auto origin = h.get("space origin")) {
    const std::vector<double> n = parse_header_numbers(*origin, where, "space origin");
    if (n.size() != 3) throw InputError(where, "space origin: expected 3 numbers");
    image.origin = Vec3(n[0], n[1], n[2]);
  }
  copy_vtk_scalars(*data, image, 1.0, 0.0, where);
  return raw;
}

}  // namespace femesh::detail
