// SPDX-License-Identifier: BSD-3-Clause
// The image header checks (Filters/Imaging/Headers) on headers built in memory: a sound header of
// each format passes, and each damaged field is refused with an error that names it.
#include "ImageHeaders.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
using namespace mrnav::headers;

// A float32 NIfTI-1 header of 6 x 5 x 4 voxels of 0.5 x 0.6 x 0.7 mm at (-10, 20, 5), both forms set.
struct Nifti
{
  std::vector<unsigned char> Bytes = std::vector<unsigned char>(348, 0);
  Nifti()
  {
    Put<std::int32_t>(0, 348);
    const std::int16_t dim[8] = { 3, 6, 5, 4, 1, 1, 1, 1 };
    std::memcpy(&this->Bytes[40], dim, sizeof(dim));
    Put<std::int16_t>(70, 16);
    const float pixdim[8] = { 1.0f, 0.5f, 0.6f, 0.7f, 0, 0, 0, 0 };
    std::memcpy(&this->Bytes[76], pixdim, sizeof(pixdim));
    Put<float>(108, 352.0f);
    Put<std::int16_t>(252, 1);
    Put<std::int16_t>(254, 1);
    const float q[6] = { 0, 0, 0, -10.0f, 20.0f, 5.0f };
    std::memcpy(&this->Bytes[256], q, sizeof(q));
    const float s[12] = { 0.5f, 0, 0, -10.0f, 0, 0.6f, 0, 20.0f, 0, 0, 0.7f, 5.0f };
    std::memcpy(&this->Bytes[280], s, sizeof(s));
  }
  template <class T>
  Nifti& Put(std::size_t offset, T value)
  {
    std::memcpy(&this->Bytes[offset], &value, sizeof(T));
    return *this;
  }
  NiftiLayout Check() const { return CheckNiftiHeader(this->Bytes.data(), this->Bytes.size(), "test.nii"); }
};

std::string ErrorOf(const std::function<void()>& f)
{
  try
  {
    f();
  }
  catch (const std::invalid_argument& e)
  {
    return e.what();
  }
  return "";
}

TEST(ImageHeaders, SoundNiftiPassesWithoutWarning)
{
  const NiftiLayout layout = Nifti().Check();
  EXPECT_TRUE(layout.Nifti1);
  EXPECT_FALSE(layout.Swap);
  EXPECT_EQ(layout.Datatype, 16);
  EXPECT_DOUBLE_EQ(layout.VoxOffset, 352.0);
  EXPECT_TRUE(layout.Warnings.empty());
}

TEST(ImageHeaders, DamagedNiftiFieldsAreNamed)
{
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(ErrorOf([&] { Nifti().Put<float>(280, nan).Check(); }).find("srow_x[0]"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { Nifti().Put<float>(308, -1.7e38f).Check(); }).find("srow_y[3]"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { Nifti().Put<float>(80, 0.0f).Check(); }).find("pixdim[1]"), std::string::npos);
  EXPECT_NE(
    ErrorOf([&] { Nifti().Put<std::int16_t>(254, 9).Check(); }).find("sform_code"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { Nifti().Put<std::int16_t>(40, 0).Check(); }).find("dim[0]"), std::string::npos);
  EXPECT_NE(
    ErrorOf([&] { Nifti().Put<float>(256, 2.0f).Put<std::int16_t>(254, 0).Check(); }).find("quaternion"),
    std::string::npos);
  EXPECT_NE(ErrorOf([] { CheckNiftiHeader(nullptr, 0, "empty.nii"); }).find("too short"), std::string::npos);
}

TEST(ImageHeaders, NiftiFormsThatDisagreeOrAreMissingWarn)
{
  const NiftiLayout apart = Nifti().Put<float>(268, 0.0f).Check(); // qoffset_x 10 mm from the sform's
  ASSERT_EQ(apart.Warnings.size(), 1u);
  EXPECT_NE(apart.Warnings[0].find("the sform is used"), std::string::npos);
  const NiftiLayout neither = Nifti().Put<std::int16_t>(252, 0).Put<std::int16_t>(254, 0).Check();
  ASSERT_EQ(neither.Warnings.size(), 1u);
  EXPECT_NE(neither.Warnings[0].find("neither a qform nor an sform"), std::string::npos);
}

TEST(ImageHeaders, NonFiniteVoxelsAreCounted)
{
  const float voxels[5] = { 1.0f, std::numeric_limits<float>::quiet_NaN(), 2.0f,
    std::numeric_limits<float>::infinity(), 3.0f };
  EXPECT_EQ(
    CountNonFiniteVoxels(reinterpret_cast<const unsigned char*>(voxels), sizeof(voxels), 16, false), 2u);
  EXPECT_EQ(
    CountNonFiniteVoxels(reinterpret_cast<const unsigned char*>(voxels), sizeof(voxels), 4, false), 0u);
}

TEST(ImageHeaders, NrrdFields)
{
  const std::string head =
    "NRRD0004\ntype: float\ndimension: 3\nsizes: 6 5 4\nspace: left-posterior-superior\n";
  auto check = [](const std::string& text)
  {
    std::istringstream stream(text);
    CheckNrrdHeader(stream, "test.nrrd");
  };
  EXPECT_EQ(
    ErrorOf(
      [&] { check(head + "space directions: (0.5,0,0) (0,0.6,0) (0,0,0.7)\nspace origin: (1,2,3)\n\n"); }),
    "");
  EXPECT_EQ(
    ErrorOf([&] { check("NRRD0004\ndimension: 3\nsizes: 6 5 4\nspacings: 1 1 nan\nkey:=value\n\n"); }), "");
  EXPECT_NE(ErrorOf([&] { check(head + "space directions: (nan,0,0) (0,0.6,0) (0,0,0.7)\n\n"); })
              .find("space directions"),
    std::string::npos);
  EXPECT_NE(
    ErrorOf([&] { check(head + "space directions: (0.5,0,0) (1,0,0) (0,0,0.7)\n\n"); }).find("singular"),
    std::string::npos);
  EXPECT_NE(
    ErrorOf([&] { check(head + "space origin: (0,inf,0)\n\n"); }).find("space origin"), std::string::npos);
  EXPECT_NE(
    ErrorOf([&] { check("NRRD0004\ndimension: 3\nsizes: 6 5\n\n"); }).find("sizes"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { check("P6\n"); }).find("magic"), std::string::npos);
}

TEST(ImageHeaders, MetaImageFieldsAndInflation)
{
  const std::string head = "ObjectType = Image\nNDims = 3\nDimSize = 4 4 4\n";
  auto read = [](const std::string& text)
  {
    std::istringstream stream(text);
    return ReadMetaImageHeader(stream, "test.mha");
  };
  const MetaImageLayout layout = read(head +
    "ElementSpacing = 0.5 0.5 0.5\nCompressedData = True\nCompressedDataSize = 12\nElementDataFile = "
    "LOCAL\n");
  EXPECT_TRUE(layout.Compressed);
  EXPECT_EQ(layout.CompressedSize, 12u);
  EXPECT_EQ(layout.DataFile, "LOCAL");
  EXPECT_NE(ErrorOf([&] { read(head + "ElementSpacing = 0.5 nan 0.5\nElementDataFile = LOCAL\n"); })
              .find("ElementSpacing"),
    std::string::npos);
  EXPECT_NE(ErrorOf([&] { read(head + "TransformMatrix = 1 0 0 1 0 0 0 0 1\nElementDataFile = LOCAL\n"); })
              .find("singular"),
    std::string::npos);
  EXPECT_NE(ErrorOf([&] { read("NDims = 3\nDimSize = 4 -4 4\nElementDataFile = LOCAL\n"); }).find("DimSize"),
    std::string::npos);
  EXPECT_NE(ErrorOf([&] { read(head); }).find("no ElementDataFile"), std::string::npos);
  EXPECT_NE(
    ErrorOf([&] { read("NDims = 2.5\nElementDataFile = LOCAL\n"); }).find("not a number of dimensions"),
    std::string::npos);
  // A header whose last line has no newline leaves the stream at its end, not failed: the reader
  // measures the data after it from there.
  std::istringstream last(head + "ElementDataFile = LOCAL");
  ReadMetaImageHeader(last, "test.mha");
  EXPECT_EQ(static_cast<std::size_t>(last.tellg()), head.size() + 23);
  // 64 zero bytes, zlib-compressed (by zlib.compress(bytes(64)) in Python).
  const unsigned char zeros[] = { 0x78, 0x9c, 0x63, 0x60, 0xa0, 0x0c, 0x00, 0x00, 0x00, 0x40, 0x00, 0x01 };
  auto inflate = [&](unsigned long long expected)
  {
    std::istringstream data(std::string(reinterpret_cast<const char*>(zeros), sizeof(zeros)));
    CheckInflatesTo(data, sizeof(zeros), expected, "test.mha");
  };
  EXPECT_EQ(ErrorOf([&] { inflate(64); }), "");
  EXPECT_NE(ErrorOf([&] { inflate(100); }).find("inflates to 64 of the 100 bytes"), std::string::npos);
  EXPECT_NE(ErrorOf([&] { inflate(10); }).find("more than the 10 bytes"), std::string::npos);
}

TEST(ImageHeaders, FrameAndMemoryBudget)
{
  const double spacing[3] = { 0.5, 0.5, 0.5 }, origin[3] = { 0, 0, 0 };
  const double identity[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 }, sheared[9] = { 1, 0, 0, 0, 1, 0, 0, 0.5, 1 };
  EXPECT_EQ(ErrorOf([&] { CheckFrame(spacing, origin, identity, "test"); }), "");
  EXPECT_NE(
    ErrorOf([&] { CheckFrame(spacing, origin, sheared, "test"); }).find("not a rotation"), std::string::npos);
  const double far[3] = { 0, 1e9, 0 };
  EXPECT_NE(
    ErrorOf([&] { CheckFrame(spacing, far, identity, "test"); }).find("beyond any image"), std::string::npos);
  EXPECT_GT(MemoryBudget(), 0.0);
  for (const char* bad : { "lots", "-1", "0", "inf", "8GB" })
  {
    setenv("MRNAV_MEMORY_BUDGET_GB", bad, 1);
    EXPECT_NE(ErrorOf([] { MemoryBudget(); }).find("MRNAV_MEMORY_BUDGET_GB is '"), std::string::npos) << bad;
  }
  setenv("MRNAV_MEMORY_BUDGET_GB", "2", 1);
  EXPECT_DOUBLE_EQ(MemoryBudget(), 2e9);
  unsetenv("MRNAV_MEMORY_BUDGET_GB");
  EXPECT_EQ(ErrorOf([] { CheckMemoryBudget(1e6, 4, 0.0, "small"); }), "");
  EXPECT_NE(ErrorOf([] { CheckMemoryBudget(1e15, 4, 0.0, "huge"); }).find("MRNAV_MEMORY_BUDGET_GB"),
    std::string::npos);
}
} // namespace
