// Images whose header declares more voxels than the file can hold are refused
// before the reader allocates them, naming the file (issue 20: a NIfTI with
// huge dimensions ended as "out of memory", without the file's name).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <fstream>

#include "femesh/core/error.hpp"
#include "femesh/image/read_image.hpp"

namespace femesh {
namespace {

namespace fs = std::filesystem;

// A NIfTI-1 single file (.nii) of int16 voxels with these dimensions and
// `bytes` bytes of data after the header.
void write_nifti(const fs::path& path, std::int16_t nx, std::int16_t ny, std::int16_t nz,
                 std::size_t bytes) {
  char h[352] = {};
  auto put = [&](int at, const auto& v) { std::memcpy(h + at, &v, sizeof v); };
  put(0, std::int32_t{348});
  const std::int16_t dim[8] = {3, nx, ny, nz, 1, 1, 1, 1};
  std::memcpy(h + 40, dim, sizeof dim);
  put(70, std::int16_t{4});   // int16
  put(72, std::int16_t{16});  // bits per voxel
  const float pixdim[8] = {1, 1, 1, 1, 1, 1, 1, 1};
  std::memcpy(h + 76, pixdim, sizeof pixdim);
  put(108, 352.0f);  // vox_offset
  std::memcpy(h + 344, "n+1", 4);
  std::ofstream out(path, std::ios::binary);
  out.write(h, sizeof h);
  out << std::string(bytes, '\0');
}

TEST(HugeImage, NiftiDimensionsBeyondTheFileAreRefusedNamingIt) {
  const fs::path dir = fs::temp_directory_path() / ("femesh_huge_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path huge = dir / "huge.nii";
  write_nifti(huge, 30000, 30000, 30000, 64);
  try {
    (void)read_image(huge);
    ADD_FAILURE() << "read a 30000^3 image from 416 bytes";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), huge.string());
    EXPECT_NE(e.reason().find("30000x30000x30000"), std::string::npos) << e.what();
  }
  const fs::path short_file = dir / "short.nii";
  write_nifti(short_file, 100, 100, 100, 1000);  // 2 MB declared, 1000 bytes present
  try {
    (void)read_image(short_file);
    ADD_FAILURE() << "read a truncated image";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), short_file.string());
    EXPECT_NE(e.reason().find("more than the file"), std::string::npos) << e.what();
  }
  // Found by fuzz_nii: an unknown datatype and garbage in unused dims made
  // VTK throw from inside its pipeline (std::terminate).
  {
    const fs::path odd = dir / "odd.nii";
    write_nifti(odd, 4, 4, 4, 128);
    std::fstream f(odd, std::ios::in | std::ios::out | std::ios::binary);
    const std::int16_t late_dims[2] = {11118, 49};
    f.seekp(52);
    f.write(reinterpret_cast<const char*>(late_dims), sizeof late_dims);
    const std::int16_t type[2] = {-850, -820};
    f.seekp(70);
    f.write(reinterpret_cast<const char*>(type), sizeof type);
    f.close();
    try {
      (void)read_image(odd);
      ADD_FAILURE() << "read datatype -850";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), odd.string());
      EXPECT_NE(e.reason().find("datatype -850"), std::string::npos) << e.what();
    }
  }
  // The same header with its data whole is read.
  const fs::path whole = dir / "whole.nii";
  write_nifti(whole, 4, 3, 2, 4 * 3 * 2 * 2);
  EXPECT_EQ(read_image(whole).dims, (std::array<Index, 3>{4, 3, 2}));
  fs::remove_all(dir);
}

TEST(HugeImage, NrrdSizesBeyondTheFileAreRefusedNamingIt) {
  const fs::path dir =
      fs::temp_directory_path() / ("femesh_huge_nrrd_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const char* encoding : {"ascii", "gzip"}) {
    const fs::path path = dir / (std::string(encoding) + ".nrrd");
    std::ofstream(path, std::ios::binary)
        << "NRRD0004\ntype: short\ndimension: 3\nsizes: 1000 1000 1000\nencoding: " << encoding
        << "\nendian: little\nspace: left-posterior-superior\n"
           "space directions: (1,0,0) (0,1,0) (0,0,1)\nspace origin: (0,0,0)\n\n1 2 3\n";
    try {
      (void)read_image(path);
      ADD_FAILURE() << encoding << ": read 10^9 voxels from a few bytes";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), path.string());
      EXPECT_NE(e.reason().find("can hold"), std::string::npos) << e.what();
    }
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace femesh
