// Label maps for tests of any area: shapes made in code, written as NIfTI
// (VTK's writer), MetaImage and NRRD (headers written here, 16-bit labels).
// A test executable using it links VTK::IOImage and VTK::CommonDataModel.
#pragma once

#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkShortArray.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "femesh/image/ct_image.hpp"
#include "femesh/image/image_frame.hpp"
#include "image/image_test_support.hpp"

namespace femesh::test {

// An image of labels(i, j, k) with the given geometry.
inline CtImage make_label_image(std::array<Index, 3> dims, const Vec3& spacing, const Vec3& origin,
                                const Mat3& direction,
                                const std::function<int(Index, Index, Index)>& label) {
  return make_image(dims, spacing, origin, direction,
                    [&](Index i, Index j, Index k) { return static_cast<float>(label(i, j, k)); });
}

// A ball of `radius` voxels (index units) around index `centre`.
inline std::function<int(Index, Index, Index)> ball(const Vec3& centre, double radius, int value) {
  return [=](Index i, Index j, Index k) {
    return (Vec3(i, j, k) - centre).norm() <= radius ? value : 0;
  };
}

// A torus around index axis k through `centre`: tube radius r, ring radius R (voxels).
inline std::function<int(Index, Index, Index)> torus(const Vec3& centre, double R, double r,
                                                     int value) {
  return [=](Index i, Index j, Index k) {
    const Vec3 d = Vec3(i, j, k) - centre;
    const double ring = std::hypot(d[0], d[1]) - R;
    return ring * ring + d[2] * d[2] <= r * r ? value : 0;
  };
}

// NIfTI-1 through vtkNIFTIImageWriter, int16 voxels; the geometry as an sform
// in RAS (NIfTI's frame).
inline void write_nifti_labels(const std::filesystem::path& path, const CtImage& im) {
  vtkNew<vtkImageData> data;
  data->SetDimensions(im.dims[0], im.dims[1], im.dims[2]);
  data->SetSpacing(im.spacing[0], im.spacing[1], im.spacing[2]);
  data->SetOrigin(0, 0, 0);
  vtkNew<vtkShortArray> values;
  values->SetNumberOfValues(im.num_voxels());
  for (std::int64_t v = 0; v < im.num_voxels(); ++v)
    values->SetValue(v, static_cast<short>(im.values[v]));
  data->GetPointData()->SetScalars(values);
  const Mat3 to_ras = frame_change(Frame::lps, Frame::ras);
  const Mat3 d = to_ras * im.direction;
  const Vec3 o = to_ras * im.origin;
  vtkNew<vtkMatrix4x4> sform;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) sform->SetElement(r, c, d(r, c));
    sform->SetElement(r, 3, o[r]);
  }
  vtkNew<vtkNIFTIImageWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  writer->SetSFormMatrix(sform);
  writer->SetQFormMatrix(sform);
  writer->Write();
}

inline void write_int16(std::ofstream& out, const CtImage& im) {
  for (float v : im.values) {
    const auto s = static_cast<std::int16_t>(v);
    out.write(reinterpret_cast<const char*>(&s), sizeof s);
  }
}

// MetaImage, MET_SHORT voxels, LPS.
inline void write_mha_labels(const std::filesystem::path& path, const CtImage& im) {
  std::ofstream out(path, std::ios::binary);
  out.precision(17);
  out << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n";
  out << "TransformMatrix =";
  for (int axis = 0; axis < 3; ++axis)
    for (int r = 0; r < 3; ++r) out << " " << im.direction(r, axis);
  out << "\nOffset = " << im.origin[0] << " " << im.origin[1] << " " << im.origin[2] << "\n";
  out << "ElementSpacing = " << im.spacing[0] << " " << im.spacing[1] << " " << im.spacing[2]
      << "\nDimSize = " << im.dims[0] << " " << im.dims[1] << " " << im.dims[2]
      << "\nElementType = MET_SHORT\nElementDataFile = LOCAL\n";
  write_int16(out, im);
}

// NRRD, raw little-endian int16, space left-posterior-superior.
inline void write_nrrd_labels(const std::filesystem::path& path, const CtImage& im) {
  std::ofstream out(path, std::ios::binary);
  out.precision(17);
  out << "NRRD0004\ntype: short\ndimension: 3\nspace: left-posterior-superior\nsizes: "
      << im.dims[0] << " " << im.dims[1] << " " << im.dims[2] << "\nspace directions:";
  for (int axis = 0; axis < 3; ++axis) {
    const Vec3 step = im.direction.col(axis) * im.spacing[axis];
    out << " (" << step[0] << "," << step[1] << "," << step[2] << ")";
  }
  out << "\nspace origin: (" << im.origin[0] << "," << im.origin[1] << "," << im.origin[2]
      << ")\nendian: little\nencoding: raw\n\n";
  write_int16(out, im);
}

}  // namespace femesh::test
