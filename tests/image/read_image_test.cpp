// read_image: geometry of every format, the shared CT in two formats, bad files.
#include "femesh/image/read_image.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "femesh/core/error.hpp"
#include "image_test_support.hpp"

namespace femesh {
namespace {

namespace fs = std::filesystem;
const fs::path kData = FEMESH_SHARED_DATA;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("femesh_image_test_" + std::to_string(::getpid()) +
                                               "_" + std::to_string(counter++));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
  static inline int counter = 0;
};

CtImage sample_image() {
  return test::make_image(
      {5, 4, 3}, Vec3(0.5, 0.75, 2.0), Vec3(10, -20, 30), Mat3::Identity(),
      [](Index i, Index j, Index k) { return float(i + 10 * j + 100 * k - 300); });
}

void expect_same_image(const CtImage& a, const CtImage& b) {
  EXPECT_EQ(a.dims, b.dims);
  EXPECT_TRUE(a.origin.isApprox(b.origin, 1e-9))
      << a.origin.transpose() << " vs " << b.origin.transpose();
  EXPECT_TRUE(a.spacing.isApprox(b.spacing, 1e-9));
  EXPECT_TRUE(a.direction.isApprox(b.direction, 1e-9)) << a.direction << "\nvs\n" << b.direction;
  EXPECT_EQ(a.values, b.values);
}

TEST(ReadImage, MetaImageDirectionMatrixIsKept) {
  TempDir dir;
  CtImage im = sample_image();
  // Axes permuted and flipped: i along -y, j along +x, k along -z.
  im.direction << 0, 1, 0, -1, 0, 0, 0, 0, -1;
  test::write_mha(dir.path / "flipped.mha", im);
  const ImageReadResult r = read_image_with_report(dir.path / "flipped.mha");
  EXPECT_EQ(r.format, "metaimage");
  EXPECT_EQ(r.file_frame, Frame::lps);
  expect_same_image(r.image, im);
  // Declared RAS, the same file is mirrored in x and y.
  const CtImage ras = read_image(dir.path / "flipped.mha", {.file_frame = Frame::ras});
  EXPECT_TRUE(ras.origin.isApprox(Vec3(-10, 20, 30)));
  EXPECT_TRUE(ras.direction.isApprox(frame_change(Frame::ras, Frame::lps) * im.direction));
}

TEST(ReadImage, SharedNiftiAndMetaImageAreTheSameCt) {
  const fs::path nii = kData / "ct/example_ct.nii.gz", mha = kData / "ct/example_ct_LPS.mha";
  if (!fs::exists(nii) || !fs::exists(mha)) GTEST_SKIP() << "shared CT not found in " << kData;
  const ImageReadResult a = read_image_with_report(nii);
  const ImageReadResult b = read_image_with_report(mha);
  EXPECT_EQ(a.file_frame, Frame::ras);
  EXPECT_EQ(b.file_frame, Frame::lps);
  ASSERT_EQ(a.image.dims, b.image.dims);
  // The NIfTI's x and y run the other way in LPS: its direction is diag(-1, -1, 1).
  EXPECT_TRUE(a.image.direction.isApprox(Vec3(-1, -1, 1).asDiagonal().toDenseMatrix(), 1e-6));
  EXPECT_TRUE(a.image.physical_bounds().min.isApprox(b.image.physical_bounds().min, 1e-4));
  EXPECT_TRUE(a.image.physical_bounds().max.isApprox(b.image.physical_bounds().max, 1e-4));
  // Every voxel of one is a voxel of the other, at the same place, same HU.
  std::int64_t mismatches = 0;
  for (Index k = 0; k < a.image.dims[2]; ++k)
    for (Index j = 0; j < a.image.dims[1]; ++j)
      for (Index i = 0; i < a.image.dims[0]; ++i) {
        const Vec3 u = b.image.physical_to_index(a.image.index_to_physical(Vec3(i, j, k)));
        const Vec3 r = u.array().round();
        ASSERT_LT((u - r).cwiseAbs().maxCoeff(), 1e-3);
        if (a.image.at(i, j, k) != b.image.at(Index(r[0]), Index(r[1]), Index(r[2]))) ++mismatches;
      }
  EXPECT_EQ(mismatches, 0);
}

TEST(ReadImage, TruncatedOrCorruptFilesGiveAClearError) {
  const fs::path nii = kData / "ct/example_ct.nii.gz", mha = kData / "ct/example_ct_LPS.mha";
  if (!fs::exists(nii) || !fs::exists(mha)) GTEST_SKIP() << "shared CT not found in " << kData;
  TempDir dir;
  for (const fs::path& src : {nii, mha}) {
    const fs::path cut = dir.path / ("cut_" + src.filename().string());
    {
      std::ifstream in(src, std::ios::binary);
      std::string bytes((std::istreambuf_iterator<char>(in)), {});
      std::ofstream(cut, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size() / 3));
    }
    try {
      read_image(cut);
      FAIL() << cut << " is truncated and must be refused";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), cut.string()) << e.what();
    }
  }
  const fs::path junk = dir.path / "junk.nii";
  std::ofstream(junk) << "this is not an image";
  EXPECT_THROW(read_image(junk), InputError);
  EXPECT_THROW(read_image(dir.path / "missing.mha"), InputError);
  EXPECT_THROW(read_image(dir.path / "image.png"), InputError);
}

}  // namespace
}  // namespace femesh
